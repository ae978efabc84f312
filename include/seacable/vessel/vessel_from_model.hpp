// SPDX-License-Identifier: MIT
// From the input values (model::Vessel) to the motion of the point the vessel drives.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "seacable/model/sea.hpp"
#include "seacable/vessel/point_motion.hpp"
#include "seacable/vessel/rao_table.hpp"
#include "seacable/waves/wave_components.hpp"

namespace seacable::vessel {

/// The motion of the vessel's point over [0, duration] s. With a motion file: its time series about
/// `point_position` (the point's input position). With an RAO file: the ship's response to `sea`, exact
/// for a regular wave, and for an irregular sea synthesised by FFT at `dt` [s] (the sea's repeat period
/// must be a whole number of dt; by default sample_interval's, the longest whose interpolation errs by at
/// most crane_tip_tolerance in acceleration) and interpolated. Relative file names are taken from
/// `base_directory` (the model file's folder). Throws std::runtime_error for an unreadable file.
[[nodiscard]] std::shared_ptr<const PointMotion> make_vessel_motion(
    const model::Vessel& vessel, const std::filesystem::path& base_directory,
    const waves::WaveComponents& sea, const Eigen::Vector3d& point_position, double duration,
    std::optional<double> dt = std::nullopt);

/// The vessel's RAO table (vessel.rao_file, relative names from `base_directory`), read once per process
/// and shared read-only by every run and thread: keyed by the absolute file name, the conventions it is read
/// with and its modification time (an edited file is read anew). Throws std::runtime_error for an
/// unreadable file.
[[nodiscard]] std::shared_ptr<const RaoTable> vessel_rao_table(const model::Vessel& vessel,
                                                               const std::filesystem::path& base_directory);

}  // namespace seacable::vessel

// SPDX-License-Identifier: MIT
// The /modes group of a results file (`seacable modes FILE -o NAME.h5`): natural frequencies, axial and
// transverse shares, mode shapes and the equilibrium they are about; and its table for people.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "seacable/frequency/modes.hpp"
#include "seacable/io/hdf5/group.hpp"

namespace seacable::io {

/// Writes group `modes` under `parent` (layout in docs/results-format.md).
void write_modes(hdf5::Group& parent, const frequency::LinearModel& model,
                 const std::vector<frequency::Mode>& modes);

/// The table `seacable modes` prints: mode, frequency, period, axial and transverse share.
void print_modes(const std::vector<frequency::Mode>& modes, std::ostream& out);

/// Whether a results file holds a /modes group.
[[nodiscard]] bool has_modes(const std::filesystem::path& results);

/// Prints the /modes table of a results file, as `seacable modes` printed it.
void print_modes_table(const std::filesystem::path& results, std::ostream& out);

}  // namespace seacable::io

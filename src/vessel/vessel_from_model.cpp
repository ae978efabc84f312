// SPDX-License-Identifier: MIT
// Choosing and building the point motion a vessel input describes.
#include "seacable/vessel/vessel_from_model.hpp"

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "seacable/vessel/crane_tip_series.hpp"
#include "seacable/vessel/rao_response.hpp"

namespace seacable::vessel {
namespace {

/// The RAO table of a file, read once per process and shared: every run of a study uses the same vessel,
/// and parsing the CSV again for each was a few per cent of a short run. Keyed by the file and the
/// conventions it is read with, and by its modification time, so that an edited file is read anew.
std::shared_ptr<const RaoTable> cached_rao(const std::filesystem::path& file, const model::Vessel& v) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<std::filesystem::file_time_type, std::shared_ptr<const RaoTable>>>
      tables;
  std::error_code ignored;
  const auto stamp = std::filesystem::last_write_time(file, ignored);
  const std::string key =
      std::filesystem::absolute(file).string() + "|" + std::to_string(static_cast<int>(v.rao_phase)) +
      std::to_string(static_cast<int>(v.rao_heading)) + std::to_string(static_cast<int>(v.rao_rotation_unit));
  const std::lock_guard lock(mutex);
  if (const auto it = tables.find(key); it != tables.end() && it->second.first == stamp)
    return it->second.second;
  auto table =
      std::make_shared<const RaoTable>(read_rao_csv(file, v.rao_phase, v.rao_heading, v.rao_rotation_unit));
  tables[key] = {stamp, table};
  return table;
}

}  // namespace

std::shared_ptr<const RaoTable> vessel_rao_table(const model::Vessel& vessel,
                                                 const std::filesystem::path& base_directory) {
  const std::filesystem::path file(vessel.rao_file);
  return cached_rao(file.is_absolute() ? file : base_directory / file, vessel);
}

std::shared_ptr<const PointMotion> make_vessel_motion(const model::Vessel& vessel,
                                                      const std::filesystem::path& base_directory,
                                                      const waves::WaveComponents& sea,
                                                      const Eigen::Vector3d& point_position, double duration,
                                                      std::optional<double> dt) {
  const auto resolve = [&](const std::string& name) {
    const std::filesystem::path p(name);
    return p.is_absolute() ? p : base_directory / p;
  };
  if (!vessel.motion_file.empty())
    return std::make_shared<SampledPointMotion>(read_motion_csv(resolve(vessel.motion_file), point_position));
  if (vessel.rao_file.empty()) throw std::invalid_argument("vessel: a rao_file or a motion_file is needed");
  const auto table = vessel_rao_table(vessel, base_directory);
  const RaoTable& rao = *table;
  const ShipPlacement placement{vessel.position, vessel.heading};
  if (sea.components.size() <= 1)  // still water or a regular wave: exact and cheap at any time
    return std::make_shared<RaoPointMotion>(sea, rao, placement, vessel.point_offset);
  const double interval = dt ? *dt : sample_interval(sea, rao, placement, vessel.point_offset);
  return std::make_shared<SampledPointMotion>(
      crane_tip_series(sea, rao, placement, vessel.point_offset, interval, duration));
}

}  // namespace seacable::vessel

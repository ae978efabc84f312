// SPDX-License-Identifier: MIT
// Choosing and building the point motion a vessel input describes.
#include "seacable/vessel/vessel_from_model.hpp"

#include <stdexcept>

#include "seacable/vessel/crane_tip_series.hpp"
#include "seacable/vessel/rao_response.hpp"

namespace seacable::vessel {

std::shared_ptr<const PointMotion> make_vessel_motion(const model::Vessel& vessel,
                                                      const std::filesystem::path& base_directory,
                                                      const waves::WaveComponents& sea,
                                                      const Eigen::Vector3d& point_position, double duration,
                                                      double dt) {
  const auto resolve = [&](const std::string& name) {
    const std::filesystem::path p(name);
    return p.is_absolute() ? p : base_directory / p;
  };
  if (!vessel.motion_file.empty())
    return std::make_shared<SampledPointMotion>(read_motion_csv(resolve(vessel.motion_file), point_position));
  if (vessel.rao_file.empty()) throw std::invalid_argument("vessel: a rao_file or a motion_file is needed");
  const RaoTable rao =
      read_rao_csv(resolve(vessel.rao_file), vessel.rao_phase, vessel.rao_heading, vessel.rao_rotation_unit);
  const ShipPlacement placement{vessel.position, vessel.heading};
  if (sea.components.size() <= 1)  // still water or a regular wave: exact and cheap at any time
    return std::make_shared<RaoPointMotion>(sea, rao, placement, vessel.point_offset);
  return std::make_shared<SampledPointMotion>(
      crane_tip_series(sea, rao, placement, vessel.point_offset, dt, duration));
}

}  // namespace seacable::vessel

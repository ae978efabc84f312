// SPDX-License-Identifier: MIT
// Current profiles.
#include "seacable/waves/current.hpp"

#include <algorithm>
#include <cmath>

namespace seacable::waves {

CurrentField::CurrentField(const model::Current& current, double water_depth)
    : current_(current),
      water_depth_(water_depth),
      direction_(std::cos(current.heading), std::sin(current.heading), 0.0) {}

double CurrentField::speed(double z) const {
  const double depth = std::clamp(-z, 0.0, water_depth_);
  switch (current_.profile) {
    case model::CurrentProfile::uniform:
      return current_.surface_speed;
    case model::CurrentProfile::power_law:
      // u(z) = u0 ((d + z) / d)^(1/7)-type profile: full speed at the surface, zero at the seabed.
      return current_.surface_speed * std::pow((water_depth_ - depth) / water_depth_, current_.exponent);
    case model::CurrentProfile::table: {
      const auto& d = current_.depths;
      const auto& u = current_.speeds;
      if (d.empty()) return 0.0;
      if (depth <= d.front()) return u.front();
      if (depth >= d.back()) return u.back();
      const auto hi = static_cast<std::size_t>(std::upper_bound(d.begin(), d.end(), depth) - d.begin());
      const double w = (depth - d[hi - 1]) / (d[hi] - d[hi - 1]);
      return u[hi - 1] + w * (u[hi] - u[hi - 1]);
    }
  }
  return 0.0;
}

WaterMotion CurrentField::at(const Eigen::Vector3d& position, double) const {
  if (position.z() > 0.0) return {};
  return {speed(position.z()) * direction_, Eigen::Vector3d::Zero()};
}

}  // namespace seacable::waves

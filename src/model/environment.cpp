// SPDX-License-Identifier: MIT
// Seabed geometry.
#include "seacable/model/environment.hpp"

#include <cmath>

namespace seacable::model {

double Environment::seabed_z(double x, double y) const {
  // The plane passes through (0, 0, -water_depth) and deepens along slope_heading.
  const double along = x * std::cos(seabed.slope_heading) + y * std::sin(seabed.slope_heading);
  return -water_depth - along * std::tan(seabed.slope);
}

}  // namespace seacable::model

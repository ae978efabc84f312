// SPDX-License-Identifier: MIT
// Derived properties of a line type.
#include "seacable/model/line_type.hpp"

#include <numbers>

namespace seacable::model {

double LineType::breaking_strain() const {
  if (tension_strain.size() < 2) return ea > 0.0 ? mbl / ea : 0.0;
  // Interpolate the tabulated curve; beyond its last point extrapolate with the last slope, the way the
  // tension is evaluated in the solver.
  for (std::size_t i = 1; i < tension_strain.size(); ++i) {
    const auto [e0, t0] = tension_strain[i - 1];
    const auto [e1, t1] = tension_strain[i];
    if (t1 >= mbl && t1 > t0) return e0 + (mbl - t0) * (e1 - e0) / (t1 - t0);
  }
  const auto [e0, t0] = tension_strain[tension_strain.size() - 2];
  const auto [e1, t1] = tension_strain.back();
  if (t1 <= t0) return e1;
  return e1 + (mbl - t1) * (e1 - e0) / (t1 - t0);
}

double LineType::displaced_area() const {
  return std::numbers::pi / 4.0 * diameter * diameter;
}

}  // namespace seacable::model

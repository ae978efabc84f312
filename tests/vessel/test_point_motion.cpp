// SPDX-License-Identifier: MIT
// Regular prescribed motion: position, velocity and acceleration consistent with each other.
#include <catch2/catch.hpp>
#include <cmath>

#include "seacable/vessel/point_motion.hpp"

using Catch::Matchers::WithinAbs;
using namespace seacable;

TEST_CASE("regular motion derivatives match central differences of the position", "[vessel]") {
  model::RegularMotion m{.amplitude = {0.5, 0.0, 1.5}, .period = 8.0, .phase = {0.3, 0.0, -1.0}};
  const vessel::RegularPointMotion motion({1.0, 2.0, -5.0}, m);
  const double h = 1e-4, t = 3.7;
  const auto s = motion.at(t), a = motion.at(t - h), b = motion.at(t + h);
  // Central differences are O(h^2): with a w^3 of ~0.7 s^-3 the error is ~1e-9; 1e-6 is a safe bound.
  for (int k = 0; k < 3; ++k) {
    CHECK_THAT(s.velocity[k], WithinAbs((b.position[k] - a.position[k]) / (2 * h), 1e-6));
    CHECK_THAT(s.acceleration[k], WithinAbs((b.velocity[k] - a.velocity[k]) / (2 * h), 1e-6));
  }
  CHECK_THAT(motion.at(0.0).position.z(), WithinAbs(-5.0 + 1.5 * std::sin(-1.0), 1e-15));
}

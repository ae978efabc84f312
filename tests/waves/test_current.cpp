// SPDX-License-Identifier: MIT
// Current profiles against their defining formulas.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/waves/current.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

TEST_CASE("power-law current: u0 at the surface, u0 (h/d)^(1/7) above the seabed, zero on it", "[waves]") {
  model::Current c{
      .profile = model::CurrentProfile::power_law, .surface_speed = 1.0, .heading = std::numbers::pi / 2};
  const waves::CurrentField field(c, 100.0);
  CHECK_THAT(field.speed(0.0), WithinRel(1.0, 1e-15));
  CHECK_THAT(field.speed(-50.0), WithinRel(std::pow(0.5, 1.0 / 7.0), 1e-14));
  CHECK_THAT(field.speed(-100.0), WithinAbs(0.0, 1e-15));
  const auto w = field.at({0, 0, -50}, 0.0);
  CHECK_THAT(w.velocity.y(), WithinRel(std::pow(0.5, 1.0 / 7.0), 1e-14));  // heading 90 deg: flows towards +y
  CHECK_THAT(w.velocity.x(), WithinAbs(0.0, 1e-15));
  CHECK(field.at({0, 0, 1.0}, 0.0).velocity.norm() == 0.0);  // no current in air
}

TEST_CASE("table current interpolates linearly in depth and holds its end values", "[waves]") {
  model::Current c{
      .profile = model::CurrentProfile::table, .depths = {0, 50, 300}, .speeds = {1.0, 0.6, 0.1}};
  const waves::CurrentField field(c, 300.0);
  CHECK_THAT(field.speed(-25.0), WithinRel(0.8, 1e-14));
  CHECK_THAT(field.speed(-175.0), WithinRel(0.35, 1e-14));
  CHECK_THAT(field.speed(-300.0), WithinRel(0.1, 1e-14));
  CHECK_THAT(field.speed(5.0), WithinRel(1.0, 1e-14));
}

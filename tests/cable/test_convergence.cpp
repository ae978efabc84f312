// SPDX-License-Identifier: MIT
// Time-step convergence of the implicit scheme and agreement of the two schemes (issue 3, validation 8).
#include <catch2/catch.hpp>
#include <cmath>

#include "cable_test_support.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// The benchmark case (bench/bench_cable.cpp): 110 m wire, anchor to a heaved fairlead, taut, smooth.
model::Model smooth_case(model::Integrator integrator, std::optional<double> dt, double duration,
                         double rho_infinity = 0.0) {
  model::Model m;
  m.environment.water_depth = 100.0;
  m.line_types.push_back(testing::wire(1.2, 0.008));
  m.line_types[0].ca_normal = 1.0;
  m.points.push_back({.name = "anchor", .kind = model::PointKind::fixed, .position = {-50, 0, -100}});
  m.points.push_back({.name = "fairlead",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, -5},
                      .motion = model::RegularMotion{.amplitude = {0, 0, 1.0}, .period = 8.0}});
  m.lines.push_back({.name = "line",
                     .line_type = "wire",
                     .end_a = "anchor",
                     .end_b = "fairlead",
                     .length = 110.0,
                     .segments = 20});
  m.simulation = {.duration = duration,
                  .time_step = dt,
                  .integrator = integrator,
                  .ramp = 16.0,
                  .output_interval = 0.2,
                  .rho_infinity = rho_infinity};
  return m;
}

}  // namespace

TEST_CASE("halving the implicit step converges the max top tension at second order",
          "[cable][dynamics][slow]") {
  // The 8 s period is not a multiple of these steps, so that over the 13 cycles after the ramp the steps
  // sample every phase and the max is the scheme's, not the sampling's. rho_inf = 0.5: with the default
  // rho_inf = 0 the error at these steps is already at its floor (about 1e-4, measured), too small for a
  // clean order; with 0.5 the scheme's second-order error dominates.
  const waves::StillWater water;
  std::vector<double> max;
  for (const double dt : {0.045, 0.0225, 0.01125}) {
    const auto r = cable::simulate(smooth_case(model::Integrator::implicit, dt, 120.0, 0.5), water,
                                   {.record_series = false});
    REQUIRE(r.status == cable::RunStatus::ok);
    max.push_back(r.metrics.top_tension_max);
  }
  const double order = std::log2((max[0] - max[1]) / (max[1] - max[2]));
  INFO("max top tension " << max[0] << ", " << max[1] << ", " << max[2] << " N: observed order " << order);
  CHECK(order > 1.7);  // issue 3, validation 8: between 1.7 and 2.3
  CHECK(order < 2.3);
}

TEST_CASE("explicit and implicit agree on a converged case", "[cable][dynamics][slow]") {
  const waves::StillWater water;
  const auto e = cable::simulate(smooth_case(model::Integrator::explicit_, std::nullopt, 60.0), water,
                                 {.record_series = false});
  const auto i =
      cable::simulate(smooth_case(model::Integrator::implicit, 0.01, 60.0), water, {.record_series = false});
  REQUIRE(e.status == cable::RunStatus::ok);
  REQUIRE(i.status == cable::RunStatus::ok);
  // Issue 3, validation 8: within 0.5 % on the max and the standard deviation of the top tension.
  CHECK_THAT(e.metrics.top_tension_max, WithinRel(i.metrics.top_tension_max, 5e-3));
  CHECK_THAT(e.metrics.top_tension_std, WithinRel(i.metrics.top_tension_std, 5e-3));
}

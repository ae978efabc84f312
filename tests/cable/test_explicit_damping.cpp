// SPDX-License-Identifier: MIT
// The explicit step's stability bound with axial damping (issue 19), on the damped single mode it is
// derived for and on issue 3's benchmark wire.
#include <catch2/catch.hpp>
#include <cmath>

#include "../../bench/benchmark_case.hpp"
#include "seacable/cable/line_properties.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// Issue 3's 110 m wire in 50 segments (bench/benchmark_case.hpp) with axial damping ratio zeta.
model::Model damped_benchmark(double zeta, model::Integrator integrator, std::optional<double> dt,
                              double duration) {
  model::Model m = bench::benchmark_case(50, integrator, dt, duration);
  m.line_types[0].axial_damping_ratio = zeta;
  return m;
}

}  // namespace

TEST_CASE("the damped explicit bound separates stable from unstable steps on one damped mode", "[cable]") {
  // The scheme exactly as SymplecticEuler applies it to x'' = -w^2 x - 2 zeta w x': the damping at the
  // velocity of the start of the step. Its limit is where the step's eigenvalue crosses -1, so 1 % below
  // it the mode decays (or, undamped, stays bounded) and 1 % above it grows by >= 2 % a step (eigenvalues
  // of the step matrix at h = 1.01 h_c: 1.33, 1.045, 1.028, 1.022 for zeta = 0, 0.5, 1, 2).
  const double zeta = GENERATE(0.0, 0.5, 1.0, 2.0);
  const double w = 3.0;
  const double limit = cable::damped_explicit_step_limit(w, zeta);
  CHECK_THAT(limit * w, WithinRel(2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta), 1e-12));
  const auto grows = [&](double dt) {
    double x = 1.0, v = 0.0;
    for (int i = 0; i < 20000; ++i) {
      v += (-w * w * x - 2.0 * zeta * w * v) * dt;
      x += v * dt;
      if (std::abs(x) > 1e6) return true;
    }
    return false;
  };
  INFO("zeta " << zeta);
  CHECK_FALSE(grows(0.99 * limit));
  CHECK(grows(1.01 * limit));
}

TEST_CASE("the benchmark wire's damping ratio at its top axial mode is the input ratio", "[cable]") {
  // c = zeta l0 sqrt(EA m) makes the damping matrix proportional to the stiffness, c / l0 per segment
  // against EA / l0: the alternating mode at 2 sqrt(k / m_node) gets exactly zeta.
  const double zeta = GENERATE(0.0, 0.5, 1.0, 2.0);
  const auto m = damped_benchmark(zeta, model::Integrator::explicit_, std::nullopt, 1.0);
  const auto p = cable::line_properties(m, m.lines[0]);
  CHECK_THAT(p.highest_mode_damping_ratio + 1.0, WithinRel(zeta + 1.0, 1e-12));
  // Undamped, the limit is the axial wave's crossing time of a segment: 2.2 m at 1476.7 m/s, 1.49 ms.
  CHECK_THAT(p.explicit_step_limit, WithinRel(2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / 2.0 *
                                                  p.segment_length / p.axial_wave_speed,
                                              1e-12));
}

TEST_CASE("explicit runs on the damped benchmark wire are stable below the bound and not above it",
          "[cable][dynamics][slow]") {
  // Issue 19: with axial_damping_ratio 1 the automatic step (0.8 of the undamped bound, 1.19 ms) diverged
  // at t = 0.071 s. Now the automatic step (0.8 of the damped bound) and 0.95 of the bound must run and
  // match the implicit run, and 5 % above the bound the run must be unstable, which shows the bound is
  // not loose: the chain's top axial mode lies within cos(pi / 2N) = 0.9995 of the Gershgorin frequency
  // (fixed-fixed chain, N = 50), so there it grows by at least 1.11 a step (the step matrix at 1.05 h_c,
  // zeta = 2, the slowest case). Undamped it overflows (status diverged); damped, the growing alternating
  // mode slackens the low-tension segments near the anchor (313 N, a strain of 2e-5) and saturates there
  // (measured over 24 s: slack all the time, top tension max 22-26 % high at every zeta > 0), so instability
  // shows as a line that is slack where the converged run never is.
  const double zeta = GENERATE(0.0, 0.5, 1.0, 2.0);
  INFO("zeta " << zeta);
  const waves::StillWater water;
  const double duration = 20.0;  // the ramp (16 s) and half a heave cycle, through its crest
  const auto implicit = cable::simulate(damped_benchmark(zeta, model::Integrator::implicit, 0.01, duration),
                                        water, {.record_series = false});
  REQUIRE(implicit.status == cable::RunStatus::ok);
  REQUIRE(implicit.metrics.slack_time_fraction == 0.0);
  const auto automatic =
      cable::simulate(damped_benchmark(zeta, model::Integrator::explicit_, std::nullopt, duration), water,
                      {.record_series = false});
  INFO(automatic.message);
  REQUIRE(automatic.status == cable::RunStatus::ok);
  CHECK(automatic.time_step <= 0.8 * automatic.explicit_step_limit);
  CHECK(automatic.time_step > 0.75 * automatic.explicit_step_limit);  // shortened only to divide 0.1 s
  const double limit = automatic.explicit_step_limit;
  // The implicit run (10 ms, second order) is the reference: the two schemes agree within 0.5 % on the
  // undamped benchmark (test_convergence.cpp); measured here within 0.01 %.
  const auto close =
      cable::simulate(damped_benchmark(zeta, model::Integrator::explicit_, 0.95 * limit, duration), water,
                      {.record_series = false});
  for (const auto* r : {&automatic, &close}) {
    REQUIRE(r->status == cable::RunStatus::ok);
    CHECK(r->metrics.slack_time_fraction == 0.0);
    CHECK_THAT(r->metrics.top_tension_max, WithinRel(implicit.metrics.top_tension_max, 5e-3));
    CHECK_THAT(r->metrics.top_tension_std, WithinRel(implicit.metrics.top_tension_std, 5e-3));
  }

  const auto above =
      cable::simulate(damped_benchmark(zeta, model::Integrator::explicit_, 1.05 * limit, duration), water,
                      {.record_series = false});
  INFO(above.message << "; slack " << above.metrics.slack_time_fraction);
  CHECK((above.status == cable::RunStatus::diverged || above.metrics.slack_time_fraction > 0.5));
}

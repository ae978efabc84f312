// SPDX-License-Identifier: MIT
// A cable run in waves gives the same response with the wave kinematics sampled in time as with them
// evaluated at every node and step.
#include <catch2/catch.hpp>
#include <cstdint>
#include <memory>

#include "../../bench/benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sampled_kinematics.hpp"
#include "seacable/waves/sea_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// Issue 3's benchmark wire (110 m, 50 segments) with its fairlead at -5 m held still, so that the
/// tension varies by the waves alone, run in a JONSWAP sea of 100 m with every call of the kinematics
/// evaluated (exact), sampled at `tolerance` (sampled), and in still water (still, only when asked).
struct HeldWireRuns {
  cable::RunResult exact, sampled, still;
};

HeldWireRuns held_wire_runs(double hs, double tp, std::uint64_t realisation, model::Integrator integrator,
                            double duration, double tolerance, bool with_still) {
  const double depth = 100.0;
  waves::Discretisation d;
  d.duration = duration;
  const waves::RandomSea sea(std::make_shared<waves::Jonswap>(hs, tp), waves::Spreading(), 0.0, d, depth,
                             9.80665);
  const auto components = sea.realise({realisation, 0, 0, 0});
  const auto airy = std::make_shared<const waves::AiryWaves>(components);
  const waves::WavesAndCurrent exact(airy, waves::CurrentField({}, depth));
  const waves::WavesAndCurrent sampled(airy, waves::CurrentField({}, depth),
                                       std::make_shared<const waves::SamplingPlan>(components, tolerance));
  const waves::StillWater still;
  const cable::SimulateOptions options{.record_series = false, .steady_water = &still};
  auto model = bench::benchmark_case(50, integrator, std::nullopt, duration);
  model.points[1].kind = model::PointKind::fixed;
  model.points[1].motion.reset();
  HeldWireRuns runs{cable::simulate(model, exact, options), cable::simulate(model, sampled, options), {}};
  if (with_still) runs.still = cable::simulate(model, still, options);
  return runs;
}

}  // namespace

TEST_CASE("Sampled wave kinematics leave a cable run's tension statistics unchanged",
          "[cable][waves][slow]") {
  // Issue 3's benchmark wire (110 m, 50 segments), its fairlead at -5 m held still, in a JONSWAP sea of
  // Hs 3 m, Tp 9 s. The sampling tolerance, 1e-3 of the RMS water acceleration, enters the Morison
  // loads linearly (inertia) or nearly so (drag about a larger relative velocity); the tension statistics
  // are smoother still. The reference is the same run with every call evaluated (tolerance 0); the
  // statistics must agree within the tolerance itself (measured here: the standard deviation 5.8e-5
  // apart in the implicit run and 3.6e-4 in the explicit one, the others about 1e-6), the standard
  // deviation of the implicit run within 0.1 of it (below).
  const double tolerance = 1e-3;
  for (const auto& [integrator, duration] :
       {std::pair{model::Integrator::implicit, 200.0}, std::pair{model::Integrator::explicit_, 30.0}}) {
    const auto runs = held_wire_runs(3.0, 9.0, 1, integrator, duration, tolerance, true);
    const auto& a = runs.exact;
    const auto& b = runs.sampled;
    REQUIRE(a.status == cable::RunStatus::ok);
    REQUIRE(b.status == cable::RunStatus::ok);
    INFO(a.integrator << ": Tmax " << a.metrics.top_tension_max << " vs " << b.metrics.top_tension_max
                      << ", Tstd " << a.metrics.top_tension_std << " vs " << b.metrics.top_tension_std);
    CHECK_THAT(b.metrics.top_tension_max, WithinRel(a.metrics.top_tension_max, tolerance));
    CHECK_THAT(b.metrics.top_tension_min, WithinRel(a.metrics.top_tension_min, tolerance));
    // The standard deviation is the measure that a gain error of the kinematics moves at first order:
    // the cubic's own (SamplingPlan::gain) moved it by +0.38 of the tolerance in the implicit run. With it
    // taken out, what is left is the spread of (w D)^4 about its mean, uncorrelated with the kinematics:
    // 0.06 of the tolerance, measured, so 0.1 here. The explicit record is 30 s, 14 s after the ramp, a
    // transient in which the rest still shows (0.35 of the tolerance; 0.06 over 200 s): the tolerance.
    const double std_tolerance = integrator == model::Integrator::implicit ? 0.1 * tolerance : tolerance;
    CHECK_THAT(b.metrics.top_tension_std, WithinRel(a.metrics.top_tension_std, std_tolerance));
    CHECK_THAT(b.metrics.top_tension_mean, WithinRel(a.metrics.top_tension_mean, tolerance));
    // The waves alone move this line: in still water it hangs still, so the comparison above can fail.
    CHECK(runs.still.metrics.top_tension_std < 0.1 * a.metrics.top_tension_std);
  }
}

TEST_CASE("Sampled wave kinematics leave a cable's minimum tension under a deep trough unchanged",
          "[cable][waves][slow]") {
  // The same wire, fairlead held, in a JONSWAP sea of Hs 6 m, Tp 11 s whose deepest trough (6.4 m, 4.2
  // sigma, at 572 s) uncovers the top node (at -5 m) and sets the minimum tension. Interpolated through it,
  // at tolerance 1e-2, the minimum moved by 35 N (6.2e-3, 0.28 of the tension's standard deviation);
  // evaluated exactly there (SamplingPlan::deepest_trough), by 0.1 N. The minimum and the standard
  // deviation must agree with the all-exact run within 0.1 of the tolerance (measured: the minimum
  // 2.3e-5 apart, 6.2e-3 before the rule; the standard deviation 2.3e-4, 1.2e-3 before).
  const double tolerance = 1e-2;
  const auto runs = held_wire_runs(6.0, 11.0, 2, model::Integrator::implicit, 600.0, tolerance, false);
  const auto& a = runs.exact;
  const auto& b = runs.sampled;
  REQUIRE(a.status == cable::RunStatus::ok);
  REQUIRE(b.status == cable::RunStatus::ok);
  INFO("Tmin " << a.metrics.top_tension_min << " vs " << b.metrics.top_tension_min << ", Tstd "
               << a.metrics.top_tension_std << " vs " << b.metrics.top_tension_std);
  CHECK_THAT(b.metrics.top_tension_min, WithinRel(a.metrics.top_tension_min, 0.1 * tolerance));
  CHECK_THAT(b.metrics.top_tension_std, WithinRel(a.metrics.top_tension_std, 0.1 * tolerance));
}

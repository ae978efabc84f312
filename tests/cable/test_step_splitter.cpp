// SPDX-License-Identifier: MIT
// Step halving: a failed step is retried from its start state in halves, the run then goes on at its step.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "cable_test_support.hpp"
#include "seacable/cable/discretisation.hpp"
#include "seacable/cable/step_splitter.hpp"
#include "seacable/waves/water_kinematics.hpp"

using namespace seacable;

namespace {

/// Moves every coordinate by dt a step, and fails any step longer than `longest` after overwriting the state
/// with NaN, as a diverging explicit step does before it can tell.
class ShortStepsOnly final : public cable::Integrator {
 public:
  explicit ShortStepsOnly(double longest) : longest_(longest) {}
  void step(cable::CableSystem&, cable::MotionState& s, double dt, cable::Loads&) override {
    ++attempts;
    s.x.array() += dt;
    s.t += dt;
    if (dt > longest_) {
      s.x.setConstant(std::numeric_limits<double>::quiet_NaN());
      throw cable::DivergenceError("too long", s.t, 0.0);
    }
  }
  [[nodiscard]] const char* name() const noexcept override { return "test"; }
  int attempts = 0;

 private:
  double longest_;
};

}  // namespace

TEST_CASE("a failing step is retried in halves from where it started", "[cable]") {
  const auto m = testing::taut_string(10.0, 9.99, 4);
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  cable::Loads loads = system.make_loads();
  const Eigen::Matrix3Xd x0 = system.initial_positions();
  cable::MotionState state{0.0, x0, Eigen::Matrix3Xd::Zero(3, x0.cols()),
                           Eigen::Matrix3Xd::Zero(3, x0.cols())};
  cable::StepSplitter splitter;

  SECTION("a step that passes at a quarter is taken as four quarters, then the next at full length") {
    ShortStepsOnly integrator(0.3);
    splitter.advance(integrator, system, state, 1.0, loads);
    // 1 (fails), 0.5 (fails), 0.25 x 2, 0.5 (fails), 0.25 x 2: the failed attempts left no trace.
    CHECK(integrator.attempts == 7);
    CHECK(splitter.splits() == 3);
    CHECK(state.t == 1.0);
    CHECK(state.x.isApprox((x0.array() + 1.0).matrix(), 1e-15));
    ShortStepsOnly lenient(2.0);  // the normal step is tried again first
    splitter.advance(lenient, system, state, 1.0, loads);
    CHECK(lenient.attempts == 1);
    CHECK(state.t == 2.0);
  }
  SECTION("a step that fails even at 1/256 is rethrown, with the state of its start") {
    ShortStepsOnly integrator(1.0 / 1000.0);
    CHECK_THROWS_AS(splitter.advance(integrator, system, state, 1.0, loads), cable::DivergenceError);
    CHECK(integrator.attempts == cable::StepSplitter::max_depth + 1);
    CHECK(splitter.splits() == cable::StepSplitter::max_depth);
    CHECK(state.t == 0.0);
    CHECK(state.x == x0);
  }
}

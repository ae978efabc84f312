// SPDX-License-Identifier: MIT
// The optimiser on analytic objectives through the path a study takes (study::submit, statistics per sea
// state, aggregation, NLopt): each algorithm family recovers the known optimum to 1e-4.
#include <catch2/catch.hpp>

#include "analytic_problem.hpp"

using namespace seacable;
using namespace seacable::optimize;
using Catch::Matchers::WithinAbs;

namespace {

// The target: every family recovers the analytic optimum to 1e-4 in each variable. The local
// algorithms stop at xtol_rel 1e-9 of the scaled variables (6e-9 m here), far inside it.
constexpr double optimum_tolerance = 1e-4;

const Evaluation& best_of(const Result& r) {
  REQUIRE(r.best >= 0);
  return r.history.at(static_cast<std::size_t>(r.best));
}

}  // namespace

TEST_CASE("local algorithms find the quadratic's constrained optimum (0.5, 1.5)", "[optimize][slow]") {
  const auto [algorithm, local] =
      GENERATE(table<std::string, std::string>({{"LN_COBYLA", ""}, {"AUGLAG", "LN_BOBYQA"}}));
  CAPTURE(algorithm, local);
  auto s = testing::analytic_settings(true);
  s.problem.algorithm = algorithm, s.problem.local_algorithm = local;
  REQUIRE(check_algorithm(s.problem).empty());
  const study::MpiSession one;
  const auto r = run(one, s, testing::quadratic_run);
  const auto& best = best_of(r);
  UNSCOPED_INFO("evaluations " << r.history.size());
  CHECK(best.feasible);
  CHECK_THAT(best.x[0], WithinAbs(0.5, optimum_tolerance));
  CHECK_THAT(best.x[1], WithinAbs(1.5, optimum_tolerance));
  // The constraint is active: x0 + x1 = 2 at the optimum.
  CHECK_THAT(best.constraints[0], WithinAbs(2.0, 2 * optimum_tolerance));
  // Validation: the start and the optimum again on realisations 3..5.
  REQUIRE(r.validation.size() == 2);
  CHECK(r.validation[1].runs.front().realisation == 3);
  CHECK_THAT(r.validation[1].x[0], WithinAbs(best.x[0], 0.0));
}

TEST_CASE("unconstrained local algorithms find the quadratic's minimum (1, 2)", "[optimize]") {
  const auto algorithm = GENERATE(as<std::string>{}, "LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD", "LN_COBYLA");
  CAPTURE(algorithm);
  auto s = testing::analytic_settings(false);
  s.problem.algorithm = algorithm;
  const study::MpiSession one;
  const auto r = run(one, s, testing::quadratic_run);
  const auto& best = best_of(r);
  UNSCOPED_INFO("evaluations " << r.history.size());
  CHECK_THAT(best.x[0], WithinAbs(1.0, optimum_tolerance));
  CHECK_THAT(best.x[1], WithinAbs(2.0, optimum_tolerance));
}

// The global families within 1000 evaluations: on this function DIRECT-L, CRS2 and MLSL-LDS first come
// within 1e-4 of the minimum after 711, 688 and 783 evaluations (measured), so 1000 leaves a margin.
// ISRES, a stochastic ranking evolution strategy, needs tens of thousands and is left out.
TEST_CASE("global algorithms find the multimodal function's global minimum", "[optimize][slow]") {
  const auto [algorithm, local, evaluations] = GENERATE(table<std::string, std::string, std::int64_t>(
      {{"GN_DIRECT_L", "", 1000}, {"GN_CRS2_LM", "", 1000}, {"GN_MLSL_LDS", "LN_BOBYQA", 1000}}));
  CAPTURE(algorithm, local);
  auto s = testing::analytic_settings(false);
  s.problem.algorithm = algorithm, s.problem.local_algorithm = local;
  s.problem.stopping.max_evaluations = evaluations;
  s.realisations = 1;
  s.sea_state_weights = {1.0};
  if (algorithm == "GN_CRS2_LM") s.problem.stopping.xtol_rel = 0;
  REQUIRE(check_algorithm(s.problem).empty());
  const study::MpiSession one;
  const auto r = run(one, s, testing::multimodal_run);
  const auto& best = best_of(r);
  UNSCOPED_INFO("evaluations " << r.history.size());
  CHECK_THAT(best.x[0], WithinAbs(testing::multimodal_x0, optimum_tolerance));
  CHECK_THAT(best.x[1], WithinAbs(testing::multimodal_x1, optimum_tolerance));
}

TEST_CASE("several starts go out together and give the same history for any threads", "[optimize]") {
  auto s = testing::analytic_settings(true);
  s.problem.starts = 3;
  s.problem.stopping.max_evaluations = 40;
  const study::MpiSession one;
  study::ExecutorOptions one_thread, three_threads;
  three_threads.threads = 3;
  const auto a = run(one, s, testing::quadratic_run, one_thread);
  const auto b = run(one, s, testing::quadratic_run, three_threads);
  REQUIRE(a.history.size() == b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    CHECK(a.history[i].x == b.history[i].x);
    CHECK(a.history[i].objective == b.history[i].objective);
    CHECK(a.history[i].start == b.history[i].start);
  }
  REQUIRE(a.starts.size() == 3);
  // Every start asks for one point per round: 3 starts x 40 evaluations in about 40 rounds (+ validation).
  CHECK(a.history.size() == 120);
  CHECK(a.rounds <= 41);
  // Sobol starts differ from the given start and lie in the bounds.
  CHECK(a.starts[1].x0 != a.starts[0].x0);
  for (const auto& st : a.starts)
    for (double x : st.x0)
      CHECK((x >= -3.0 && x <= 3.0));
}

TEST_CASE("an algorithm that cannot take the problem is named", "[optimize]") {
  auto s = testing::analytic_settings(true);
  s.problem.algorithm = "LN_BOBYQA";
  CHECK_THAT(check_algorithm(s.problem), Catch::Matchers::Contains("takes no constraints"));
  s.problem.algorithm = "GN_MLSL_LDS";
  CHECK_THAT(check_algorithm(s.problem), Catch::Matchers::Contains("needs a local_algorithm"));
  s.problem.algorithm = "LN_COBYLAX";
  CHECK_THAT(check_algorithm(s.problem), Catch::Matchers::Contains("unknown"));
  s.problem.algorithm = "LD_MMA";
  CHECK_THAT(check_algorithm(s.problem), Catch::Matchers::Contains("gradient"));
}

TEST_CASE("a stop ends the optimisation with the rounds so far", "[optimize]") {
  auto s = testing::analytic_settings(true);
  s.problem.starts = 2;
  int calls = 0;
  study::ExecutorOptions options;
  options.stop_requested = [&calls] { return ++calls > 50; };
  const study::MpiSession one;
  const auto r = run(one, s, testing::quadratic_run, options);
  CHECK(r.stopped);
  CHECK(r.validation.empty());
  CHECK(r.history.size() < 6000);
}

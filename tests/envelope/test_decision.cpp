// SPDX-License-Identifier: MIT
// Decisions on the confidence bound: the Clopper-Pearson interval against its closed forms and a
// published value, and each statistic's pass / fail / undecided.
#include <catch2/catch.hpp>
#include <cmath>

#include "seacable/envelope/decision.hpp"

using namespace seacable;
using namespace seacable::envelope;

TEST_CASE("Clopper-Pearson intervals match their closed forms and a published value",
          "[envelope][decision]") {
  // 0 of n: [0, 1 - (alpha/2)^(1/n)]; n of n: [(alpha/2)^(1/n), 1] (the beta quantiles reduce to powers).
  for (const int n : {1, 5, 20, 100}) {
    const auto none = clopper_pearson(0, n, 0.9);
    CHECK(none.low == 0.0);
    CHECK_THAT(none.high, Catch::Matchers::WithinRel(1.0 - std::pow(0.05, 1.0 / n), 1e-12));
    const auto all = clopper_pearson(n, n, 0.9);
    CHECK_THAT(all.low, Catch::Matchers::WithinRel(std::pow(0.05, 1.0 / n), 1e-12));
    CHECK(all.high == 1.0);
  }
  // Clopper & Pearson (1934) / every statistics table: 2 of 10 at 95 % is [0.0252, 0.5561]
  // (scipy.stats.binomtest(2, 10).proportion_ci(0.95, 'exact') = 0.025210726, 0.556095462).
  const auto ci = clopper_pearson(2, 10, 0.95);
  CHECK_THAT(ci.low, Catch::Matchers::WithinAbs(0.025210726, 1e-8));
  CHECK_THAT(ci.high, Catch::Matchers::WithinAbs(0.556095462, 1e-8));
  CHECK(std::isnan(clopper_pearson(0, 0, 0.9).low));
}

TEST_CASE("a probability is judged on its Clopper-Pearson bound", "[envelope][decision]") {
  Criterion c;
  c.statistic = Statistic::probability, c.limit = 0.1;
  // 0 of 20 at 90 %: upper bound 1 - 0.05^(1/20) = 0.139 > 0.1: not shown yet; of 40: 0.072, shown.
  const std::vector<double> twenty(20, 0.0), forty(40, 0.0);
  CHECK(judge(c, 0.1, twenty, 0.9, 0, 1).decision == Decision::undecided);
  CHECK(judge(c, 0.1, forty, 0.9, 0, 1).decision == Decision::pass);
  std::vector<double> half(20, 0.0);
  for (std::size_t i = 0; i < 10; ++i)
    half[i] = 1.0;
  const auto o = judge(c, 0.1, half, 0.9, 0, 1);
  CHECK(o.estimate == 0.5);
  CHECK(o.decision == Decision::fail);
}

TEST_CASE("Gumbel and mean criteria decide on the side of the interval facing the limit",
          "[envelope][decision]") {
  std::vector<double> x;
  for (int i = 0; i < 40; ++i)
    x.push_back(100.0 + 10.0 * std::sin(1.3 * i));
  Criterion mpm;
  mpm.metric = "top_tension_max", mpm.statistic = Statistic::mpm;
  const auto o = judge(mpm, 1e9, x, 0.9, 200, 3);
  REQUIRE(std::isfinite(o.low));
  CHECK(o.low <= o.estimate);
  CHECK(o.estimate <= o.high);
  CHECK(o.decision == Decision::pass);
  CHECK(judge(mpm, o.low - 1.0, x, 0.9, 200, 3).decision == Decision::fail);
  CHECK(judge(mpm, 0.5 * (o.low + o.high), x, 0.9, 200, 3).decision == Decision::undecided);
  mpm.requirement = Requirement::at_least;  // a minimum to keep: the other side of the interval
  CHECK(judge(mpm, o.low - 1.0, x, 0.9, 200, 3).decision == Decision::pass);
  CHECK(judge(mpm, o.high + 1.0, x, 0.9, 200, 3).decision == Decision::fail);
  Criterion mean;
  mean.statistic = Statistic::mean;
  const auto m = judge(mean, 1e9, x, 0.9, 0, 0);
  // Student t with 39 degrees of freedom at 95 %: 1.684875 (tables; scipy.stats.t.ppf(0.95, 39)).
  const auto s = study::summarise(x, {});
  CHECK_THAT(m.high - m.estimate, Catch::Matchers::WithinRel(1.684875 * s.std / std::sqrt(40.0), 1e-6));
  const std::vector<double> one{1.0};
  CHECK(judge(mean, 2.0, one, 0.9, 0, 0).decision == Decision::undecided);  // no spread from one value
}

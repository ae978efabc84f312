// SPDX-License-Identifier: MIT
// The plan: run ids to cases and realisations, the design rules, and seeds that do not depend on the design.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "seacable/study/plan.hpp"
#include "seacable/study/run_case.hpp"

using namespace seacable;
using study::DesignRule;
using study::Factor;
using study::FactorValue;

namespace {
Factor levels(std::string path, std::vector<FactorValue> values) {
  Factor f;
  f.path = std::move(path);
  f.values = std::move(values);
  return f;
}
Factor uniform(double low, double high) {
  Factor f;
  f.path = "x";
  f.low = low;
  f.high = high;
  return f;
}
}  // namespace

TEST_CASE("a grid crosses every level, the first factor slowest", "[study][plan]") {
  study::Study s;
  s.factors = {levels("a", {1.0, 2.0}), levels("b", {10.0, 20.0, std::string("w")})};
  const auto points = study::design_points(s);
  REQUIRE(points.size() == 6);
  CHECK(std::get<double>(points[0][0]) == 1.0);
  CHECK(std::get<double>(points[0][1]) == 10.0);
  CHECK(std::get<std::string>(points[2][1]) == "w");
  CHECK(std::get<double>(points[3][0]) == 2.0);
  s.factors.clear();
  CHECK(study::design_points(s).size() == 1);  // the base model alone
}

TEST_CASE("run ids map to consecutive realisations of consecutive cases", "[study][plan]") {
  study::Study s;
  s.factors = {levels("a", {1.0, 2.0, 3.0})};
  s.sea_states = {{1.0, 8.0, 0.0, 1.0}, {2.0, 9.0, 0.0, 1.0}};
  s.realisations = 4;
  const study::Plan plan(s);
  REQUIRE(plan.runs() == 3 * 2 * 4);
  REQUIRE(plan.cases() == 6);
  std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t>> seen;
  for (std::int64_t r = 0; r < plan.runs(); ++r) {
    const auto run = plan.run(r);
    CHECK(run.run_id == r);
    CHECK(run.case_id == run.design * plan.sea_states() + run.sea_state);
    CHECK(r == run.case_id * plan.realisations() + run.realisation);
    seen.insert({run.design, run.sea_state, run.realisation});
  }
  CHECK(seen.size() == static_cast<std::size_t>(plan.runs()));  // every combination exactly once
  CHECK_THROWS(plan.run(plan.runs()));
}

TEST_CASE("a Latin hypercube puts one sample in each stratum of each factor", "[study][plan]") {
  study::Study s;
  s.design = DesignRule::latin_hypercube;
  s.samples = 50;
  s.seed = 11;
  s.factors = {uniform(0.0, 1.0), uniform(100.0, 200.0)};
  const auto points = study::design_points(s);
  REQUIRE(points.size() == 50);
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<int> count(50, 0);
    for (const auto& p : points) {
      const double u = (std::get<double>(p[j]) - s.factors[j].low) / (s.factors[j].high - s.factors[j].low);
      count[static_cast<std::size_t>(std::floor(u * 50))]++;
    }
    CHECK(std::all_of(count.begin(), count.end(), [](int c) { return c == 1; }));
  }
  CHECK(study::design_points(s) == points);  // the same seed plans the same points
  s.seed = 12;
  CHECK(study::design_points(s) != points);
}

TEST_CASE("Sobol points fill the square more evenly than chance", "[study][plan]") {
  study::Study s;
  s.design = DesignRule::sobol;
  s.samples = 64;
  s.factors = {uniform(0.0, 1.0), uniform(0.0, 1.0)};
  const auto points = study::design_points(s);
  REQUIRE(points.size() == 64);
  // A (0, m, 2)-net in base 2: each of the 8 x 8 cells of side 1/8 holds one of points 0..63 of the
  // sequence (Sobol's construction; Dick & Pillichshammer, Digital Nets and Sequences, 2010, ch. 4).
  // Boost's engine skips point 0, the origin, and so gives points 1..64: exactly, the origin's cell is
  // empty, the cell of point 64 (x = 1/128, the van der Corput point of 64) holds two, and the other 62
  // hold one each. Measured so; the check is exact.
  std::vector<int> cells(64, 0);
  for (const auto& p : points) {
    const auto i = static_cast<std::size_t>(std::floor(std::get<double>(p[0]) * 8));
    const auto j = static_cast<std::size_t>(std::floor(std::get<double>(p[1]) * 8));
    cells[i * 8 + j]++;
  }
  CHECK(cells[0] == 0);
  CHECK(std::count(cells.begin(), cells.end(), 0) == 1);
  CHECK(std::count(cells.begin(), cells.end(), 2) == 1);
  CHECK(std::count(cells.begin(), cells.end(), 1) == 62);
}

TEST_CASE("sampled normal and lognormal factors have the stated mean and spread", "[study][plan]") {
  study::Study s;
  s.design = DesignRule::latin_hypercube;
  s.samples = 2000;
  Factor normal, lognormal;
  normal.distribution = study::Distribution::normal, normal.mean = 5000.0, normal.std = 250.0;
  lognormal.distribution = study::Distribution::lognormal, lognormal.mean = 2.0, lognormal.std = 0.5;
  s.factors = {normal, lognormal};
  const auto points = study::design_points(s);
  for (std::size_t j = 0; j < 2; ++j) {
    double sum = 0, sum2 = 0;
    for (const auto& p : points)
      sum += std::get<double>(p[j]), sum2 += std::get<double>(p[j]) * std::get<double>(p[j]);
    const double mean = sum / 2000.0, sd = std::sqrt(sum2 / 2000.0 - mean * mean);
    // Stratified sampling reproduces the moments far better than the 1/sqrt(n) of plain sampling; a
    // tolerance of 2 % of sigma for the mean and 2 % for sigma is several times the plain standard error
    // of the mean (sigma/sqrt(2000) = 2.2 %) divided by the variance reduction of stratification.
    CHECK(mean == Approx(s.factors[j].mean).margin(0.02 * s.factors[j].std));
    CHECK(sd == Approx(s.factors[j].std).epsilon(0.02));
  }
}

TEST_CASE("a run's sea does not depend on its design unless designs are decorrelated", "[study][plan]") {
  model::Model m;
  m.sea.emplace();
  study::RunSpec a{5, 2, 0, 1, 3}, b{29, 10, 4, 1, 3};
  CHECK(study::run_key(m, 42, a).design == study::run_key(m, 42, b).design);
  CHECK(study::run_key(m, 42, a).sea_state == 1);
  CHECK(study::run_key(m, 42, a).realisation == 3);
  CHECK(study::run_key(m, 42, a).study_seed == 42);
  m.sea->realisation.decorrelate_designs = true;
  CHECK(study::run_key(m, 42, a).design != study::run_key(m, 42, b).design);
}

// SPDX-License-Identifier: MIT
// Design points (grid, cases, Latin hypercube, Sobol) and the arithmetic from run ids to runs.
#include "seacable/study/plan.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace seacable::study {
namespace {

/// The value of a factor at probability u in (0, 1) of its distribution.
double quantile(const Factor& f, double u) {
  switch (f.distribution) {
    case Distribution::uniform:
      return f.low + u * (f.high - f.low);
    case Distribution::normal:
      return boost::math::quantile(boost::math::normal(f.mean, f.std), u);
    case Distribution::lognormal: {
      // Parameters of log(x) from the mean and standard deviation of x itself.
      const double sigma2 = std::log1p((f.std * f.std) / (f.mean * f.mean));
      const double mu = std::log(f.mean) - 0.5 * sigma2;
      return std::exp(boost::math::quantile(boost::math::normal(mu, std::sqrt(sigma2)), u));
    }
  }
  throw std::logic_error("unknown distribution");
}

/// A double in [0, 1) from the top 53 bits: std::mt19937_64's output sequence is fixed by the standard,
/// whereas std::uniform_real_distribution and std::shuffle are not, so both are done by hand.
double unit(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

std::vector<std::vector<FactorValue>> latin_hypercube(const Study& study) {
  const auto n = static_cast<std::size_t>(study.samples);
  std::mt19937_64 engine(static_cast<std::uint64_t>(study.seed));
  std::vector<std::vector<FactorValue>> points(n, std::vector<FactorValue>(study.factors.size()));
  std::vector<std::size_t> strata(n);
  for (std::size_t j = 0; j < study.factors.size(); ++j) {
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t i = n; i > 1; --i)  // Fisher-Yates
      std::swap(strata[i - 1], strata[static_cast<std::size_t>(unit(engine) * static_cast<double>(i))]);
    for (std::size_t i = 0; i < n; ++i) {
      // A random point of the stratum, never its lower edge, so that a normal quantile is finite.
      const double u =
          (static_cast<double>(strata[i]) + std::max(unit(engine), 0x1.0p-53)) / static_cast<double>(n);
      points[i][j] = quantile(study.factors[j], u);
    }
  }
  return points;
}

std::vector<std::vector<FactorValue>> sobol(const Study& study) {
  const auto n = static_cast<std::size_t>(study.samples);
  const std::size_t dimension = study.factors.size();
  boost::random::sobol engine(dimension);
  std::vector<std::vector<FactorValue>> points(n, std::vector<FactorValue>(dimension));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < dimension; ++j) {
      // Half a unit in the last place off the lattice point, so that u is never exactly 0.
      const double u = (static_cast<double>(engine()) + 0.5) * 0x1.0p-64;
      points[i][j] = quantile(study.factors[j], u);
    }
  return points;
}

std::vector<std::vector<FactorValue>> grid(const Study& study) {
  std::vector<std::vector<FactorValue>> points{{}};
  for (const auto& factor : study.factors) {
    std::vector<std::vector<FactorValue>> next;
    next.reserve(points.size() * factor.values.size());
    for (const auto& point : points)
      for (const auto& value : factor.values) {
        next.push_back(point);
        next.back().push_back(value);
      }
    points = std::move(next);
  }
  return points;
}

}  // namespace

std::vector<std::vector<FactorValue>> design_points(const Study& study) {
  if (study.factors.empty()) return {{}};
  switch (study.design) {
    case DesignRule::grid:
      return grid(study);
    case DesignRule::cases:
      return study.cases;
    case DesignRule::latin_hypercube:
      return latin_hypercube(study);
    case DesignRule::sobol:
      return sobol(study);
  }
  throw std::logic_error("unknown design rule");
}

Plan::Plan(const Study& study)
    : points_(design_points(study)),
      sea_state_count_(study.sea_states.empty() ? 1 : static_cast<std::int64_t>(study.sea_states.size())),
      realisations_(study.realisations) {
  if (realisations_ < 1) throw std::invalid_argument("a study needs at least one realisation per case");
}

RunSpec Plan::run(std::int64_t run_id) const {
  if (run_id < 0 || run_id >= runs()) throw std::out_of_range("run id " + std::to_string(run_id));
  RunSpec r;
  r.run_id = run_id;
  r.case_id = run_id / realisations_;
  r.realisation = run_id % realisations_;
  r.design = r.case_id / sea_state_count_;
  r.sea_state = r.case_id % sea_state_count_;
  return r;
}

std::vector<RunSpec> Plan::runs(std::int64_t first, std::int64_t count) const {
  std::vector<RunSpec> out;
  out.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i)
    out.push_back(run(first + i));
  return out;
}

}  // namespace seacable::study

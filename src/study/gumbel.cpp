// SPDX-License-Identifier: MIT
// Maximum-likelihood Gumbel (EV type I, maxima) fit by the profile equation for the scale.
#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>

#include "seacable/study/statistics.hpp"

namespace seacable::study {

namespace {

constexpr double not_defined = std::numeric_limits<double>::quiet_NaN();
constexpr std::uintmax_t max_root_iterations = 100;

// Weighted mean of z with weights exp(-z / b), computed with exp(-(z - zmin) / b) <= 1 so that nothing
// overflows however small b gets.
double weighted_mean(const std::vector<double>& z, double zmin, double b) {
  double s0 = 0.0, s1 = 0.0;
  for (double zi : z) {
    const double w = std::exp(-(zi - zmin) / b);
    s0 += w;
    s1 += w * zi;
  }
  return s1 / s0;
}

}  // namespace

GumbelFit fit_gumbel(std::span<const double> maxima) {
  std::vector<double> z;
  z.reserve(maxima.size());
  for (double x : maxima)
    if (std::isfinite(x)) z.push_back(x);
  if (z.size() < 2) return {};

  // The likelihood equations are equivariant under x -> (x - m) / s, so solve for standardised data
  // (mean 0, std 1, scale ~0.8): tensions of ~1e6 N would otherwise put exp(-x / beta) out of range and make
  // the bracket depend on the unit.
  const double n = static_cast<double>(z.size());
  double m = 0.0;
  for (double x : z)
    m += x;
  m /= n;
  double ss = 0.0;
  for (double x : z)
    ss += (x - m) * (x - m);
  const double s = std::sqrt(ss / (n - 1.0));
  if (!(s > 0.0) || !std::isfinite(s)) return {};
  double zmin = 0.0;
  for (double& zi : z) {
    zi = (zi - m) / s;
    zmin = std::min(zmin, zi);
  }
  if (!(zmin < 0.0)) return {};  // spread too small to survive the standardisation

  // Profile equation g(b) = b - mean(z) + sum z e^{-z/b} / sum e^{-z/b} = 0 with mean(z) = 0. g is strictly
  // increasing (d/db of the weighted mean is its weighted variance / b^2), tends to zmin < 0 as b -> 0 and
  // is >= b + zmin, so the unique root lies in (0, -zmin].
  const auto g = [&](double b) { return b + weighted_mean(z, zmin, b); };
  double hi = -2.0 * zmin;
  double g_hi = g(hi);
  double lo = -1e-3 * zmin;
  double g_lo = g(lo);
  for (int i = 0; i < 60 && g_lo >= 0.0; ++i) {
    lo *= 0.5;
    g_lo = g(lo);
  }
  if (!(g_lo < 0.0 && g_hi > 0.0)) return {};

  std::uintmax_t iterations = max_root_iterations;
  double b = not_defined;
  try {
    const auto [a, c] = boost::math::tools::toms748_solve(
        g, lo, hi, g_lo, g_hi,
        boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 4), iterations);
    b = 0.5 * (a + c);
  } catch (...) {  // Boost reports a failed evaluation by throwing; here it means "no fit", not an error
    return {};
  }
  if (iterations >= max_root_iterations || !(b > 0.0) || !std::isfinite(b)) return {};

  // mu = -b ln(mean e^{-z/b}), again with the weights shifted by zmin.
  double s0 = 0.0;
  for (double zi : z)
    s0 += std::exp(-(zi - zmin) / b);
  const double mu_z = zmin - b * std::log(s0 / n);
  GumbelFit fit;
  fit.location = m + s * mu_z;
  fit.scale = s * b;
  fit.converged = std::isfinite(fit.location) && std::isfinite(fit.scale);
  if (!fit.converged) return {};
  return fit;
}

double gumbel_quantile(const GumbelFit& fit, double non_exceedance) {
  if (!fit.converged || !(non_exceedance > 0.0 && non_exceedance < 1.0)) return not_defined;
  return fit.location - fit.scale * std::log(-std::log(non_exceedance));
}

}  // namespace seacable::study

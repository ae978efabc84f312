// SPDX-License-Identifier: MIT
// Spectral moments and periods by quadrature (Boost.Math Gauss-Kronrod), split at the spectrum's features.
#include "seacable/waves/spectrum.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace seacable::waves {
namespace {

constexpr double quadrature_tolerance = 1e-11;
constexpr unsigned quadrature_depth = 20;

/// Integral of omega^n S over [a, b], b possibly infinite, split at the features inside (a, b).
double integrate(const Spectrum& spectrum, int n, double a, double b) {
  std::vector<double> cuts{a};
  for (double f : spectrum.features())
    if (f > a && f < b) cuts.push_back(f);
  cuts.push_back(b);
  const auto f = [&](double w) { return w > 0.0 ? std::pow(w, n) * spectrum.density(w) : 0.0; };
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    sum += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
        f, cuts[i], cuts[i + 1], quadrature_depth, quadrature_tolerance);
  return sum;
}

}  // namespace

double spectral_moment(const Spectrum& spectrum, int n) {
  if (n < 0 || n > 3) throw std::invalid_argument("spectral_moment: order must be in [0, 3]");
  return integrate(spectrum, n, 0.0, std::numeric_limits<double>::infinity());
}

double band_energy(const Spectrum& spectrum, double omega_low, double omega_high) {
  return integrate(spectrum, 0, omega_low, omega_high);
}

SpectralParameters spectral_parameters(const Spectrum& spectrum) {
  const double m0 = spectral_moment(spectrum, 0);
  const double m1 = spectral_moment(spectrum, 1);
  const double m2 = spectral_moment(spectrum, 2);
  // The peak: the largest density among the features, refined by Brent's method around it.
  double peak = 0.0, best = -1.0;
  const auto features = spectrum.features();
  for (double f : features)
    if (spectrum.density(f) > best) best = spectrum.density(f), peak = f;
  if (peak > 0.0) {
    const auto negative = [&](double w) { return -spectrum.density(w); };
    const double refined = boost::math::tools::brent_find_minima(negative, 0.8 * peak, 1.2 * peak, 40).first;
    if (spectrum.density(refined) > best) peak = refined;  // keep the feature when Brent finds nothing higher
  }
  const double two_pi = 2.0 * std::numbers::pi;
  return {4.0 * std::sqrt(m0), peak > 0.0 ? two_pi / peak : 0.0, two_pi * std::sqrt(m0 / m2),
          two_pi * m0 / m1};
}

}  // namespace seacable::waves

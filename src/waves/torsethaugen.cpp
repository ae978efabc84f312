// SPDX-License-Identifier: MIT
// Torsethaugen two-peak spectrum: partition of Hs between wind sea and swell, and the peak shapes.
#include "seacable/waves/torsethaugen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace seacable::waves {
namespace {

double peak_density(const SpectralPeak& p, double omega) {
  if (p.hs <= 0.0) return 0.0;
  const double x = omega * p.tp / (2.0 * std::numbers::pi);
  if (!(x > 0.05)) return 0.0;  // exp(-x^-4) underflows
  const double x4 = x * x * x * x;
  const double normalisation =
      p.gamma > 1.0 ? (1.0 + 1.1 * std::pow(std::log(p.gamma), 1.19)) / p.gamma : 1.0;
  const double sigma = x < 1.0 ? 0.07 : 0.09;
  const double d = (x - 1.0) / sigma;
  const double enhancement = p.gamma > 1.0 ? std::pow(p.gamma, std::exp(-0.5 * d * d)) : 1.0;
  return p.hs * p.hs * p.tp / (16.0 * 2.0 * std::numbers::pi) * 3.26 * normalisation / x4 *
         std::exp(-1.0 / x4) * enhancement;
}

}  // namespace

Torsethaugen::Torsethaugen(double hs, double tp, double gravity) {
  if (!(hs > 0.0) || !(tp > 0.0)) throw std::invalid_argument("Torsethaugen: Hs and Tp must be > 0");
  const double tf = 6.6 * std::cbrt(hs);  // peak period of a fully developed wind sea
  const double tl = 2.0 * std::sqrt(hs);  // lower limit of Tp
  const double tu = 25.0;                 // upper limit of Tp
  const double two_pi_over_g = 2.0 * std::numbers::pi / gravity;
  wind_dominated_ = tp <= tf;
  if (wind_dominated_) {
    const double el = std::clamp((tf - tp) / (tf - tl), 0.0, 1.0);
    const double r = 0.3 * std::exp(-(el / 0.5) * (el / 0.5)) + 0.7;
    const double h1 = r * hs;
    peaks_[0] = {h1, tp, std::max(1.0, 35.0 * std::pow(two_pi_over_g * h1 / (tp * tp), 6.0 / 7.0))};
    peaks_[1] = {std::sqrt(1.0 - r * r) * hs, tf + 2.0, 1.0};
  } else {
    const double eu = std::clamp((tp - tf) / (tu - tf), 0.0, 1.0);
    const double r = 0.4 * std::exp(-(eu / 0.3) * (eu / 0.3)) + 0.6;
    const double g1 = 35.0 * std::pow(two_pi_over_g * hs / (tf * tf), 6.0 / 7.0) * (1.0 + 6.0 * eu);
    peaks_[0] = {r * hs, tp, std::max(1.0, g1)};
    const double h2 = std::sqrt(1.0 - r * r) * hs;
    peaks_[1] = {h2, 6.6 * std::cbrt(h2), 1.0};
  }
}

double Torsethaugen::density(double omega) const {
  return peak_density(peaks_[0], omega) + peak_density(peaks_[1], omega);
}

std::vector<double> Torsethaugen::features() const {
  std::vector<double> f;
  for (const auto& p : peaks_)
    if (p.hs > 0.0) f.push_back(2.0 * std::numbers::pi / p.tp);
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace seacable::waves

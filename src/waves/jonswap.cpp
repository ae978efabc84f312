// SPDX-License-Identifier: MIT
// JONSWAP / Pierson-Moskowitz densities and the DNV-RP-C205 period relations.
#include "seacable/waves/jonswap.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace seacable::waves {

double dnv_gamma(double hs, double tp) {
  const double phi = tp / std::sqrt(hs);
  if (phi <= 3.6) return 5.0;
  if (phi < 5.0) return std::exp(5.75 - 1.15 * phi);
  return 1.0;
}

double dnv_tz_over_tp(double g) {
  return 0.6673 + g * (0.05037 + g * (-0.006230 + g * 0.0003341));
}

double dnv_t1_over_tp(double g) {
  return 0.7303 + g * (0.04936 + g * (-0.006556 + g * 0.0003610));
}

// For S = A w^-5 exp(-B w^-4): m_n = (A/4) B^((n-4)/4) Gamma((4-n)/4), with B = 5/4 wp^4.
double pm_tz_over_tp() {
  return std::pow(1.25 * std::numbers::pi, -0.25);
}

double pm_t1_over_tp() {
  return 1.0 / (std::pow(1.25, 0.25) * std::tgamma(0.75));
}

Jonswap::Jonswap(double hs, double tp, std::optional<double> gamma)
    : hs_(hs), tp_(tp), gamma_(gamma ? *gamma : dnv_gamma(hs, tp)), omega_p_(2.0 * std::numbers::pi / tp) {
  if (!(hs > 0.0) || !(tp > 0.0)) throw std::invalid_argument("JONSWAP: Hs and Tp must be > 0");
  if (!(gamma_ >= 1.0 && gamma_ <= 10.0)) throw std::invalid_argument("JONSWAP: gamma must be in [1, 10]");
  normalisation_ = (1.0 - 0.287 * std::log(gamma_)) * 5.0 / 16.0 * hs * hs * std::pow(omega_p_, 4);
}

Jonswap Jonswap::from_mean_period(double hs, double period, PeriodKind kind, std::optional<double> gamma) {
  if (kind == PeriodKind::tp) return Jonswap(hs, period, gamma);
  const auto ratio = [kind](double g) {
    return kind == PeriodKind::tz ? dnv_tz_over_tp(g) : dnv_t1_over_tp(g);
  };
  if (gamma) return Jonswap(hs, period / ratio(*gamma), gamma);
  // Tp * ratio(gamma(Tp)) - period is increasing in Tp; the ratios lie in [0.66, 0.90] for gamma in [1, 5].
  double lo = period / 0.95, hi = period / 0.6;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid * ratio(dnv_gamma(hs, mid)) < period ? lo : hi) = mid;
  }
  return Jonswap(hs, 0.5 * (lo + hi));
}

double Jonswap::density(double omega) const {
  const double x = omega / omega_p_;
  if (!(x > 0.05)) return 0.0;  // exp(-1.25 x^-4) < 1e-86000 below: zero, and no 0 * inf
  const double x4 = x * x * x * x;
  const double pm = normalisation_ / (x4 * x * std::pow(omega_p_, 5)) * std::exp(-1.25 / x4);
  if (gamma_ == 1.0) return pm;
  const double sigma = omega <= omega_p_ ? 0.07 : 0.09;
  const double d = (x - 1.0) / sigma;
  return pm * std::pow(gamma_, std::exp(-0.5 * d * d));
}

std::optional<std::pair<double, double>> Jonswap::band_in_closed_form(double tail_fraction) const {
  // Energy below omega of the PM part: E exp(-1.25 x^-4), E = A_g Hs^2 / 16 (its integral to infinity).
  const double e = normalisation_ / (5.0 * std::pow(omega_p_, 4));
  const double m0 = gamma_ == 1.0 ? e : spectral_moment(*this, 0);
  const double share = tail_fraction * m0 / e;
  if (!(share > 0.0 && share < 0.5)) return std::nullopt;
  const double x_low = std::pow(-1.25 / std::log(share), 0.25);
  const double x_high = std::pow(-1.25 / std::log1p(-share), 0.25);
  // The peak factor g^exp(-d^2 / 2) must be 1 over each tail; it falls monotonically away from the peak, so
  // its excess at the edge bounds the tail energy's relative error, and the edge moves by less than a
  // tenth of that (the log of the tail energy changes by 5 x^-5 per unit x at the low edge, more above).
  const auto excess = [this](double x) {
    const double d = (x - 1.0) / (x <= 1.0 ? 0.07 : 0.09);
    return std::exp(-0.5 * d * d) * std::log(gamma_);
  };
  if (excess(x_low) > 1e-5 || excess(x_high) > 1e-5) return std::nullopt;
  return std::pair{x_low * omega_p_, x_high * omega_p_};
}

Jonswap pierson_moskowitz(double hs, double period, PeriodKind kind) {
  switch (kind) {
    case PeriodKind::tp:
      return Jonswap(hs, period, 1.0);
    case PeriodKind::tz:
      return Jonswap(hs, period / pm_tz_over_tp(), 1.0);
    case PeriodKind::t1:
      return Jonswap(hs, period / pm_t1_over_tp(), 1.0);
  }
  throw std::invalid_argument("pierson_moskowitz: unknown period kind");
}

}  // namespace seacable::waves

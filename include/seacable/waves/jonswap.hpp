// SPDX-License-Identifier: MIT
// JONSWAP and Pierson-Moskowitz spectra as in DNV-RP-C205 sec. 3.5.5, with the DNV period relations.
#pragma once

#include <optional>

#include "seacable/waves/spectrum.hpp"

namespace seacable::waves {

/// DNV-RP-C205 peak enhancement when none is given: 5 for Tp/sqrt(Hs) <= 3.6, exp(5.75 - 1.15 Tp/sqrt(Hs))
/// between 3.6 and 5, 1 from 5 (Tp in s, Hs in m). Continuous at 5; at 3.6 the middle branch gives
/// exp(1.61) = 5.003, a 0.06 % step, as in the standard.
[[nodiscard]] double dnv_gamma(double hs, double tp);

/// DNV-RP-C205 fits for the JONSWAP spectrum, valid for gamma in [1, 7):
/// Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3.
[[nodiscard]] double dnv_tz_over_tp(double gamma);
/// T1/Tp = 0.7303 + 0.04936 g - 0.006556 g^2 + 0.0003610 g^3.
[[nodiscard]] double dnv_t1_over_tp(double gamma);

/// The exact ratios of the Pierson-Moskowitz spectrum, from its moments in closed form:
/// Tz/Tp = (5 pi / 4)^(-1/4) = 0.71038, T1/Tp = 1 / ((5/4)^(1/4) Gamma(3/4)) = 0.77177.
[[nodiscard]] double pm_tz_over_tp();
[[nodiscard]] double pm_t1_over_tp();

/// Which mean period a sea state is given by, when not by Tp.
enum class PeriodKind { tp, tz, t1 };

/// S(w) = A_g S_PM(w) g^exp(-0.5 ((w - wp) / (s wp))^2), S_PM(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4),
/// A_g = 1 - 0.287 ln(g), s = 0.07 for w <= wp and 0.09 above. A_g is DNV's approximate normalisation:
/// 4 sqrt(m0) is within 0.15 % of Hs for gamma in [1, 5] and 0.9 % low at gamma = 7. With gamma = 1 this
/// is the Pierson-Moskowitz (Bretschneider, ISSC) spectrum, exactly normalised.
class Jonswap final : public Spectrum {
 public:
  /// hs [m] > 0, tp [s] > 0, gamma [-] in [1, 10]; none = dnv_gamma(hs, tp).
  Jonswap(double hs, double tp, std::optional<double> gamma = std::nullopt);
  /// From a mean period (Tz or T1) by the DNV fits above, with gamma given or from the DNV rule (then the
  /// Tp that reproduces the period with its own automatic gamma, found by bisection; the product
  /// Tp * ratio(gamma(Tp)) increases with Tp on every branch, so the root is unique).
  [[nodiscard]] static Jonswap from_mean_period(double hs, double period, PeriodKind kind,
                                                std::optional<double> gamma = std::nullopt);

  [[nodiscard]] double density(double omega) const override;
  [[nodiscard]] std::vector<double> features() const override { return {omega_p_}; }
  /// The tails are Pierson-Moskowitz's (the peak factor g^r is within 1e-5 of 1 there, checked; none
  /// otherwise), whose energy below omega is A_g Hs^2 / 16 exp(-5/4 (omega_p / omega)^4).
  [[nodiscard]] std::optional<std::pair<double, double>> band_in_closed_form(
      double tail_fraction) const override;
  [[nodiscard]] double hs() const { return hs_; }
  [[nodiscard]] double tp() const { return tp_; }
  [[nodiscard]] double gamma() const { return gamma_; }

 private:
  double hs_, tp_, gamma_, omega_p_, normalisation_;
};

/// Pierson-Moskowitz (also called Bretschneider, and ISSC when written with T1): JONSWAP with gamma = 1.
/// The mean periods convert with the exact PM ratios, not the fits.
[[nodiscard]] Jonswap pierson_moskowitz(double hs, double period, PeriodKind kind = PeriodKind::tp);

}  // namespace seacable::waves

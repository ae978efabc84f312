// SPDX-License-Identifier: MIT
// The Torsethaugen two-peak spectrum (wind sea plus swell), simplified model of Torsethaugen & Haver (2004).
#pragma once

#include <array>

#include "seacable/waves/spectrum.hpp"

namespace seacable::waves {

/// One peak of the Torsethaugen model: significant height, peak period and peak enhancement.
struct SpectralPeak {
  double hs = 0.0;     ///< m
  double tp = 0.0;     ///< s
  double gamma = 1.0;  ///< -
};

/// S(w) = sum over the two peaks j of (1/2 pi) (H_j^2 T_j / 16) G0 A_g x^-4 exp(-x^-4) g^exp(-(x-1)^2/(2
/// s^2)), x = w T_j / 2 pi, G0 = 3.26, A_g = (1 + 1.1 (ln g)^1.19) / g, s = 0.07 below the peak and 0.09
/// above; the primary peak is at Tp, H_1^2 + H_2^2 = Hs^2. The sea is wind dominated for Tp <= Tf = 6.6
/// Hs^(1/3) and swell dominated above. The constants (6.6, 2, 25, 0.7, 0.5, 35, 2, 0.6, 0.3, 6) are those of
/// Torsethaugen's model fitted to Statfjord (North Sea) data; valid for Hs up to about 11 m and Tp in
/// [3, 20] s. The published normalisation (G0, A_g) leaves 4 sqrt(m0) up to 1.8 % above Hs, as the standard's
/// formulation does (tests/waves/test_torsethaugen.cpp).
class Torsethaugen final : public Spectrum {
 public:
  /// hs [m] > 0, tp [s] > 0, gravity [m/s^2] (enters the wind-sea steepness).
  Torsethaugen(double hs, double tp, double gravity = 9.81);
  [[nodiscard]] double density(double omega) const override;
  [[nodiscard]] std::vector<double> features() const override;
  /// The primary peak (at Tp) and the secondary one.
  [[nodiscard]] const std::array<SpectralPeak, 2>& peaks() const { return peaks_; }
  [[nodiscard]] bool wind_dominated() const { return wind_dominated_; }

 private:
  std::array<SpectralPeak, 2> peaks_;
  bool wind_dominated_;
};

}  // namespace seacable::waves

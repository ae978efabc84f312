// SPDX-License-Identifier: MIT
// Torsethaugen against an independent evaluation of the published formulas, and the origin of its Hm0 error.
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "seacable/waves/torsethaugen.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable::waves;

namespace {

/// The published normalisation applied to one peak's shape: G0 A_g times the integral over x = w Tp / 2 pi
/// of x^-4 exp(-x^-4) g^exp(-(x-1)^2 / (2 s^2)), which would be 1 if G0 and A_g were exact.
double normalised_peak_area(double gamma) {
  using boost::math::quadrature::gauss_kronrod;
  const auto shape = [gamma](double x) {
    const double s = x < 1.0 ? 0.07 : 0.09, d = (x - 1.0) / s;
    return std::pow(x, -4.0) * std::exp(-std::pow(x, -4.0)) * std::pow(gamma, std::exp(-0.5 * d * d));
  };
  const double area =
      gauss_kronrod<double, 61>::integrate(shape, 0.2, 1.0, 15, 1e-14) +
      gauss_kronrod<double, 61>::integrate(shape, 1.0, 2.0, 15, 1e-14) +
      gauss_kronrod<double, 61>::integrate(shape, 2.0, std::numeric_limits<double>::infinity(), 15, 1e-14);
  const double a_gamma = gamma > 1.0 ? (1.0 + 1.1 * std::pow(std::log(gamma), 1.19)) / gamma : 1.0;
  return 3.26 * a_gamma * area;
}

}  // namespace

TEST_CASE("Torsethaugen equals an independent evaluation of Torsethaugen & Haver (2004)",
          "[waves][spectrum]") {
  // Reference values: the simplified model of Torsethaugen & Haver (2004, ISOPE 2004-JSC-193) as written
  // out in CFDwavemaker's torsethaugen2004 (github.com/oystelan/CFDwavemaker, Wavespectra.cpp: per-Hz form
  // S(f) = sum H_j^2 T_j / 16 G0 A_g ..., constants 6.6, 2, 25, 0.7, 0.5, 35, 2, 0.6, 0.3, 6, g = 9.81),
  // evaluated in Python (double precision) and divided by 2 pi for S(w). Neither the DNV-RP-C205 text nor
  // a published table of values is in shared/reference, so this checks the transcription, not the source.
  struct Value {
    double hs, tp, omega, density;
  };
  for (const Value v : {Value{4, 8, 0.3, 0.00454236296579507}, Value{4, 8, 0.5, 0.627631544312496},
                        Value{4, 8, 0.7, 1.39626683855687}, Value{4, 8, 0.9, 1.18764197326191},
                        Value{4, 8, 1.2, 0.458275725372955}, Value{4, 15, 0.3, 0.234786415698727},
                        Value{4, 15, 0.5, 1.18753958473258}, Value{4, 15, 0.7, 1.11214474693949},
                        Value{4, 15, 0.9, 0.644247313499582}, Value{4, 15, 1.2, 0.247052975798554}}) {
    INFO("Hs " << v.hs << " Tp " << v.tp << " w " << v.omega);
    CHECK_THAT(Torsethaugen(v.hs, v.tp, 9.81).density(v.omega), WithinRel(v.density, 1e-12));
  }
}

TEST_CASE("Torsethaugen: 4 sqrt(m0) departs from Hs exactly as the published normalisation does",
          "[waves][spectrum]") {
  // With gamma = 1 the shape integrates in closed form to Gamma(3/4) / 4, so G0 = 3.26 (rounded from
  // 1 / 0.30635 = 3.2643) leaves 0.13 % of m0 out.
  CHECK_THAT(normalised_peak_area(1.0), WithinRel(3.26 * std::tgamma(0.75) / 4.0, 1e-10));
  // The fit A_g = (1 + 1.1 (ln g)^1.19) / g over-normalises the enhanced peak: by 3.2 % of m0 at g = 2,
  // 3.1 % at 3.3, 1.3 % at 5; most, 3.56 %, near g = 2.5. That, not the code, is why 4 sqrt(m0) exceeds
  // Hs: by up to sqrt(1.0356) - 1 = 1.8 % (1.55 % at Hs 11 m, Tp 13 s). The reference areas are an
  // independent evaluation of the same integral: mpmath 1.2 tanh-sinh quadrature at 30 digits over
  // [0, 0.5, 0.9, 1] and [1, 1.1, 1.5, 2, inf]; the Gauss-Kronrod sums above agree with them to 1e-13
  // (measured), checked to 1e-12.
  CHECK_THAT(normalised_peak_area(2.0), WithinRel(1.03217271074684, 1e-12));
  CHECK_THAT(normalised_peak_area(3.3), WithinRel(1.03060719469777, 1e-12));
  CHECK_THAT(normalised_peak_area(5.0), WithinRel(1.01257432721681, 1e-12));
  for (const auto& [hs, tp] : {std::pair{4.0, 8.0}, std::pair{6.0, 10.0}, std::pair{4.0, 15.0},
                               std::pair{2.0, 18.0}, std::pair{11.0, 13.0}, std::pair{1.0, 4.0}}) {
    const Torsethaugen s(hs, tp);
    const auto& p = s.peaks();
    // m0 = sum H_j^2 / 16 times the peak's normalised area: the spectrum's Hm0 follows to quadrature
    // accuracy.
    const double expected = std::sqrt(p[0].hs * p[0].hs * normalised_peak_area(p[0].gamma) +
                                      p[1].hs * p[1].hs * normalised_peak_area(1.0));
    INFO("Hs " << hs << " Tp " << tp << " gamma " << p[0].gamma);
    CHECK_THAT(spectral_parameters(s).hm0, WithinRel(expected, 1e-7));
    CHECK_THAT(spectral_parameters(s).hm0, WithinRel(hs, 1.8e-2));
  }
}

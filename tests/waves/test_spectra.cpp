// SPDX-License-Identifier: MIT
// Spectra against DNV-RP-C205 relations, closed-form Pierson-Moskowitz moments and the seed-002 ITTC form.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/tabulated_spectrum.hpp"
#include "seacable/waves/torsethaugen.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable::waves;

namespace {
// Issue 4: Hs = 4 sqrt(m0) and the DNV period ratios within 0.5 %. Measured errors of DNV's A_gamma and
// of its polynomial fits are below 0.22 % for gamma in [1, 5] (0.9 % on Hs at gamma = 7, outside the test).
constexpr double dnv_tolerance = 5e-3;
// Quadrature of the moments is accurate to about 1e-10; closed forms are checked to 1e-8.
constexpr double quadrature_tolerance = 1e-8;
}  // namespace

TEST_CASE("JONSWAP: Hs = 4 sqrt(m0) and Tz/Tp, T1/Tp follow the DNV-RP-C205 fits", "[waves][spectrum]") {
  const double gamma = GENERATE(1.0, 2.0, 3.3, 5.0);
  const Jonswap s(3.0, 9.0, gamma);
  const auto p = spectral_parameters(s);
  INFO("gamma = " << gamma);
  CHECK_THAT(p.hm0, WithinRel(3.0, dnv_tolerance));
  CHECK_THAT(p.tp, WithinRel(9.0, 1e-6));
  CHECK_THAT(p.tz / p.tp, WithinRel(dnv_tz_over_tp(gamma), dnv_tolerance));
  CHECK_THAT(p.t1 / p.tp, WithinRel(dnv_t1_over_tp(gamma), dnv_tolerance));
}

TEST_CASE("Pierson-Moskowitz moments match their closed forms", "[waves][spectrum]") {
  const auto s = pierson_moskowitz(2.5, 11.0);
  const auto p = spectral_parameters(s);
  CHECK_THAT(p.hm0, WithinRel(2.5, quadrature_tolerance));
  CHECK_THAT(p.tz / p.tp, WithinRel(pm_tz_over_tp(), quadrature_tolerance));
  CHECK_THAT(p.t1 / p.tp, WithinRel(pm_t1_over_tp(), quadrature_tolerance));
  CHECK_THAT(pm_tz_over_tp(), WithinRel(0.71037, 1e-5));  // RP-H103: Tp = 1.4 Tz; exactly 1.4077
  // Given by Tz or T1, the spectrum reproduces that period.
  CHECK_THAT(spectral_parameters(pierson_moskowitz(2.5, 7.0, PeriodKind::tz)).tz,
             WithinRel(7.0, quadrature_tolerance));
  CHECK_THAT(spectral_parameters(pierson_moskowitz(2.5, 8.0, PeriodKind::t1)).t1,
             WithinRel(8.0, quadrature_tolerance));
}

TEST_CASE("ISSC form equals the ITTC two-parameter spectrum of the seed-002 paper", "[waves][spectrum]") {
  // seed-002 digest sec. 2: S = 173 H^2 / T1^4 w^-5 exp(-691 / T1^4 w^-4); its constants are rounded to
  // 3 figures (exact 172.8 and 691.2), hence 0.3 %.
  const double h = 3.0, t1 = 8.0;
  const auto s = pierson_moskowitz(h, t1, PeriodKind::t1);
  for (double w : {0.5, 0.7, 0.9, 1.2, 2.0}) {
    const double ittc = 173.0 * h * h / std::pow(t1, 4) * std::pow(w, -5) *
                        std::exp(-691.0 / std::pow(t1, 4) / std::pow(w, 4));
    CHECK_THAT(s.density(w), WithinRel(ittc, 3e-3));
  }
  CHECK_THAT(s.tp() / t1, WithinRel(1.2958, 1e-4));  // the digest's derived Tp = 1.2958 T1
}

TEST_CASE("DNV gamma rule at its three branches", "[waves][spectrum]") {
  CHECK(dnv_gamma(4.0, 3.0 * 2.0) == 5.0);  // Tp / sqrt(Hs) = 3 <= 3.6
  CHECK(dnv_gamma(4.0, 3.6 * 2.0) == 5.0);  // at the boundary
  CHECK_THAT(dnv_gamma(4.0, 4.2 * 2.0), WithinRel(std::exp(5.75 - 1.15 * 4.2), 1e-14));
  CHECK_THAT(dnv_gamma(4.0, 4.999999 * 2.0), WithinRel(1.0, 1e-5));  // continuous at 5
  CHECK_THAT(dnv_gamma(4.0, 3.600001 * 2.0), WithinRel(5.0, 1e-3));  // exp(1.61) = 5.003: a 0.06 % step
  CHECK(dnv_gamma(4.0, 6.0 * 2.0) == 1.0);
  CHECK(Jonswap(4.0, 8.4).gamma() == dnv_gamma(4.0, 8.4));  // used when gamma is absent
}

TEST_CASE("JONSWAP given by Tz with the automatic gamma reproduces Tz", "[waves][spectrum]") {
  const double hs = 4.0;
  for (double tz : {5.0, 6.5, 8.0, 11.0}) {  // spans all three gamma branches
    const auto s = Jonswap::from_mean_period(hs, tz, PeriodKind::tz);
    INFO("Tz = " << tz << ", Tp = " << s.tp() << ", gamma = " << s.gamma());
    CHECK_THAT(s.gamma(), WithinRel(dnv_gamma(hs, s.tp()), 1e-12));
    CHECK_THAT(s.tp() * dnv_tz_over_tp(s.gamma()), WithinRel(tz, 1e-10));
    CHECK_THAT(spectral_parameters(s).tz, WithinRel(tz, dnv_tolerance));
  }
  const auto t1 = Jonswap::from_mean_period(hs, 8.0, PeriodKind::t1, 3.3);
  CHECK_THAT(t1.tp(), WithinRel(8.0 / dnv_t1_over_tp(3.3), 1e-14));
}

TEST_CASE("Torsethaugen: energy split between the peaks, primary peak at Tp", "[waves][spectrum]") {
  struct Case {
    double hs, tp;
    bool wind;
  };
  for (const Case c :
       {Case{4.0, 8.0, true}, Case{6.0, 10.0, true}, Case{4.0, 15.0, false}, Case{2.0, 18.0, false}}) {
    const Torsethaugen s(c.hs, c.tp);
    INFO("Hs = " << c.hs << ", Tp = " << c.tp);
    CHECK(s.wind_dominated() == c.wind);
    const auto& pk = s.peaks();
    CHECK_THAT(pk[0].hs * pk[0].hs + pk[1].hs * pk[1].hs, WithinRel(c.hs * c.hs, 1e-12));
    CHECK(pk[0].tp == c.tp);
    // The published normalisation (G0, A_gamma) leaves 4 sqrt(m0) 0.1 to 1.4 % above Hs in these cases
    // (up to 1.8 % over the model's range: test_torsethaugen.cpp).
    CHECK_THAT(spectral_parameters(s).hm0, WithinRel(c.hs, 1.5e-2));
    // The primary peak dominates near 2 pi / Tp.
    const double wp = 2.0 * std::numbers::pi / c.tp;
    CHECK(s.density(wp) > s.density(0.8 * wp));
    CHECK(s.density(wp) > s.density(1.2 * wp));
  }
}

TEST_CASE("a tabulated spectrum interpolates linearly and integrates exactly", "[waves][spectrum]") {
  const TabulatedSpectrum s({{0.4, 0.0}, {0.6, 2.0}, {1.0, 1.0}, {1.5, 0.0}});
  CHECK_THAT(s.density(0.5), WithinRel(1.0, 1e-14));
  CHECK(s.density(0.3) == 0.0);
  CHECK(s.density(1.6) == 0.0);
  // Trapezoids: 0.2 * 1 + 0.4 * 1.5 + 0.5 * 0.5 = 1.05.
  CHECK_THAT(spectral_moment(s, 0), WithinRel(1.05, 1e-12));
  CHECK_THROWS(TabulatedSpectrum({{0.4, 1.0}, {0.4, 2.0}}));
}

TEST_CASE("JONSWAP's energy band in closed form equals the band found by quadrature and bisection",
          "[waves][spectrum]") {
  // The reference: energy_band's bisection to 1e-7 of the frequency on adaptive integrals (1e-10); the
  // closed form leaves out the peak factor in the tails, within 1e-5 of 1 there, which moves an edge by
  // under 1e-6 (jonswap.cpp). Checked at 1e-6.
  const double gamma = GENERATE(1.0, 2.0, 3.3, 5.0);
  const double tail = GENERATE(1e-4, 1e-5, 1e-6);  // 1e-4: the frequency domain's
  const Jonswap s(2.5, 9.0, gamma);
  const auto closed = s.band_in_closed_form(tail);
  INFO("gamma = " << gamma << ", tail = " << tail);
  REQUIRE(closed);
  const auto [lo, hi] = energy_band(s, tail);
  CHECK_THAT(closed->first, WithinRel(lo, 1e-6));
  CHECK_THAT(closed->second, WithinRel(hi, 1e-6));
}

TEST_CASE("JONSWAP gives no closed-form band where its tails reach into the peak", "[waves][spectrum]") {
  // 30 % of m0 below the low edge: the peak factor (gamma 5) is far from 1 there.
  CHECK_FALSE(Jonswap(2.5, 9.0, 5.0).band_in_closed_form(0.3));
  // A plain PM spectrum has no peak factor: its band is closed form for any share below one half.
  const auto pm = Jonswap(2.5, 9.0, 1.0);
  const auto [lo, hi] = energy_band(pm, 0.3);
  CHECK_THAT(pm.band_in_closed_form(0.3)->first, WithinRel(lo, 1e-6));
  CHECK_THAT(pm.band_in_closed_form(0.3)->second, WithinRel(hi, 1e-6));
}

// SPDX-License-Identifier: MIT
// Ship-point motion from RAOs: the issue-4 checks (heave RAO 1, pure roll, long waves, response spectrum).
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numbers>

#include "seacable/vessel/crane_tip_series.hpp"
#include "seacable/vessel/rao_response.hpp"
#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/fourier_synthesis.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;
using namespace seacable::vessel;

namespace {
constexpr double g = 9.81;
const double inf = std::numeric_limits<double>::infinity();

waves::WaveComponents irregular(double duration, std::size_t components, std::uint64_t realisation) {
  waves::Discretisation d;
  d.components = components;
  d.duration = duration;
  const waves::RandomSea sea(std::make_shared<waves::Jonswap>(3.0, 8.0, 2.0), waves::Spreading(), 2.5, d, inf,
                             g);
  return sea.realise({11, 0, realisation, 0});
}

Rao6 only(Dof dof, std::complex<double> value) {
  Rao6 r{};
  r[static_cast<std::size_t>(dof)] = value;
  return r;
}
}  // namespace

TEST_CASE("a heave RAO of 1 gives crane-tip heave equal to the elevation at the reference point",
          "[vessel]") {
  const auto sea = irregular(600.0, 150, 0);
  const waves::AiryWaves field(sea);
  const ShipPlacement ship{{30.0, -20.0, 0.0}, 0.7};
  const Eigen::Vector3d tip(-35.0, 8.0, 25.0);
  const RaoPointMotion direct(sea, uniform_rao(only(Dof::heave, 1.0)), ship, tip);
  const auto series = crane_tip_series(sea, uniform_rao(only(Dof::heave, 1.0)), ship, tip, 0.1, 600.0);
  const double tip_z = 25.0;
  for (double t : {0.0, 13.3, 250.0, 599.9}) {
    const double eta = field.elevation(30.0, -20.0, t);
    CHECK_THAT(direct.at(t).position.z() - tip_z, WithinAbs(eta, 1e-10));
    CHECK_THAT(series.at(t).position.z() - tip_z, WithinAbs(eta, 1e-9));
    // No rotation: the horizontal position stays put.
    const Eigen::Vector3d rest = ship.position + Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * tip;
    CHECK((direct.at(t).position.head<2>() - rest.head<2>()).norm() < 1e-12);
  }
}

TEST_CASE("a pure roll RAO moves an offset crane tip on its lever arm", "[vessel]") {
  const double period = 12.0, amplitude_deg_per_m = 4.0, wave = 1.5;
  const auto sea = waves::regular_wave(2.0 * wave, period, std::numbers::pi / 2, 0.0, inf, g);
  const double roll_amplitude = amplitude_deg_per_m * std::numbers::pi / 180.0 * wave;
  const Eigen::Vector3d tip(-10.0, 12.0, 20.0);
  const RaoPointMotion m(sea, uniform_rao(only(Dof::roll, amplitude_deg_per_m * std::numbers::pi / 180.0)),
                         {}, tip);
  const double omega = 2.0 * std::numbers::pi / period;
  for (double t : {0.0, 1.0, 3.0, 7.7}) {
    const double phi = roll_amplitude * std::cos(omega * t);
    const auto s = m.at(t);
    CHECK_THAT(s.position.x(), WithinAbs(-10.0, 1e-12));
    CHECK_THAT(s.position.y(), WithinAbs(12.0 * std::cos(phi) - 20.0 * std::sin(phi), 1e-12));
    CHECK_THAT(s.position.z(), WithinAbs(12.0 * std::sin(phi) + 20.0 * std::cos(phi), 1e-12));
    // Velocity and acceleration are the derivatives of the position (O(h^2) central differences).
    const double h = 1e-4;
    const auto a = m.at(t - h), b = m.at(t + h);
    CHECK(((b.position - a.position) / (2 * h) - s.velocity).norm() < 1e-7);
    CHECK(((b.velocity - a.velocity) / (2 * h) - s.acceleration).norm() < 1e-7);
  }
}

TEST_CASE("all six DOF at once: velocity and acceleration consistent with position", "[vessel]") {
  Rao6 rao{std::polar(0.3, 0.1),  std::polar(0.2, -1.0),  std::polar(1.1, 0.4),
           std::polar(0.05, 2.0), std::polar(0.04, -0.5), std::polar(0.02, 1.2)};
  const auto sea = irregular(400.0, 60, 4);
  const RaoPointMotion m(sea, uniform_rao(rao), {{5, 5, 0}, 1.0}, {-40.0, 10.0, 30.0});
  const double h = 1e-4;
  for (double t : {2.0, 50.0, 333.0}) {
    const auto s = m.at(t), a = m.at(t - h), b = m.at(t + h);
    CHECK(((b.position - a.position) / (2 * h) - s.velocity).norm() < 1e-6);
    CHECK(((b.velocity - a.velocity) / (2 * h) - s.acceleration).norm() < 1e-6);
  }
}

TEST_CASE("the FFT crane-tip series matches the direct evaluation, at and between samples", "[vessel]") {
  Rao6 rao{std::polar(0.3, 0.1),   0.0, std::polar(1.0, 0.4), std::polar(0.03, 2.0),
           std::polar(0.02, -0.5), 0.0};
  const auto sea = irregular(1200.0, 200, 5);
  const ShipPlacement ship{{0, 0, 0}, 0.3};
  const Eigen::Vector3d tip(-30.0, 10.0, 25.0);
  const RaoPointMotion direct(sea, uniform_rao(rao), ship, tip);
  const auto series = crane_tip_series(sea, uniform_rao(rao), ship, tip, 0.1, 1200.0);
  for (double t : {0.0, 0.1, 100.0, 1199.9, 1200.0}) {
    CHECK((series.at(t).position - direct.at(t).position).norm() < 1e-9);
    CHECK((series.at(t).acceleration - direct.at(t).acceleration).norm() < 1e-9);
  }
  // Between samples the quintic interpolant errs by O(dt^6 w^6) of the motion: ~1e-6 m here.
  for (double t : {0.05, 417.037, 1000.0333}) {
    CHECK((series.at(t).position - direct.at(t).position).norm() < 1e-5);
    CHECK((series.at(t).velocity - direct.at(t).velocity).norm() < 1e-4);
    CHECK((series.at(t).acceleration - direct.at(t).acceleration).norm() < 1e-3);
  }
}

TEST_CASE("crane-tip heave: the response spectrum is |RAO|^2 S band by band", "[vessel]") {
  // A resonant heave RAO. Over one repeat period the periodogram of the FFT-synthesised heave in a band
  // equals sum_j |H(w_j)|^2 E_j over its bins, w_j the drawn frequencies; it differs from the integral of
  // |H|^2 S over the band by at most sum_j E_j (max - min of |H|^2 over bin j), which is the tolerance.
  const auto h = [](double w) {
    return 1.0 / std::complex<double>(1.0 - w * w / 0.64, 2.0 * 0.15 * w / 0.8);
  };
  std::vector<double> omega;
  std::vector<Rao6> values;
  for (int i = 0; i <= 400; ++i) {
    omega.push_back(0.01 * (i + 1));
    values.push_back(only(Dof::heave, h(omega.back())));
  }
  const RaoTable rao(omega, {0.0}, values);
  waves::Discretisation d;
  constexpr std::size_t bins = 128, per_band = 16;
  const double record = 4096.0;
  d.components = bins;
  d.duration = record;
  const waves::RandomSea random_sea(std::make_shared<waves::Jonswap>(3.0, 8.0, 2.0), waves::Spreading(), 0.0,
                                    d, inf, g);
  const auto sea = random_sea.realise({2, 0, 0, 0});
  const double dt = 0.5;
  REQUIRE(sea.repeat_period == record);
  const auto n = static_cast<std::size_t>(record / dt);
  const auto motion = crane_tip_series(sea, rao, {}, Eigen::Vector3d::Zero(), dt, record);
  std::vector<double> heave(n);
  for (std::size_t i = 0; i < n; ++i)
    heave[i] = motion.at(dt * static_cast<double>(i)).position.z();
  const double d_omega = 2.0 * std::numbers::pi / record;
  const double bin = (random_sea.omega_high() - random_sea.omega_low()) / static_cast<double>(bins);
  const auto h2 = [&](double w) { return std::norm(rao.at(w, 0.0)[2]); };
  for (std::size_t group = 0; group < bins / per_band; ++group) {
    const double lo = random_sea.omega_low() + per_band * bin * static_cast<double>(group),
                 hi = lo + per_band * bin;
    double periodogram = 0.0;
    for (auto m = static_cast<std::size_t>(std::ceil(lo / d_omega)); static_cast<double>(m) * d_omega < hi;
         ++m) {
      std::complex<double> x = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        x += heave[i] * std::polar(1.0, -static_cast<double>(m) * d_omega * dt * static_cast<double>(i));
      periodogram += 2.0 * std::norm(x) / static_cast<double>(n * n);
    }
    double expected = 0.0, bound = 0.0;
    for (std::size_t j = 0; j < per_band; ++j) {
      const double a = lo + bin * static_cast<double>(j);
      double e = 0.0, top = 0.0, bottom = 1e300;
      for (int q = 0; q < 200; ++q) {
        const double w = a + bin * (q + 0.5) / 200.0;
        const double weight = random_sea.spectrum().density(w) * bin / 200.0;
        e += weight, expected += h2(w) * weight;
        top = std::max(top, h2(w)), bottom = std::min(bottom, h2(w));
      }
      bound += e * (top - bottom);
    }
    INFO("band " << lo << " to " << hi << " rad/s: " << periodogram << " vs " << expected << " +- " << bound);
    CHECK_THAT(periodogram,
               WithinAbs(expected, bound + 1e-3 * expected));  // + midpoint-rule error of expected
  }
}

// The crane tip's acceleration tolerance (docs/waves-and-vessel.md), pinned: the check below uses this
// value, so that a change of vessel::crane_tip_tolerance fails here instead of loosening it silently.
constexpr double pinned_crane_tip_tolerance = 1e-5;

TEST_CASE("the automatic sample interval keeps the crane tip's acceleration within its tolerance",
          "[vessel]") {
  // The generic vessel in spread JONSWAP seas of short, middle and long period, its crane tip and a
  // fairlead below the keel: the series at sample_interval (the longest 1/q s whose quintic Hermite
  // interpolation errs by crane_tip_tolerance RMS in acceleration by the leading term of its remainder,
  // the finite rotations left out) against the exact motion at times incommensurate with it. Measured
  // (printed with -s): 0.3 to 0.8 of the tolerance.
  REQUIRE(crane_tip_tolerance == pinned_crane_tip_tolerance);
  const auto rao =
      read_rao_csv(std::string(SEACABLE_SOURCE_DIR) + "/studies/data/generic_ocv_rao.csv",
                   model::RaoPhase::lead, model::RaoHeading::towards, model::RaoRotationUnit::degrees);
  const ShipPlacement ship{{10.0, -5.0, 0.0}, 0.4};
  for (const double tp : {5.0, 9.0, 14.0}) {
    waves::Discretisation d;
    d.components = 200;
    d.duration = 600.0;
    const waves::RandomSea random_sea(std::make_shared<waves::Jonswap>(3.0, tp),
                                      waves::Spreading(waves::SpreadingKind::cos_2s, 4.0), 0.5, d, 100.0, g);
    const auto sea = random_sea.realise({4, 0, 0, 0});
    for (const Eigen::Vector3d& tip : {Eigen::Vector3d(-30.0, 15.0, 25.0), Eigen::Vector3d(0.0, 0.0, -5.0)}) {
      const double h = sample_interval(sea, rao, ship, tip);
      const double q = 1.0 / h;
      auto rest = static_cast<long>(std::lround(q));
      CHECK_THAT(q, WithinAbs(static_cast<double>(rest), 1e-9));
      for (const long p : {2L, 3L, 5L})
        while (rest % p == 0)
          rest /= p;
      CHECK(rest == 1);  // no prime factor above 5: the FFT length stays fast
      const auto series = crane_tip_series(sea, rao, ship, tip, h, 600.0);
      const RaoPointMotion exact(sea, rao, ship, tip);
      double e2 = 0.0, a2 = 0.0;
      for (int i = 0; i < 8000; ++i) {
        const double t = 0.0731 * i;
        const Eigen::Vector3d a = exact.at(t).acceleration;
        e2 += (series.at(t).acceleration - a).squaredNorm();
        a2 += a.squaredNorm();
      }
      const double error = std::sqrt(e2 / a2);
      INFO("Tp " << tp << " s, tip (" << tip.transpose() << "): interval " << h << " s, relative RMS error "
                 << error);
      CHECK(error <= pinned_crane_tip_tolerance);
      if (tp >= 9.0) CHECK(h >= 0.25);  // 2.5 times fewer samples than 0.1 s
    }
  }
}

TEST_CASE("the automatic sample interval is never finer than 1 / max_samples_per_second", "[vessel]") {
  // Heave RAO 1 in a short, steep sea (Tp 2 s): the interval the tolerance asks for is
  // shorter than the floor, which bounds the FFT's length.
  waves::Discretisation d;
  d.components = 100;
  d.duration = 600.0;
  const waves::RandomSea random_sea(std::make_shared<waves::Jonswap>(0.5, 2.0), waves::Spreading(), 0.0, d,
                                    inf, g);
  const auto sea = random_sea.realise({5, 0, 0, 0});
  const double h = sample_interval(sea, uniform_rao(only(Dof::heave, 1.0)), {}, Eigen::Vector3d::Zero());
  CHECK(h == 1.0 / max_samples_per_second);
  // and a tolerance a hundred times looser is met at a longer interval
  CHECK(sample_interval(sea, uniform_rao(only(Dof::heave, 1.0)), {}, Eigen::Vector3d::Zero(), 1e-3) > h);
}

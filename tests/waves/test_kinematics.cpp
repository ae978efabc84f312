// SPDX-License-Identifier: MIT
// Airy kinematics: dispersion relation, depth decay, deep-water limit, free-surface conditions, stretching.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numbers>

#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/dispersion.hpp"
#include "seacable/waves/sea_kinematics.hpp"
#include "seacable/waves/spreading.hpp"
#include "waves_test_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;
using namespace seacable::waves;

using seacable::testing::g;
namespace {
// Central differences with step h are O(h^2): for k ~ 0.1 and w ~ 1, h = 1e-3 gives ~1e-7 relative error.
constexpr double fd_tolerance = 1e-6;
}  // namespace

TEST_CASE("wave numbers satisfy the dispersion relation and its limits", "[waves][kinematics]") {
  for (double depth : {2.0, 20.0, 150.0, 3000.0}) {
    for (double omega : {0.05, 0.3, 0.8, 2.0, 6.0}) {
      const double k = wave_number(omega, depth, g);
      CHECK_THAT(g * k * std::tanh(k * depth), WithinRel(omega * omega, 1e-13));
    }
  }
  CHECK(wave_number(1.0, std::numeric_limits<double>::infinity(), g) == 1.0 / g);
  // Shallow water: with k0 = w / sqrt(g h) and x0 = k0 h, expanding tanh gives
  // k = k0 (1 + x0^2 / 6 + 11 x0^4 / 360 + ...). Here x0 = 0.0101: the x0^2 term is 1.7e-5 (what the
  // plain limit k0 leaves) and the next one 3.2e-10 (measured: 3.175e-10, as the series says), so the
  // two-term form must hold to 1e-9.
  const double k0 = 0.01 / std::sqrt(g * 10.0), x0 = k0 * 10.0;
  CHECK_THAT(wave_number(0.01, 10.0, g), WithinRel(k0 * (1.0 + x0 * x0 / 6.0), 1e-9));
}

TEST_CASE("velocities decay with depth as the cosh and sinh ratios", "[waves][kinematics]") {
  const double depth = 40.0, period = 9.0, a = 1.2;
  const auto sea = regular_wave(2.0 * a, period, 0.0, 0.0, depth, g);
  const AiryWaves field(sea, Stretching::vertical);
  const double omega = 2.0 * std::numbers::pi / period, k = sea.components[0].k;
  for (double z : {0.0, -5.0, -20.0, -39.0}) {
    // Under the crest (psi = 0) the horizontal velocity is a w cosh k(z+h) / sinh kh; a quarter period
    // later (psi = pi/2) the vertical velocity is -a w sinh k(z+h) / sinh kh.
    const auto crest = field.at({0.0, 0.0, z}, 0.0);
    const auto quarter = field.at({0.0, 0.0, z}, period / 4.0);
    CHECK_THAT(crest.velocity.x(),
               WithinRel(a * omega * std::cosh(k * (z + depth)) / std::sinh(k * depth), 1e-12));
    CHECK_THAT(quarter.velocity.z(),
               WithinRel(-a * omega * std::sinh(k * (z + depth)) / std::sinh(k * depth), 1e-12));
    CHECK_THAT(crest.acceleration.z(),
               WithinRel(-a * omega * omega * std::sinh(k * (z + depth)) / std::sinh(k * depth), 1e-12));
  }
  CHECK_THAT(field.at({0.0, 0.0, -depth}, period / 4.0).velocity.z(),
             WithinAbs(0.0, 1e-15));  // no flow into the seabed
}

TEST_CASE("deep water: e^{kz} decay, and finite depth tends to it", "[waves][kinematics]") {
  const double inf = std::numeric_limits<double>::infinity();
  const auto deep = regular_wave(3.0, 8.0, 0.4, 0.2, inf, g);
  const auto finite = regular_wave(3.0, 8.0, 0.4, 0.2, 2000.0, g);
  const AiryWaves a(deep, Stretching::vertical), b(finite, Stretching::vertical);
  const double k = deep.components[0].k, omega = deep.components[0].omega;
  CHECK_THAT(k, WithinRel(omega * omega / g, 1e-15));
  for (double z : {-1.0, -10.0, -60.0}) {
    const Eigen::Vector3d p(3.0, -7.0, z);
    const auto ma = a.at(p, 2.5), mb = b.at(p, 2.5);
    CHECK_THAT(ma.velocity.norm(), WithinRel(1.5 * omega * std::exp(k * z), 1e-12));  // circular orbits
    CHECK_THAT(mb.velocity.x(), WithinRel(ma.velocity.x(), 1e-12));
    CHECK_THAT(mb.acceleration.z(), WithinRel(ma.acceleration.z(), 1e-12));
  }
}

TEST_CASE("the field is incompressible, irrotational and meets the free-surface conditions",
          "[waves][kinematics]") {
  // Two crossing components at finite depth. At z = 0 linear theory requires w = d eta/dt (kinematic)
  // and du/dt_t + g dw/dx = 0, the x-derivative of phi_tt + g phi_z = 0 (dynamic and kinematic combined),
  // which holds only if every component obeys the dispersion relation.
  WaveComponents sea = regular_wave(2.0, 7.0, 0.3, 0.5, 60.0, g);
  sea.components.push_back(regular_wave(1.0, 11.0, -0.8, 1.0, 60.0, g).components[0]);
  const AiryWaves f(sea, Stretching::vertical);
  const double h = 1e-3, t = 4.2;
  const Eigen::Vector3d p(10.0, 4.0, -6.0);
  const auto d = [&](const Eigen::Vector3d& step, int comp) {
    return (f.at(p + step, t).velocity[comp] - f.at(p - step, t).velocity[comp]) / (2 * h);
  };
  const double div = d({h, 0, 0}, 0) + d({0, h, 0}, 1) + d({0, 0, h}, 2);
  CHECK_THAT(div, WithinAbs(0.0, fd_tolerance));
  CHECK_THAT(d({0, 0, h}, 0) - d({h, 0, 0}, 2), WithinAbs(0.0, fd_tolerance));  // curl, y component
  const auto ddt = [&](const Eigen::Vector3d& q, double tt) -> Eigen::Vector3d {
    return (f.at(q, tt + h).velocity - f.at(q, tt - h).velocity) / (2 * h);
  };
  CHECK((ddt(p, t) - f.at(p, t).acceleration).norm() < fd_tolerance);
  // Linear theory at z = 0 whatever the elevation (at_elevation with eta = 0 is the unstretched field).
  const Eigen::Vector3d s(10.0, 4.0, 0.0), dx(h, 0, 0);
  const auto lin = [&](const Eigen::Vector3d& q, double tt) { return f.at_elevation(q, tt, 0.0); };
  const double deta_dt = (f.elevation(s.x(), s.y(), t + h) - f.elevation(s.x(), s.y(), t - h)) / (2 * h);
  CHECK_THAT(lin(s, t).velocity.z(), WithinAbs(deta_dt, fd_tolerance));
  const double dax_dt = (lin(s, t + h).acceleration.x() - lin(s, t - h).acceleration.x()) / (2 * h);
  const double dw_dx = (lin(s + dx, t).velocity.z() - lin(s - dx, t).velocity.z()) / (2 * h);
  CHECK_THAT(dax_dt + g * dw_dx, WithinAbs(0.0, 1e-5));
}

TEST_CASE("Wheeler stretching puts the z = 0 kinematics at the surface; no water above it",
          "[waves][kinematics]") {
  const auto sea = regular_wave(4.0, 10.0, 0.0, 0.0, 80.0, g);
  const AiryWaves wheeler(sea, Stretching::wheeler), vertical(sea, Stretching::vertical);
  const double eta = wheeler.elevation(0, 0, 0);
  REQUIRE_THAT(eta, WithinRel(2.0, 1e-14));  // crest at the origin
  CHECK_THAT(wheeler.at({0, 0, eta}, 0).velocity.x(),
             WithinRel(vertical.at({0, 0, 0}, 0).velocity.x(), 1e-12));
  CHECK(wheeler.at({0, 0, eta + 0.01}, 0).velocity.norm() == 0.0);
  // Halfway down the stretched column z' = h (z - eta) / (h + eta).
  const double z = -30.0, zs = 80.0 * (z - eta) / (80.0 + eta);
  CHECK_THAT(wheeler.at({0, 0, z}, 0).velocity.x(),
             WithinRel(vertical.at({0, 0, zs}, 0).velocity.x(), 1e-12));
}

TEST_CASE("waves plus current: the sum, with the current stretched like the waves", "[waves][kinematics]") {
  const auto sea = regular_wave(2.0, 9.0, 0.0, 0.0, 100.0, g);
  auto waves = std::make_shared<const AiryWaves>(sea);
  model::Current current{
      .profile = model::CurrentProfile::power_law, .surface_speed = 0.8, .heading = std::numbers::pi / 2};
  const WavesAndCurrent both(waves, CurrentField(current, 100.0));
  const CurrentField alone(current, 100.0);
  const Eigen::Vector3d p(0.0, 0.0, -20.0);
  const double eta = waves->elevation(0, 0, 0);
  const auto m = both.at(p, 0.0);
  const double zs = waves->stretched_z(p.z(), eta);
  CHECK_THAT(m.velocity.x(), WithinRel(waves->at(p, 0.0).velocity.x(), 1e-14));
  CHECK_THAT(m.velocity.y(), WithinRel(alone.speed(zs), 1e-14));
  CHECK_THAT(both.at({0, 0, eta - 1e-9}, 0.0).velocity.y(),
             WithinRel(0.8, 1e-9));  // surface speed at the crest
  CHECK(both.at({0, 0, eta + 0.1}, 0.0).velocity.norm() == 0.0);
  CHECK(both.elevation(0, 0, 0) == eta);
}

TEST_CASE("spreading functions are normalised and sampled by their inverse CDF", "[waves][kinematics]") {
  for (const auto& [kind, exponent] :
       {std::pair{SpreadingKind::cos_2s, 8.0}, std::pair{SpreadingKind::cos_2s, 1.0},
        std::pair{SpreadingKind::cos_n, 2.0}, std::pair{SpreadingKind::cos_n, 5.0}}) {
    const Spreading d(kind, exponent);
    double integral = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
      integral +=
          d.density(-std::numbers::pi + (i + 0.5) * 2 * std::numbers::pi / n) * 2 * std::numbers::pi / n;
    CHECK_THAT(integral, WithinRel(1.0, 1e-8));
  }
  // cos^2: F(a) = 1/2 + (a + sin a cos a) / pi on [-pi/2, pi/2].
  const Spreading c2(SpreadingKind::cos_n, 2.0);
  for (double a : {-1.2, -0.4, 0.0, 0.7, 1.5}) {
    const double u = 0.5 + (a + std::sin(a) * std::cos(a)) / std::numbers::pi;
    CHECK_THAT(c2.sample(u), WithinAbs(a, 2e-3));
  }
  CHECK(Spreading().sample(0.3) == 0.0);
}

// SPDX-License-Identifier: MIT
// The vectorised kinematics sums against the plain sum of the Airy formulas with the C library's functions.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>

#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "waves_test_support.hpp"

using namespace seacable::waves;

using seacable::testing::g;
using seacable::testing::spread_sea;
namespace {

// Each term differs from the plain one by a few ulp of its size, plus the rounding of the phase psi, which
// the two compute in a different order: a few ulp of |psi| (1e-11 rad at 3 h and w = 3 rad/s, 1e-9 rad at
// 2e6 s). Relative to the sum of |terms|: 1e-13 + 4 eps max |psi|.
double sum_tolerance(const WaveComponents& sea, const Eigen::Vector3d& p, double t) {
  double psi = 0.0;
  for (const auto& c : sea.components)
    psi = std::max(psi, c.omega * t + c.k * (std::abs(p.x()) + std::abs(p.y())) + std::abs(c.phase));
  return 1e-13 + 4.0 * std::numeric_limits<double>::epsilon() * psi;
}

struct Reference {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), acceleration = Eigen::Vector3d::Zero();
  double eta = 0.0, velocity_scale = 0.0, acceleration_scale = 0.0, eta_scale = 0.0;
  // The size of the terms AiryWaves leaves out at this depth (k |z'| > 30: each under 2 e^-30 of a w).
  double velocity_skipped = 0.0, acceleration_skipped = 0.0;
};

/// The Airy sums term by term with std::cos, std::sin, std::cosh and std::sinh, Wheeler-stretched.
Reference direct_sum(const WaveComponents& sea, const Eigen::Vector3d& p, double t) {
  Reference r;
  const bool deep = std::isinf(sea.depth);
  for (const auto& c : sea.components) {
    const double psi =
        c.omega * t - c.k * (p.x() * std::cos(c.heading) + p.y() * std::sin(c.heading)) + c.phase;
    r.eta += c.amplitude * std::cos(psi);
    r.eta_scale += c.amplitude;
  }
  const double zs = std::min(deep ? p.z() - r.eta : sea.depth * (p.z() - r.eta) / (sea.depth + r.eta), 0.0);
  for (const auto& c : sea.components) {
    const double psi =
        c.omega * t - c.k * (p.x() * std::cos(c.heading) + p.y() * std::sin(c.heading)) + c.phase;
    const double fc =
        deep ? std::exp(c.k * zs) : std::cosh(c.k * (zs + sea.depth)) / std::sinh(c.k * sea.depth);
    const double fs =
        deep ? std::exp(c.k * zs) : std::sinh(c.k * (zs + sea.depth)) / std::sinh(c.k * sea.depth);
    const double aw = c.amplitude * c.omega, aw2 = aw * c.omega;
    const Eigen::Vector3d heading(std::cos(c.heading), std::sin(c.heading), 0.0);
    r.velocity += aw * fc * std::cos(psi) * heading - aw * fs * std::sin(psi) * Eigen::Vector3d::UnitZ();
    r.acceleration +=
        -aw2 * fc * std::sin(psi) * heading - aw2 * fs * std::cos(psi) * Eigen::Vector3d::UnitZ();
    r.velocity_scale += aw * fc;
    r.acceleration_scale += aw2 * fc;
    if (c.k * -zs > 30.0) r.velocity_skipped += aw * fc, r.acceleration_skipped += aw2 * fc;
  }
  return r;
}

}  // namespace

TEST_CASE("vectorised kinematics equal the direct sum of the components", "[waves][kinematics]") {
  // 40 m: every component feels the seabed; 300 m: long waves do, short ones not; deep water: none. 600
  // components take the two-pass path (more than the 512 phases kept on the stack).
  const auto [depth, components] =
      GENERATE(std::pair{40.0, 200}, std::pair{300.0, 200},
               std::pair{std::numeric_limits<double>::infinity(), 200}, std::pair{300.0, 600});
  const auto sea = spread_sea(depth, static_cast<std::size_t>(components));
  const AiryWaves field(sea);
  const double bottom = std::isinf(depth) ? -200.0 : -depth;
  // Times from 0 to past 3 h, and 2e6 s (phases beyond the vectorised reduction: the C library's path).
  for (const double t : {0.0, 17.3, 3600.5, 10799.9, 2.0e6}) {
    for (const double z : {2.0, 0.5, -1.0, -7.5, -25.0, 0.5 * bottom, 0.999 * bottom}) {
      const Eigen::Vector3d p(-40.0 + 0.37 * t / 100.0, 12.0, z);
      const Reference ref = direct_sum(sea, p, t);
      const double tolerance = sum_tolerance(sea, p, t);
      CAPTURE(depth, components, t, z, tolerance);
      CHECK(std::abs(field.elevation(p.x(), p.y(), t) - ref.eta) <= tolerance * ref.eta_scale);
      const auto [motion, eta] = field.with_elevation(p, t);
      CHECK(std::abs(eta - ref.eta) <= tolerance * ref.eta_scale);
      if (z > ref.eta) {
        CHECK(motion.velocity.norm() == 0.0);  // above the surface
        continue;
      }
      for (int i = 0; i < 3; ++i) {
        CHECK(std::abs(motion.velocity[i] - ref.velocity[i]) <=
              tolerance * ref.velocity_scale + ref.velocity_skipped);
        CHECK(std::abs(motion.acceleration[i] - ref.acceleration[i]) <=
              tolerance * ref.acceleration_scale + ref.acceleration_skipped);
      }
    }
  }
}

// SPDX-License-Identifier: MIT
// Kinematics at moving points, updated from each point's previous evaluation, against the stateless sums.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>

#include "seacable/waves/airy_tracker.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sea_kinematics.hpp"
#include "waves_test_support.hpp"

using namespace seacable::waves;

using seacable::testing::g;
using seacable::testing::spread_sea;
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// A node of a cable in waves at time t: `kind` 0 heaves across the mean surface (and above the crests) at
/// the top of the line, 1 drifts 0.02 m/s and heaves 3 m at 60 m depth, 2 jumps 7 m sideways every 999
/// steps (a regridded node) and moves 10 cm per step in between.
Eigen::Vector3d node(int kind, double t, double bottom) {
  const double w = 2.0 * std::numbers::pi / 8.0;
  switch (kind) {
    case 0:
      return {10.0 + 0.8 * std::sin(0.7 * t), -3.0 + 0.3 * std::cos(0.4 * t), 0.5 + 2.5 * std::sin(w * t)};
    case 1:
      return {-40.0 + 0.02 * t, 5.0, std::max(-60.0 + 3.0 * std::sin(w * t + 1.0), 0.98 * bottom)};
    default: {
      const double jumps = std::floor(t / 99.9);
      return {25.0 + 7.0 * jumps + std::sin(w * t), 1.0 * std::cos(w * t), -12.0 + 1.0 * std::sin(1.3 * t)};
    }
  }
}

/// The kept factors' drift bound, pinned (docs/waves-and-vessel.md): a term is two kept factors and a
/// temporal phasor, each at most 64 updates from exact, each update within 2e-16 (truncation) + 4 eps;
/// 2.1e-13. The tolerance below uses this value, so that a change of the code's constant fails here.
constexpr double pinned_drift_bound = 3.0 * 64.0 * (2e-16 + 4.0 * eps) + 4.0 * eps;

/// The bound of |tracked - stateless| relative to the sum of the terms' magnitudes: the kept factors'
/// drift (pinned_drift_bound), the phase rounded in a different order (each within 3 ulp of
/// max |psi|, as in test_kinematics_sum.cpp), and, through Wheeler stretching, the elevation's error
/// (that relative error times sum a) shifting z' and so each term by k_max dz' relative.
double tracker_tolerance(const WaveComponents& sea, const Eigen::Vector3d& p, double t) {
  double psi = 0.0, k_max = 0.0, sum_a = 0.0;
  for (const auto& c : sea.components) {
    psi = std::max(psi, c.omega * t + c.k * (std::abs(p.x()) + std::abs(p.y())) + std::abs(c.phase));
    k_max = std::max(k_max, c.k);
    sum_a += c.amplitude;
  }
  const double relative = pinned_drift_bound + 6.0 * eps * psi;
  return relative * (1.0 + k_max * sum_a);
}

struct Scales {
  double eta = 0.0, velocity = 0.0, acceleration = 0.0;
};

/// Sums of the terms' magnitudes at the point (a w C and a w^2 C, C >= S, at the stretched depth).
Scales scales(const WaveComponents& sea, const AiryWaves& field, const Eigen::Vector3d& p, double eta) {
  Scales s;
  const double zs = std::min(field.stretched_z(p.z(), eta), 0.0);
  for (const auto& c : sea.components) {
    const double fc = std::isinf(sea.depth) ? std::exp(c.k * zs)
                                            : std::cosh(c.k * (zs + sea.depth)) / std::sinh(c.k * sea.depth);
    s.eta += c.amplitude;
    s.velocity += c.amplitude * c.omega * fc;
    s.acceleration += c.amplitude * c.omega * c.omega * fc;
  }
  return s;
}

/// Follows the three nodes with dt 0.1 s up to `duration`, resetting all points (a regridding) at
/// `reset_time`; returns the largest error found relative to the tolerance, and counts the checks. With
/// `truncated` > 0, every other step is a truncated evaluation of that many components (as a sampler's,
/// unchecked) and only the full ones in between are checked: they must not use the phasors that the
/// truncated ones left stale.
double follow(const WaveComponents& sea, double duration, double reset_time, int& checks, int& exact_seen,
              std::size_t truncated = 0) {
  const AiryWaves field(sea);
  AiryPointTracker tracker(field, 3);
  const double bottom = std::isinf(sea.depth) ? -200.0 : -sea.depth;
  const double dt = 0.1;
  double worst = 0.0;
  bool was_reset = false;
  for (long step = 0; step * dt <= duration; ++step) {
    const double t = static_cast<double>(step) * dt;
    if (!was_reset && t >= reset_time) tracker.reset(3), was_reset = true;
    for (int kind = 0; kind < 3; ++kind) {
      const Eigen::Vector3d p = node(kind, t, bottom);
      if (truncated > 0 && step % 2 == 0) {
        (void)tracker.with_elevation(static_cast<std::size_t>(kind), p, t, truncated, 0.5);
        continue;
      }
      const auto [tracked, tracked_eta] = tracker.with_elevation(static_cast<std::size_t>(kind), p, t);
      const auto [direct, eta] = field.with_elevation(p, t);
      const double tolerance = tracker_tolerance(sea, p, t);
      const Scales s = scales(sea, field, p, eta);
      double error = std::abs(tracked_eta - eta) / (tolerance * s.eta);
      if ((p.z() > eta) != (p.z() > tracked_eta)) continue;  // within the tolerance of the surface itself
      for (int i = 0; i < 3; ++i) {
        error =
            std::max(error, std::abs(tracked.velocity[i] - direct.velocity[i]) / (tolerance * s.velocity));
        error = std::max(
            error, std::abs(tracked.acceleration[i] - direct.acceleration[i]) / (tolerance * s.acceleration));
      }
      if (error > 1.0) {
        CAPTURE(sea.depth, t, kind, p.x(), p.y(), p.z(), eta, tolerance, error);
        CHECK(error <= 1.0);
      }
      worst = std::max(worst, error);
      ++checks;
    }
  }
  exact_seen = static_cast<int>(tracker.exact_count());
  // The updates do serve most evaluations (alternating with truncated ones, a full one is always exact).
  if (truncated == 0) CHECK(tracker.update_count() > 20 * tracker.exact_count());
  return worst;
}

}  // namespace

TEST_CASE("the tracker's drift bound is the documented one", "[waves][tracker]") {
  CHECK(AiryPointTracker::drift_bound == pinned_drift_bound);
}

TEST_CASE("kinematics tracked at moving points equal the stateless sums", "[waves][kinematics]") {
  // 40 m: every component feels the seabed; 100 m: the long ones; deep water: none. Nodes across the mean
  // surface (Wheeler stretching, and above the crests), deep, and jumping; a regridding at 150 s.
  const double depth = GENERATE(40.0, 100.0, std::numeric_limits<double>::infinity());
  const auto sea = spread_sea(depth, 200);
  int checks = 0, exact = 0;
  const double worst = follow(sea, 300.0, 150.0, checks, exact);
  CAPTURE(depth, worst, checks, exact);
  CHECK(worst <= 1.0);
  CHECK(checks > 8000);
}

TEST_CASE("full evaluations between truncated ones at the same points equal the stateless sums",
          "[waves][kinematics]") {
  // A sampler's samples (40 of 200 components, the rest of the elevation anchored) and its exact calls
  // share a point's slot: each full call after a truncated one must rebuild what that left stale.
  const double depth = GENERATE(40.0, std::numeric_limits<double>::infinity());
  const auto sea = spread_sea(depth, 200);
  int checks = 0, exact = 0;
  const double worst = follow(sea, 100.0, 50.0, checks, exact, 40);
  CAPTURE(depth, worst, checks, exact);
  CHECK(worst <= 1.0);
  CHECK(checks > 1400);
  CHECK(exact >= checks);  // every full call after a truncated one is evaluated afresh
}

TEST_CASE("temporal phasors advanced by kept steps equal the exact ones", "[waves][kinematics]") {
  // As a sampler asks: each point on its own level's grid of times m D_L (D_L = D_0 2^(L/4), levels
  // interleaved, the grids' steps differing from D_L by the products' rounding), with re-fills that jump
  // a point's time. Past resync_interval steps running a time is computed exactly again.
  const double depth = GENERATE(100.0, std::numeric_limits<double>::infinity());
  const auto sea = spread_sea(depth, 200);
  const AiryWaves field(sea);
  constexpr std::size_t points = 12;
  AiryPointTracker tracker(field, points);
  std::array<std::int64_t, points> m{};
  double worst = 0.0;
  int checks = 0;
  for (double t = 0.0; t < 2000.0; t += 0.1) {
    for (std::size_t i = 0; i < points; ++i) {
      const double d = 0.137 * std::exp2(static_cast<double>(i % 9) / 4.0);
      if (static_cast<double>(m[i]) * d > t) continue;
      // every 500th sample of a point jumps 17 intervals ahead (a re-fill after a level change)
      m[i] += (m[i] + static_cast<std::int64_t>(i)) % 500 == 0 ? 17 : 1;
      const double ts = static_cast<double>(m[i]) * d;
      const Eigen::Vector3d p(-45.0 + 4.0 * static_cast<double>(i), 0.5 * static_cast<double>(i),
                              -8.0 * static_cast<double>(i + 1));
      const auto [tracked, tracked_eta] = tracker.with_elevation(i, p, ts);
      const auto [direct, eta] = field.with_elevation(p, ts);
      const double tolerance = tracker_tolerance(sea, p, ts);
      const Scales s = scales(sea, field, p, eta);
      double error = std::abs(tracked_eta - eta) / (tolerance * s.eta);
      for (int k = 0; k < 3; ++k) {
        error =
            std::max(error, std::abs(tracked.velocity[k] - direct.velocity[k]) / (tolerance * s.velocity));
        error = std::max(
            error, std::abs(tracked.acceleration[k] - direct.acceleration[k]) / (tolerance * s.acceleration));
      }
      worst = std::max(worst, error);
      ++checks;
    }
  }
  CAPTURE(depth, worst, checks, tracker.advanced_time_count(), tracker.exact_time_count());
  CHECK(worst <= 1.0);
  CHECK(checks > 50000);
  // Most new times were advanced (one in resync_interval + 1 of a chain is exact, and each re-fill's).
  CHECK(tracker.advanced_time_count() > 20 * tracker.exact_time_count());
}

TEST_CASE("kinematics tracked at moving points stay within the bound over 1e4 s",
          "[waves][kinematics][slow]") {
  const double depth = GENERATE(100.0, std::numeric_limits<double>::infinity());
  const auto sea = spread_sea(depth, 200);
  int checks = 0, exact = 0;
  const double worst = follow(sea, 1.0e4, 5000.0, checks, exact);
  CAPTURE(depth, worst, checks, exact);
  CHECK(worst <= 1.0);
}

TEST_CASE("waves and current tracked at moving points equal the stateless evaluation",
          "[waves][kinematics]") {
  const auto sea = spread_sea(100.0, 200);
  const auto field = std::make_shared<const AiryWaves>(sea);
  seacable::model::Current current{.profile = seacable::model::CurrentProfile::power_law,
                                   .surface_speed = 0.5};
  const WavesAndCurrent water(field, CurrentField(current, 100.0));
  const auto points = water.track(2);
  for (int step = 0; step < 2000; ++step) {
    const double t = 0.1 * step;
    for (int kind = 0; kind < 2; ++kind) {
      const Eigen::Vector3d p = node(kind, t, -100.0);
      const WaterMotion a = points->at(static_cast<std::size_t>(kind), p, t), b = water.at(p, t);
      const double tolerance = tracker_tolerance(sea, p, t);
      const double eta = field->elevation(p.x(), p.y(), t);
      const Scales s = scales(sea, *field, p, eta);
      CAPTURE(t, kind);
      // The current adds the same value to both (up to the stretched depth's shift: 0.5 m/s over 100 m).
      CHECK((a.velocity - b.velocity).norm() <= 2.0 * tolerance * (s.velocity + 0.5));
      CHECK((a.acceleration - b.acceleration).norm() <= 2.0 * tolerance * s.acceleration);
    }
  }
}

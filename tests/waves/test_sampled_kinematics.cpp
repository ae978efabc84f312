// SPDX-License-Identifier: MIT
// Kinematics sampled in time and interpolated at moving points, against the stateless sums, and the
// sampling plan's error model against the interpolation error it predicts.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>

#include "seacable/waves/airy_tracker.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sampled_kinematics.hpp"
#include "seacable/waves/sea_kinematics.hpp"
#include "waves_test_support.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable::waves;

using seacable::testing::g;
namespace {

WaveComponents jonswap_sea(double depth, double duration) {
  Discretisation d;
  d.components = 200;
  d.duration = duration;
  const RandomSea sea(std::make_shared<Jonswap>(3.0, 9.0, 3.3), Spreading(SpreadingKind::cos_2s, 4.0), 0.4, d,
                      depth, g);
  return sea.realise({7, 0, 2, 0});
}

/// Water without current, exact and sampled at `tolerance`.
struct Seas {
  std::shared_ptr<const AiryWaves> waves;
  std::shared_ptr<const SamplingPlan> plan;
  WavesAndCurrent exact, sampled;
  Seas(const WaveComponents& c, double tolerance, Stretching stretching = Stretching::wheeler,
       const seacable::model::Current& current = {})
      : waves(std::make_shared<const AiryWaves>(c, stretching)),
        plan(std::make_shared<const SamplingPlan>(c, tolerance)),
        exact(waves, CurrentField(current, c.depth)),
        sampled(waves, CurrentField(current, c.depth), plan) {}
};

/// RMS of the acceleration error and of the exact acceleration along a path, with the sampler's counts.
struct PathError {
  double error_rms = 0.0, rms = 0.0, interpolated = 0.0, samples_per_call = 0.0;
};

template <class Path>
PathError along(const Seas& seas, Path path, double dt, double duration) {
  auto points = seas.sampled.track(1);
  double e2 = 0.0, a2 = 0.0;
  const auto steps = static_cast<int>(duration / dt);
  for (int i = 0; i <= steps; ++i) {
    const double t = i * dt;
    const Eigen::Vector3d p = path(t);
    const Eigen::Vector3d a = seas.exact.at(p, t).acceleration;
    e2 += (points->at(0, p, t).acceleration - a).squaredNorm();
    a2 += a.squaredNorm();
  }
  const auto& s = dynamic_cast<const SampledPointKinematics&>(*points);
  const auto calls = static_cast<double>(s.interpolated_count() + s.exact_count());
  return {std::sqrt(e2 / (steps + 1)), std::sqrt(a2 / (steps + 1)),
          static_cast<double>(s.interpolated_count()) / calls, static_cast<double>(s.sample_count()) / calls};
}

}  // namespace

// The plan's shares of the kinematics tolerance (docs/waves-and-vessel.md), pinned here: the checks below
// use these, so that a change in the code's constants fails this test instead of moving its tolerances.
constexpr double interpolation_share = 0.85, truncation_share = 0.4, anchoring_share = 0.3;

TEST_CASE("The sampling plan divides the tolerance in the documented shares", "[waves][sampling]") {
  CHECK(SamplingPlan::interpolation_share == interpolation_share);
  CHECK(SamplingPlan::truncation_share == truncation_share);
  CHECK(SamplingPlan::anchoring_share == anchoring_share);
}

TEST_CASE("The sampling plan meets its tolerance at the surface and at every level's limit",
          "[waves][sampling]") {
  for (const double depth : {40.0, 100.0, std::numeric_limits<double>::infinity()}) {
    const auto c = jonswap_sea(depth, 600.0);
    for (const double tolerance : {1e-3, 1e-2}) {
      const SamplingPlan plan(c, tolerance);
      INFO("depth " << depth << " tolerance " << tolerance);
      // D_0 is solved in closed form from the error model: it must reproduce the interpolation's share of
      // the tolerance exactly.
      const double budget = plan.interpolation_tolerance();
      CHECK(budget == interpolation_share * tolerance);
      CHECK_THAT(plan.relative_error(plan.interval(0), 0.0), WithinRel(budget, 1e-12));
      CHECK(plan.level_limit(0) == std::numeric_limits<double>::infinity());  // level 0 holds everywhere
      CHECK(plan.level_at(0.0) == 0);
      int levels = 0;
      for (int level = 1; level <= SamplingPlan::max_level; ++level) {
        const double z = plan.shallowest(level);
        if (!std::isfinite(z)) continue;
        ++levels;
        CHECK(z <= plan.shallowest(level - 1));
        CHECK(plan.level_limit(level) <= plan.level_limit(level - 1));
        CHECK(plan.relative_error(plan.interval(level), z) <= budget * (1.0 + 1e-6));
        if (z < 0.0) {  // the limit is where the tolerance is met: a metre higher it is not
          CHECK(plan.relative_error(plan.interval(level), std::min(z + 1.0, 0.0)) > budget);
        }
        CHECK(plan.level_at(plan.level_limit(level)) >= level);
      }
      CHECK(levels >= 1);  // deep nodes sample at least twice as seldom as the surface
    }
  }
}

TEST_CASE("Samples leave out only short waves that hold less than their share of the tolerance",
          "[waves][sampling]") {
  // The plan's count at depth z must leave a tail whose acceleration variance at z (not raised: deeper than
  // the depth the count was made for, so the tail has decayed further) is within (0.4 tolerance)^2,
  // measured by the plan's own sum and by the tracker's truncated kinematics against the full sums at a
  // fixed point over 600 s. It must also save something: at 40 m in 100 m of water the JONSWAP Tp 9 s sea
  // needs under half of its 200 components (the 1.47 rad/s and longer waves), and all of them at the
  // surface.
  for (const double depth : {100.0, 30.0, std::numeric_limits<double>::infinity()}) {
    const auto c = jonswap_sea(depth, 600.0);
    const AiryWaves field(c);
    for (const double tolerance : {1e-3, 1e-2}) {
      const SamplingPlan plan(c, tolerance);
      const double allowed = truncation_share * tolerance;
      INFO("depth " << depth << " tolerance " << tolerance);
      CHECK(plan.truncation_at(0.0).components == c.components.size());
      CHECK(plan.truncation_at(1.0).components == c.components.size());
      const double bottom = std::isfinite(depth) ? -depth : -200.0;
      std::size_t previous = c.components.size();
      for (double z = 0.0; z >= bottom; z -= 0.37 * (1.0 - z / 10.0)) {
        const std::size_t kept = plan.truncation_at(z).components;
        INFO("z " << z << " kept " << kept);
        CHECK(kept <= previous);  // fewer with depth
        CHECK(kept >= 1);
        CHECK(plan.truncated_share(kept, z) <= allowed * allowed);
        previous = kept;
      }
      if (depth == 100.0) CHECK(plan.truncation_at(-40.0).components < c.components.size() / 2);
      // The tracker's sums with and without the tail, at a point 12 m and 40 m down (the second only where
      // the sea is that deep) circling at 0.9 of the anchor radius about where it was anchored: the error
      // is the truncation's and the anchored elevation's, within sqrt(0.4^2 + 0.3^2) of the tolerance.
      // The elevation's own error is within r^2 C / 2 (printed, with the error of the anchored
      // elevation alone).
      for (const double z : {-12.0, -40.0}) {
        if (z < bottom) continue;
        const double r = plan.truncation_at(z).anchor_radius;
        const auto path = [&](double t) {
          return Eigen::Vector3d(4.0 + 0.9 * r * std::cos(0.05 * t), -2.0 + 0.9 * r * std::sin(0.05 * t), z);
        };
        AiryPointTracker tracker(field, 1);
        const std::size_t kept = plan.truncation_at(z).components;
        double e2 = 0.0, a2 = 0.0, eta_e2 = 0.0;
        (void)tracker.with_elevation(0, path(-1.0) - Eigen::Vector3d(0.9 * r, 0.0, 0.0), -1.0, kept, r);
        for (int i = 0; i <= 3000; ++i) {
          const double t = 0.2 * i;
          const Eigen::Vector3d p = path(t);
          const auto [full, eta] = field.with_elevation(p, t);
          const auto [truncated, truncated_eta] = tracker.with_elevation(0, p, t, kept, r);
          e2 += (truncated.acceleration - full.acceleration).squaredNorm();
          a2 += full.acceleration.squaredNorm();
          eta_e2 += (truncated_eta - eta) * (truncated_eta - eta);
        }
        INFO("at z " << z << " " << kept << " components, anchor radius " << r << " m: relative RMS "
                     << std::sqrt(e2 / a2) << ", elevation RMS error " << std::sqrt(eta_e2 / 3001.0)
                     << " m, anchorings " << tracker.anchor_count());
        CHECK(tracker.anchor_count() <= 2);  // the anchor holds within its radius
        CHECK(std::sqrt(e2 / a2) <= std::hypot(truncation_share, anchoring_share) * tolerance);
      }
    }
  }
}

/// The cubic through m-2 .. m+1 of one harmonic of w D = e, at s (unit amplitude, phase 0 at s = 0), and
/// its derivative in s.
std::pair<std::complex<double>, std::complex<double>> harmonic_cubic(double e, double s) {
  const double nodes[4] = {-2.0, -1.0, 0.0, 1.0};
  std::complex<double> p = 0.0, dp = 0.0;
  for (int i = 0; i < 4; ++i) {
    double weight = 1.0, slope = 0.0;  // L_i(s) and L_i'(s)
    for (int m = 0; m < 4; ++m) {
      if (m == i) continue;
      double term = 1.0 / (nodes[i] - nodes[m]);
      for (int r = 0; r < 4; ++r)
        if (r != i && r != m) term *= (s - nodes[r]) / (nodes[i] - nodes[r]);
      slope += term;
      weight *= (s - nodes[m]) / (nodes[i] - nodes[m]);
    }
    const auto f = std::polar(1.0, e * nodes[i]);
    p += weight * f, dp += slope * f;
  }
  return {p, dp};
}

/// The relative RMS error over s in [0, 1) of the sampler's interpolation of one harmonic at w D = e, as
/// SampledPointKinematics computes it: the cubic p with the correction (one harmonic: the means of
/// SamplingPlan::gain are e^4 and e^6 exactly) e^4 pi/24 (1 - e^2 (2s^2 + 2s + 1)/6) p - e^4 pi (2s + 1)/60
/// p', pi = (s+2)(s+1)s(s-1), folded into the cubic as s (s - 1)(alpha + beta s) through its values at
/// s = 1/3 and 2/3. Midpoint rule, 4000 points.
double corrected_harmonic_error(double e) {
  const double e4 = e * e * e * e;
  const auto correction = [e, e4](double s) {
    const auto [p, dp] = harmonic_cubic(e, s);
    const double pi = (s + 2.0) * (s + 1.0) * s * (s - 1.0);
    return (e4 * pi / 24.0 - e4 * e * e * pi * (2.0 * s * s + 2.0 * s + 1.0) / 144.0) * p -
           e4 * pi * (2.0 * s + 1.0) / 60.0 * dp;
  };
  const auto d1 = correction(1.0 / 3.0), d2 = correction(2.0 / 3.0);
  const auto beta = -13.5 * (d2 - d1), alpha = 4.5 * d2 - 9.0 * d1;
  double sum = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) / n;
    const auto value = harmonic_cubic(e, s).first + s * (s - 1.0) * (alpha + beta * s);
    sum += std::norm(std::polar(1.0, e * s) - value);
  }
  return std::sqrt(sum / n);
}

TEST_CASE("A regular wave interpolated at a fixed point errs as the corrected Lagrange remainder predicts",
          "[waves][sampling]") {
  // One harmonic. The plan's RMS error model c (w D)^4, c = sqrt(int_0^1 l(s)^2 ds) / 4! (the leading term
  // of the Lagrange remainder), sets D_0 so that the uncorrected cubic's relative RMS error of the
  // acceleration would be the interpolation's share of the tolerance (one component: nothing is left out).
  // The sampler takes the remainder's mean gain and phase out, which for one harmonic leaves the O((w D)^7)
  // rest and what folding the correction into the cubic leaves of it: 1.9 % of the uncorrected error at
  // w D = 0.43 (tolerance 1e-3), 1.1 % at 0.24 (1e-4).
  // Measured over 500 s (62 periods) at steps incommensurate with D it must come out as that rest computed
  // from the same formula (corrected_harmonic_error): the samples' single precision (at most 6e-8 of the
  // amplitude) is the only other error, and adds in quadrature, by at most (6e-8)^2 / (2 e^2) relative:
  // 2.0e-3 at 1e-4 (e = 9.5e-7), 7e-6 at 1e-3. Measured: 1.58229e-5 against 1.58231e-5 at 1e-3 (-1.3e-5),
  // 9.53674e-7 against 9.52601e-7 at 1e-4 (+1.13e-3, a floor of 4.5e-8). The tolerance, 3e-3, is that
  // bound and the 1e-5 seen at 1e-3, with a margin of 1.5.
  // Without stretching, so that the kinematics at the fixed point are one harmonic: Wheeler's moves the
  // point's stretched depth with the elevation, which adds harmonics at 2w of about k a / 2 = 2 % whose
  // errors, 16 times larger per unit and not taken out at this w, would dominate the rest.
  const auto c = regular_wave(2.0, 8.0, 0.0, 0.3, 100.0, g);
  for (const double tolerance : {1e-3, 1e-4}) {
    const Seas seas(c, tolerance, Stretching::vertical);
    const double d = seas.plan->interval(0);
    const auto r = along(
        seas, [](double) { return Eigen::Vector3d(3.0, 0.0, -10.0); }, d / 37.3, 500.0);
    const double expected = corrected_harmonic_error(c.components[0].omega * d);
    INFO("tolerance " << tolerance << " interval " << d << ": measured " << r.error_rms / r.rms
                      << ", predicted " << expected);
    CHECK(r.interpolated > 0.99);
    CHECK(expected < 0.02 * interpolation_share * tolerance);
    CHECK_THAT(r.error_rms / r.rms, WithinRel(expected, 3e-3));
  }
}

TEST_CASE("Sampled kinematics in an irregular sea carry no gain error", "[waves][sampling]") {
  // The cubic alone amplifies every harmonic by 0.0264 (w D)^4 on average over the interval, 0.9 of its
  // RMS error: the sampled kinematics' regression on the exact ones, beta = <e a> / <a a>, came out at
  // 0.05 to 0.32 of the tolerance at the points below without that correction (tolerance 1e-2, -8 to
  // -50 m), and a cable's tension standard deviation followed it (+0.35 of the tolerance). With the mean gain
  // and phase taken out (SamplingPlan::gain), what is left is the spread of (w D)^4 over the spectrum about
  // its mean, which is uncorrelated with the kinematics to leading order: beta must be under 0.05 of the
  // tolerance for the velocity and the acceleration (measured 1e-3 to 0.017), while the RMS error stays
  // within it. The same with a 1 m/s current across the waves: the current is steady, so it must not be
  // corrected (had it been, the velocity would err by up to 0.04 (w D)^4 of it, here 1.1 tolerance times the
  // current, 4 to 40 times the waves' velocity RMS); the velocity's error, relative to the waves' part,
  // must stay within the tolerance.
  const auto c = jonswap_sea(100.0, 600.0);
  const double tolerance = 1e-2;
  const Seas seas(c, tolerance);
  const Seas with_current(c, tolerance, Stretching::wheeler, {.surface_speed = 1.0, .heading = 1.2});
  for (const double z : {-8.0, -20.0, -50.0}) {
    {
      auto points = with_current.sampled.track(1);
      double e2 = 0.0, v2 = 0.0;
      for (int i = 0; i <= 6000; ++i) {
        const double t = 0.1 * i;
        const Eigen::Vector3d p(0.0, 0.0, z + 0.3 * std::sin(0.7 * t));
        const auto exact = with_current.exact.at(p, t);
        const auto sampled = points->at(0, p, t);
        const auto waves_only = seas.exact.at(p, t);
        if (t < 20.0) continue;
        e2 += (sampled.velocity - exact.velocity).squaredNorm(), v2 += waves_only.velocity.squaredNorm();
      }
      INFO("z " << z << " with current: velocity RMS error " << std::sqrt(e2 / v2) << " of the waves'");
      CHECK(std::sqrt(e2 / v2) < tolerance);
    }
    auto points = seas.sampled.track(1);
    double ev = 0.0, vv = 0.0, ea = 0.0, aa = 0.0, e2 = 0.0;
    for (int i = 0; i <= 6000; ++i) {
      const double t = 0.1 * i;
      const Eigen::Vector3d p(0.06 * std::sin(0.7 * t), 0.0,
                              z + 0.3 * std::sin(0.7 * t));  // heaving a little
      const auto exact = seas.exact.at(p, t);
      const auto sampled = points->at(0, p, t);
      if (t < 20.0) continue;
      ev += (sampled.velocity - exact.velocity).dot(exact.velocity), vv += exact.velocity.squaredNorm();
      ea += (sampled.acceleration - exact.acceleration).dot(exact.acceleration);
      aa += exact.acceleration.squaredNorm(), e2 += (sampled.acceleration - exact.acceleration).squaredNorm();
    }
    INFO("z " << z << ": beta velocity " << ev / vv << ", acceleration " << ea / aa << ", RMS error "
              << std::sqrt(e2 / aa));
    CHECK(std::abs(ev / vv) < 0.05 * tolerance);
    CHECK(std::abs(ea / aa) < 0.05 * tolerance);
    CHECK(std::sqrt(e2 / aa) < tolerance);
  }
}

TEST_CASE("Under a trough deeper than the plan allows for the sampler evaluates exactly",
          "[waves][sampling]") {
  // Wheeler stretching lifts a point's stretched depth in a trough into the short waves and modulates
  // them; the levels allow for a trough of 3 sigma. A point at -13.2 m in a JONSWAP sea of Hs 6 m,
  // Tp 11 s (this realisation has a 4.2 sigma trough at 572 s): every call under a deeper trough must
  // equal the exact one (to the tracked sums' rounding), and the largest error of any call must stay
  // within 6 tolerances of the record's RMS acceleration. Measured: 4.4 (in a trough of 2 to 3 sigma),
  // where interpolating through the 4.2 sigma trough erred by 10.8; without stretching 0.7.
  seacable::waves::Discretisation d;
  d.duration = 600.0;
  const RandomSea sea(std::make_shared<Jonswap>(6.0, 11.0), Spreading(), 0.0, d, 100.0, 9.80665);
  const auto c = sea.realise({2, 0, 0, 0});
  const double tolerance = 1e-2;
  const Seas seas(c, tolerance);
  auto points = seas.sampled.track(1);
  const Eigen::Vector3d p(-5.0, 0.0, -13.2);
  double a2 = 0.0, worst = 0.0, deepest = 0.0;
  int deep_calls = 0;
  for (int i = 0; i <= 6000; ++i) {
    const double t = 0.1 * i;
    const auto exact = seas.exact.at(p, t);
    const auto sampled = points->at(0, p, t);
    const double e = (sampled.acceleration - exact.acceleration).norm();
    const double eta = seas.waves->elevation(p.x(), p.y(), t);
    deepest = std::min(deepest, eta);
    if (eta < -seas.plan->deepest_trough() - 0.05) {  // clear of the interpolated elevation's error
      ++deep_calls;
      CHECK(e <= 1e-9 * exact.acceleration.norm());
    }
    if (t < 20.0) continue;
    a2 += exact.acceleration.squaredNorm(), worst = std::max(worst, e);
  }
  const double rms = std::sqrt(a2 / 5800.0);
  INFO("deepest trough " << deepest << " m, calls under the deepest allowed " << deep_calls
                         << ", largest error " << worst / rms << " of the RMS");
  const double sigma = 6.0 / 4.0;  // of the elevation: Hs / 4
  CHECK(deepest < -4.0 * sigma);   // the case holds a 4 sigma trough
  CHECK(deep_calls >= 5);
  CHECK(worst <= 6.0 * tolerance * rms);
}

TEST_CASE("Sampled kinematics at moving nodes of a spread sea stay within the tolerance",
          "[waves][sampling]") {
  // Nodes of a line in 100 m, 30 m and deep water, a fraction of the depth (60 m for deep water) giving
  // the scale: one heaving 1.5 m at 9 s at -12 m (a node under a moving crane tip), one drifting 0.3 m/s
  // at 0.6 of it, one lowered from 0.9 of it to -8 m over the record (through every level), each sampled
  // at explicit (0.002 s) and implicit (0.1 s) steps. The measured RMS error of the acceleration,
  // relative to its RMS, must be within the tolerance: the plan bounds the interpolation error by it at
  // each depth, the deviation guard keeps the path error within it, and the depth used to pick a level
  // is raised by 3 sigma of the elevation, so the bound is conservative. The sampler must interpolate
  // nearly every call and sample at most every few steps (or it would save nothing).
  const double tolerance = 1e-3;
  for (const double depth : {100.0, 30.0, std::numeric_limits<double>::infinity()}) {
    const auto c = jonswap_sea(depth, 600.0);
    const Seas seas(c, tolerance);
    const double scale = std::isfinite(depth) ? depth : 100.0;
    const double w = 2.0 * std::numbers::pi / 9.0;
    const auto heave = [w](double t) { return Eigen::Vector3d(0.0, 2.0, -12.0 + 1.5 * std::sin(w * t)); };
    const auto drift = [scale](double t) { return Eigen::Vector3d(-40.0 + 0.3 * t, 5.0, -0.6 * scale); };
    const auto lowered = [scale](double t) {
      return Eigen::Vector3d(10.0, 0.0, -0.9 * scale + (0.9 * scale - 8.0) * t / 300.0);
    };
    for (const double dt : {0.002, 0.1}) {
      const double duration = dt < 0.01 ? 60.0 : 300.0;
      const auto lowered_in_time = [&](double t) { return lowered(t * 300.0 / duration); };
      for (const auto& r : {along(seas, heave, dt, duration), along(seas, drift, dt, duration),
                            along(seas, lowered_in_time, dt, duration)}) {
        INFO("depth " << depth << ", dt " << dt << ": relative RMS error " << r.error_rms / r.rms
                      << ", interpolated " << r.interpolated << ", samples per call " << r.samples_per_call);
        CHECK(r.error_rms <= tolerance * r.rms);
        CHECK(r.interpolated > 0.95);
        CHECK(r.samples_per_call < (dt < 0.01 ? 0.05 : 0.8));
      }
    }
  }
}

TEST_CASE("Near the surface and when time goes back the sampler evaluates exactly", "[waves][sampling]") {
  // A node heaving 2.5 m about the mean level: above the crests it is dry, near the surface it may be
  // crossed between samples, so every call there must equal the exact evaluation (to the tracked sums'
  // rounding, 1e-9 of the motion); a step back in time rebuilds the samples rather than extrapolating.
  const auto c = jonswap_sea(100.0, 600.0);
  const Seas seas(c, 1e-3);
  auto points = seas.sampled.track(1);
  const double margin = seas.plan->surface_margin();
  int near = 0, dry = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = 0.005 * i;
    const Eigen::Vector3d p(1.0, 0.0, -1.0 + 2.5 * std::sin(0.8 * t));
    const auto got = points->at(0, p, t);
    const auto want = seas.exact.at(p, t);
    if (p.z() <= seas.waves->elevation(p.x(), p.y(), t) - margin) continue;
    ++near;
    const double scale = 1e-9 * (1.0 + want.acceleration.norm());
    CHECK((got.velocity - want.velocity).norm() <= scale);
    CHECK((got.acceleration - want.acceleration).norm() <= scale);
    if (p.z() > seas.waves->elevation(p.x(), p.y(), t)) {
      ++dry;
      CHECK(got.velocity.isZero(0.0));
    }
  }
  CHECK(near > 1000);
  CHECK(dry > 100);

  // Back in time at 30 m: the rebuilt samples must interpolate within the tolerance of the RMS water
  // acceleration there (a pointwise check of an RMS bound; measured 0.1 to 0.15 of it).
  const Eigen::Vector3d deep(0.0, 0.0, -30.0);
  double a2 = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    (void)points->at(0, deep, 100.0 + 0.01 * i);
    a2 += seas.exact.at(deep, 100.0 + 0.01 * i).acceleration.squaredNorm();
  }
  const double rms = std::sqrt(a2 / 1001.0);
  for (const double t : {50.0, 50.01, 50.02, 73.0}) {
    const auto want = seas.exact.at(deep, t).acceleration;
    CHECK((points->at(0, deep, t).acceleration - want).norm() <= seas.plan->tolerance() * rms);
  }
}

TEST_CASE(
    "A node whose steps reach its sampling interval is evaluated exactly through repeated calls at one "
    "time",
    "[waves][sampling]") {
  // The interface allows several calls per point at the same time (an iterative solver re-evaluating the
  // water at each iteration; the cable system itself asks once per time). A node whose step is at least
  // its level's interval gains nothing by sampling, so every call after the first step must be exact,
  // including the repeated ones (which see no time gap): before, each step's second call refilled the
  // node's four samples, an exact sum plus four samples a step. Only the first call fills (it has no
  // step yet).
  const auto c = jonswap_sea(100.0, 600.0);
  const Seas seas(c, 1e-3);
  const double z = -3.0;
  const double interval = seas.plan->interval(seas.plan->level_at(z + 2.0));
  const double dt = 1.5 * interval;
  auto points = seas.sampled.track(1);
  int calls = 0;
  for (int i = 0; i <= 400; ++i) {
    const double t = i * dt;
    for (int iteration = 0; iteration < 3; ++iteration) {
      const Eigen::Vector3d p(2.0, 1.0, z + 0.3 * std::sin(0.7 * t) + 1e-4 * iteration);
      const auto got = points->at(0, p, t);
      ++calls;
      if (i == 0) continue;
      const auto want = seas.exact.at(p, t);
      const double scale = 1e-9 * (1.0 + want.acceleration.norm());
      CHECK((got.acceleration - want.acceleration).norm() <= scale);
      CHECK((got.velocity - want.velocity).norm() <= scale);
    }
  }
  const auto& s = dynamic_cast<const SampledPointKinematics&>(*points);
  INFO("interval " << interval << " s, step " << dt << " s: samples " << s.sample_count() << ", exact "
                   << s.exact_count() << " of " << calls << " calls");
  CHECK(s.sample_count() == 4);
  CHECK(s.exact_count() == static_cast<std::uint64_t>(calls - 3));
}

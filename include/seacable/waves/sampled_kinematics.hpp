// SPDX-License-Identifier: MIT
// Wave kinematics at moving points sampled in time and interpolated between the samples: the sum over the
// components once per sampling interval instead of once per time step.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "seacable/waves/water_kinematics.hpp"
#include "seacable/waves/wave_components.hpp"

namespace seacable::waves {

/// What a sampler takes at a point: the water's motion (waves and current), the elevation above the
/// point, and the current's part of the velocity, kept apart because only the waves' part is corrected
/// for the interpolation's gain (SampledPointKinematics).
struct SurfaceSample {
  WaterMotion motion;
  double elevation = 0.0;                             ///< m
  Eigen::Vector3d current = Eigen::Vector3d::Zero();  ///< m/s, horizontal
};

/// The exact kinematics at moving points and the elevation above each (what a sampler samples).
class SurfacePointKinematics : public MovingPointKinematics {
 public:
  static constexpr std::size_t all_components = static_cast<std::size_t>(-1);
  /// The kinematics summed over the `components` longest waves (at most) and the elevation above the
  /// point (over all of them; the rest from phasors anchored within `anchor_radius` [m] of the point, see
  /// AiryPointTracker).
  [[nodiscard]] virtual SurfaceSample with_elevation(std::size_t slot, const Eigen::Vector3d& position,
                                                     double t, std::size_t components,
                                                     double anchor_radius) = 0;
  [[nodiscard]] WaterMotion at(std::size_t slot, const Eigen::Vector3d& position, double t) override {
    return with_elevation(slot, position, t, all_components, 0.0).motion;
  }
};

/// How often the kinematics of a sea must be sampled at each depth for a tolerance `tolerance`: the RMS
/// error of cubic interpolation in time of the water acceleration, relative to its RMS at that depth
/// (the error of the plain cubic, which bounds that of the corrected one the sampler uses, see gain()).
/// Cubic Lagrange interpolation through samples at m-2, m-1, m, m+1 (interval D) errs on a harmonic of
/// frequency w and amplitude A at s = t / D - m in [0, 1) by l(s) / 4! (w D)^4 A to leading order, l(s) =
/// (s+2)(s+1)s(s-1) (the Lagrange remainder): at most 0.039 (w D)^4 A (s = 1/2), and in the mean square over
/// the interval and the phase c (w D)^4 A / sqrt(2), c = sqrt(int_0^1 l^2 ds) / 4! = 0.029369, the
/// constant used here. Summed over the components, the relative RMS error is c D^4 sqrt(sum w^8 W / sum
/// W), W the acceleration variance of each component at the depth. Level L samples every D_L = 2^(L/4) D_0;
/// D_0 meets the tolerance at the surface and level L is allowed at stretched depths below z_L, where the
/// short waves that would break it have died out. A point is placed by its depth raised by 3 standard
/// deviations of the elevation (its Wheeler-stretched depth under a deep trough). The acceleration is the
/// stricter measure (it weighs the short waves by w^4 against the velocity's w^2); both the horizontal
/// (cosh) and the vertical (sinh) depth factors are checked.
///
/// The samples also leave out the shortest waves where they have died out: at each depth only the
/// longest components whose left-out tail holds at most (truncation share x tolerance)^2 of the
/// acceleration variance are summed ("evaluate only the components that carry energy"). The elevation,
/// which sets the stretched depth, still sums the tail, from phasors anchored within a radius r of the
/// point and corrected to first order (AiryPointTracker): the elevation then errs by at most r^2 C / 2 RMS,
/// C^2 = sum_tail a^2 k^4 / 2, and the kinematics by k_s (1 + z/h) times that, k_s the RMS relative depth
/// derivative of the acceleration; r is set so that this is the anchoring share of the tolerance. The
/// three errors are independent, so the interpolation gets 0.85 of the tolerance, the truncation 0.4 and
/// the anchoring 0.3: together sqrt(0.85^2 + 0.4^2 + 0.3^2) = 0.986 of it.
class SamplingPlan {
 public:
  /// Levels per doubling of the interval. With 1 (intervals doubling), a node got on average 0.7 of the
  /// interval its depth allows (the error, as D^4, a quarter of the tolerance); with 4 it gets 0.92 of
  /// it: 18 % fewer samples in issue 3's benchmark run. The levels' sample times are not shared, but the
  /// tracker advances each level's temporal phasors by its interval's rotation, which is cheap.
  static constexpr int levels_per_octave = 4;
  static constexpr int max_level = 6 * levels_per_octave;  ///< coarsest interval 64 D_0
  static constexpr double interpolation_constant = 0.029369100968718;
  /// The smallest tolerance other than 0 (the samples are kept in single precision).
  static constexpr double min_tolerance = 1e-5;
  /// Shares of the tolerance given to the interpolation and to leaving out the short waves.
  static constexpr double interpolation_share = 0.85, truncation_share = 0.4, anchoring_share = 0.3;
  /// The elevation's standard deviations by which a point's depth is raised before its level and its
  /// components are chosen: the trough the plan allows for.
  static constexpr double trough_deviations = 3.0;

  /// `tolerance` >= min_tolerance; the sea must have at least one component.
  SamplingPlan(const WaveComponents& sea, double tolerance);

  /// The coarsest level allowed for a point at z [m] (z up, 0 at the mean level).
  [[nodiscard]] int level_at(double z) const;
  /// The highest z at which a level is allowed [m] (+infinity for level 0, -infinity for a level the sea
  /// allows nowhere); level_at(z) is the coarsest level whose limit is at or above z.
  [[nodiscard]] double level_limit(int level) const { return limit_[static_cast<std::size_t>(level)]; }
  /// Sampling interval of a level [s].
  [[nodiscard]] double interval(int level) const {
    return base_interval_ * std::exp2(static_cast<double>(level) / levels_per_octave);
  }
  /// How far a point may stray from the path through its samples' positions before the interpolated
  /// kinematics would err by more than the tolerance (tolerance / the RMS wave number at the level's
  /// shallowest depth) [m].
  [[nodiscard]] double max_deviation(int level) const {
    return max_deviation_[static_cast<std::size_t>(level)];
  }
  /// A point and its samples must be this far under the free surface to be interpolated; nearer, the
  /// surface may cross it between samples [m].
  [[nodiscard]] double surface_margin() const { return surface_margin_; }
  /// The deepest trough the levels and the truncation allow for (3 sigma of the elevation) [m]: a point
  /// under a deeper one, or with a sample under one, is evaluated exactly. Under Wheeler stretching a
  /// trough lifts a point's stretched depth into the short waves, whose kinematics it also modulates;
  /// past the trough the plan assumed, the interpolation erred by up to 10 times the tolerance (4
  /// sigma, Hs 6 m), and at tolerance 1e-2 a cable's minimum tension moved by 0.28 of its standard
  /// deviation there (35 N; 1 N evaluated exactly). Such troughs hold 0.13 % of the time.
  [[nodiscard]] double deepest_trough() const { return trough_deviations * sigma_eta_; }
  [[nodiscard]] double tolerance() const { return tolerance_; }
  /// What the levels are set for: interpolation_share x tolerance.
  [[nodiscard]] double interpolation_tolerance() const { return interpolation_share * tolerance_; }
  /// What a sample at z [m] sums, from a table by depth: its depth raised by 3 sigma of the elevation as
  /// for the levels, and rounded up to a table depth.
  struct Truncation {
    /// How many of the longest components: the rest hold at most (truncation_share x tolerance)^2 of the
    /// acceleration variance there. Never splits components of equal k, so the count means the same set
    /// in any order.
    std::size_t components = 0;
    /// How far from its anchor the sample may be before the rest's phasors are anchored afresh [m].
    double anchor_radius = 0.0;
  };
  [[nodiscard]] const Truncation& truncation_at(double z) const { return truncation_[table_index(z)]; }
  /// The interpolation's error to take out at a point at mean depth z [m] sampled every `interval` [s]:
  /// the mean of (w D)^4 and (w D)^6 over the variance of each kinematic there, {velocity_h, velocity_v,
  /// acceleration_h, acceleration_v}, linear between table depths.
  /// The cubic over m-2 .. m+1 gives, on a harmonic f of frequency w, f (1 + E) with E = -(w D)^4 pi / 4!
  /// + i (w D)^5 pi (2s + 1) / 60 + (w D)^6 pi (2s^2 + 2s + 1) / 144 + ..., pi = (s+2)(s+1)s(s-1) <= 0 on
  /// [0, 1] (the sums of the Lagrange weights times (s_i - s)^k). The leading term is a gain of one sign
  /// over the whole interval, not a noise: left alone, it amplifies the kinematics by 0.0264 (w D)^4 on
  /// average (0.9 of the error's RMS), and a cable's tension standard deviation followed it (+0.35 of the
  /// tolerance, in every sea tried). The sampler takes E out with these means, the phase term as (w D)^4
  /// times the cubic's derivative in s; what is left is the spread of (w D)^4 about its mean, uncorrelated
  /// with the kinematics to leading order.
  struct Gain {
    std::array<double, 4> fourth{}, sixth{};
  };
  [[nodiscard]] Gain gain(double interval, double z) const;
  /// The acceleration variance (the larger of horizontal and vertical) of all but the `kept` longest
  /// components, relative to all of them, at stretched depth zs.
  [[nodiscard]] double truncated_share(std::size_t kept, double zs) const;
  /// z_L: level L meets the tolerance at stretched depths at or below this [m] (-infinity: nowhere).
  [[nodiscard]] double shallowest(int level) const { return shallowest_[static_cast<std::size_t>(level)]; }
  /// The relative RMS interpolation error of the acceleration at stretched depth zs with interval D.
  [[nodiscard]] double relative_error(double interval, double zs) const;

 private:
  std::vector<WaveComponent> components_;
  /// Per component (sorted by k as components_): k, a w^2, w^8 and 1 / (1 - e^{-2kd}) (1 in deep water).
  std::vector<double> k_, acceleration_amplitude_, omega8_, inv_den_;
  double depth_, tolerance_, sigma_eta_, base_interval_ = 0.0, surface_margin_ = 0.0;
  std::array<double, max_level + 1> shallowest_{};  ///< z_L: level L holds at stretched depth <= z_L
  std::array<double, max_level + 1> max_deviation_{};
  std::array<double, max_level + 1> limit_{};  ///< level_limit
  /// truncation_at at depths z_bottom (i / N)^2, i = 0..N: close together near the surface, where the
  /// count falls fastest.
  static constexpr std::size_t kept_depths = 128;
  double z_bottom_ = 0.0;
  std::vector<Truncation> truncation_;
  /// The mean of w^4 and w^6 over each kinematic's variance (as gain()), at the depths of truncation_
  /// but not raised to a trough: the gain is an average over the sea.
  std::vector<std::array<std::array<double, 2>, 4>> gain_moments_;
  [[nodiscard]] double trough_stretched(double z) const;
  /// The acceleration variance of each component at stretched depth zs, with the horizontal (cosh) and
  /// the vertical (sinh) depth factor, and their totals.
  [[nodiscard]] std::pair<double, double> acceleration_variances(double zs, std::vector<double>& w_h,
                                                                 std::vector<double>& w_v) const;
  /// The table's entry for a point at z: the nearest table depth at or above z (z_bottom (i/N)^2 >= z).
  [[nodiscard]] std::size_t table_index(double z) const {
    if (!(z < 0.0)) return 0;
    const double u = z / z_bottom_;
    if (!(u < 1.0)) return kept_depths;
    return static_cast<std::size_t>(std::floor(static_cast<double>(kept_depths) * std::sqrt(u)));
  }
};

/// Samples the exact kinematics of each point on a global time grid of its level's interval and
/// interpolates them (cubic Lagrange over the samples m-2 .. m+1, its mean gain and phase error over the
/// spectrum taken out: SamplingPlan::gain) for the times in between. The future
/// sample m+1 is taken where the point is predicted to be (quadratic extrapolation of its last three
/// calls), so the samples follow the point's path; a call whose position strays from that path by more
/// than max_deviation re-predicts the sample and, if still off, is evaluated exactly, as is every call
/// within surface_margin of the free surface, every call whose time step reaches the interval (the steps
/// are then too coarse to gain; a repeated time counts the step that led to it) and every call when time
/// goes backwards (the samples are rebuilt). A
/// point takes the level it would have 2 m higher up; it is re-sampled at once when it rises above its
/// level's limit, and moves to a coarser level when it sinks 2 m below that one's. Deterministic in the
/// sequence of calls; one object per run.
class SampledPointKinematics final : public MovingPointKinematics {
 public:
  SampledPointKinematics(std::unique_ptr<SurfacePointKinematics> exact,
                         std::shared_ptr<const SamplingPlan> plan, std::size_t points);
  [[nodiscard]] WaterMotion at(std::size_t slot, const Eigen::Vector3d& position, double t) override;
  void reset(std::size_t points) override;

  /// Calls answered by interpolation, calls evaluated exactly, and samples taken (diagnostics).
  [[nodiscard]] std::uint64_t interpolated_count() const noexcept { return interpolated_; }
  [[nodiscard]] std::uint64_t exact_count() const noexcept { return exact_calls_; }
  [[nodiscard]] std::uint64_t sample_count() const noexcept { return samples_; }
  /// Of the samples: those taken to start or restart a point, and those re-predicted.
  [[nodiscard]] std::uint64_t fill_count() const noexcept { return fills_; }
  [[nodiscard]] std::uint64_t reprediction_count() const noexcept { return repredictions_; }

 private:
  /// A sample's column: the waves' velocity (rows 0-2) and acceleration (3-5), elevation (6), position
  /// relative to the point's origin (7-9) and the current's velocity (10-11, horizontal). Single precision:
  /// it rounds at 6e-8 relative, far inside any tolerance allowed (min_tolerance), and halves the point's
  /// memory, which is what the interpolation's cost follows (an explicit step does little else per node: 23
  /// -> 19 ns per call).
  using Samples = Eigen::Matrix<float, 12, 4>;
  /// The cubic through the samples in powers of s = t / D - m: value(s) = c0 + s (c1 + s (c2 + s c3)),
  /// the samples' 12 rows (three SSE vectors a column). A call evaluates it by Horner's rule;
  /// it is refitted only when the samples change (every few calls of an implicit run, every few hundred of
  /// an explicit one), which makes an interpolated call about 6 ns cheaper than weighting the samples.
  using Cubic = Eigen::Matrix<float, 12, 4>;
  struct Point {
    int level = -1;      ///< -1: no samples
    std::int64_t m = 0;  ///< samples at (m - 2 .. m + 1) D of the level
    Samples samples = Samples::Zero();
    Cubic cubic = Cubic::Zero();
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< m: where the point was when it was filled
    /// Every sample's position is surface_margin under its surface, and no sample is under a trough
    /// deeper than SamplingPlan::deepest_trough.
    bool submerged = false;
    bool repredicted = false;                 ///< the future sample was re-predicted in this interval
    double z_finer = 0.0, z_coarser = 0.0;    ///< m: the level holds for z_coarser < z <= z_finer
    double interval = 0.0, rate = 0.0;        ///< s, 1/s: the level's sampling interval and its inverse
    double max_deviation2 = 0.0;              ///< m^2: the square of the level's max_deviation
    std::array<Eigen::Vector3d, 3> position;  ///< the last calls, in a ring
    std::array<double, 3> time{};
    std::size_t newest = 2;  ///< where in the ring the newest call is
    int calls = 0;           ///< of the last three that are kept (0 to 3)
  };
  /// Where the point is expected at time t, from its kept calls.
  [[nodiscard]] static Eigen::Vector3d predicted(const Point& point, double t);
  /// Takes sample `k` of the point at its predicted position at time t.
  void sample(std::size_t slot, Point& point, int k, double t);
  void fill(std::size_t slot, Point& point, int level, double t);
  /// Refits the point's cubic to its samples and rechecks that they are all under the surface and none
  /// under too deep a trough.
  void refit(Point& point) const;
  [[nodiscard]] bool submerged(const Point& point) const;
  WaterMotion exact(std::size_t slot, const Eigen::Vector3d& position, double t);

  std::unique_ptr<SurfacePointKinematics> exact_;
  std::shared_ptr<const SamplingPlan> plan_;
  std::vector<Point> points_;
  std::uint64_t interpolated_ = 0, exact_calls_ = 0, samples_ = 0, fills_ = 0, repredictions_ = 0;
};

}  // namespace seacable::waves

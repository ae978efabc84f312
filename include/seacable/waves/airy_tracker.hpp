// SPDX-License-Identifier: MIT
// Airy kinematics at moving points: each point's evaluation is updated from its previous one.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "seacable/waves/airy_waves.hpp"

namespace seacable::waves {

/// The kinematics of an AiryWaves sea at the moving nodes of one run, "precomputing what is reused".
/// Per component j and point i the phase is psi = (w_j t + phase_j) - k_j . x_i: the temporal phasor
/// e^{i(w t + phase)} is computed once per time for all points; the spatial phasor e^{-i k . x_i} and the
/// depth factors e^{k z'_i}, e^{-k z'_i} (z' stretched) are kept per point and multiplied by the
/// increment since the point's last evaluation, e^{-i k . dx} and e^{+-k dz'}, given by Taylor polynomials
/// of 2 to 5 terms in (k dx)^2, (k dz')^2, chosen from the largest |k dx|, |k dz'| (<= 0.25) so that the
/// truncation is below `truncation_bound`. A point's first evaluation, every `resync_interval`-th one and
/// any with a larger increment (a regridded or jumping node) are exact, as in AiryWaves; components that
/// come within reach of a point as it rises get their depth factors exactly.
///
/// Accuracy: an update multiplies a kept factor by one within truncation_bound + 4 eps of the exact
/// increment (the polynomial's and the complex product's rounding), so between exact evaluations each
/// kept factor stays within resync_interval (truncation_bound + 4 eps) = 7e-14 of its exact value, and a
/// term (a product of two kept factors and the temporal phasor, itself exact or at most resync_interval
/// products of exact rotations away from it) within `drift_bound`. The sums are
/// then AiryWaves's within drift_bound times the sum of the terms' magnitudes, plus the phase's rounding
/// (a few ulp of |psi| in both) and, with Wheeler stretching, the shift of z' by the elevation's error.
/// The sums run in the same fixed lanes as AiryWaves's, so every instruction-set variant gives the same
/// bits; the results are a deterministic function of the sequence of calls. One object per run: not
/// thread-safe. Allocates only in the constructor and reset().
class AiryPointTracker final : public MovingPointKinematics {
 public:
  /// Updates between exact evaluations of a point.
  static constexpr int resync_interval = 64;
  /// Largest Taylor remainder of an increment factor (relative).
  static constexpr double truncation_bound = 2e-16;
  /// Bound of a term's relative error from the kept factors.
  static constexpr double drift_bound =
      3.0 * resync_interval * (truncation_bound + 4.0 * std::numeric_limits<double>::epsilon()) +
      4.0 * std::numeric_limits<double>::epsilon();

  /// `waves` must outlive the tracker.
  AiryPointTracker(const AiryWaves& waves, std::size_t points);

  [[nodiscard]] WaterMotion at(std::size_t slot, const Eigen::Vector3d& position, double t) override {
    return with_elevation(slot, position, t).first;
  }
  /// The kinematics of the first `components` components (sorted by k: the longest waves; all by
  /// default) and the elevation above the point (all of them). With fewer than all, only those
  /// components' spatial phasors are kept up to date; the rest of the elevation, which only sets the
  /// stretched depth, is summed from phasors anchored at a nearby position, corrected to first order in
  /// the offset from it, and re-anchored when the point is more than `anchor_radius` [m] away. The
  /// second-order error of the rest is then at most r^2 / 2 sum_j a_j (k_j . e)^2 for an offset r e.
  [[nodiscard]] std::pair<WaterMotion, double> with_elevation(
      std::size_t slot, const Eigen::Vector3d& position, double t,
      std::size_t components = std::numeric_limits<std::size_t>::max(), double anchor_radius = 0.0);
  void reset(std::size_t points) override;
  [[nodiscard]] std::size_t points() const noexcept { return points_.size(); }
  [[nodiscard]] const AiryWaves& waves() const noexcept { return waves_; }
  /// Evaluations of the spatial phasors made exactly and by update since construction (diagnostics).
  [[nodiscard]] std::uint64_t exact_count() const noexcept { return exact_count_; }
  [[nodiscard]] std::uint64_t update_count() const noexcept { return update_count_; }
  /// Anchorings of the short waves' phasors for truncated evaluations (diagnostics).
  [[nodiscard]] std::uint64_t anchor_count() const noexcept { return anchorings_; }
  /// New times whose temporal phasors were advanced from a kept time by a kept step's rotation, and
  /// those computed exactly (diagnostics).
  [[nodiscard]] std::uint64_t advanced_time_count() const noexcept { return advanced_times_; }
  [[nodiscard]] std::uint64_t exact_time_count() const noexcept { return exact_times_; }

 private:
  struct Point {
    double x = 0.0, y = 0.0;      ///< m: where the kept spatial phasors are for
    double zs = 0.0;              ///< m: the stretched depth the kept depth factors are for
    std::size_t depth_valid = 0;  ///< the first depth_valid components' depth factors are kept
    int updates = -1;             ///< updates since the last exact evaluation; -1: none yet
    std::size_t reach_hint = 0;   ///< AiryWaves::reaching's count here
    std::size_t rotated = 0;      ///< the first `rotated` spatial phasors are those of (x, y)
    bool anchored = false;        ///< the anchored phasors a_j e^{-i k_j . (ax, ay)} are kept
    double ax = 0.0, ay = 0.0;    ///< m: the anchor
    double t = std::numeric_limits<double>::quiet_NaN();  ///< s: the time of the last evaluation
  };
  /// e^{-i k_j . p} of the first `count` components.
  void exact_phasors(const Eigen::Vector3d& p, double* re, double* im, std::size_t count) const;
  /// Adds the kinematics of components [begin, end) to out, their depth factors first updated by `terms`
  /// Taylor terms of e^{+-k dz} (0: kept as they are).
  void add_sum(std::size_t begin, std::size_t end, int terms, double dz, double* e, double* em,
               double* out) const;

  const AiryWaves& waves_;
  std::size_t n_;  ///< components
  std::vector<Point> points_;
  std::vector<double> x_re_, x_im_, e_, em_;   ///< per point, n_ each: spatial phasors and depth factors
  std::vector<double> anchor_re_, anchor_im_;  ///< per point, n_ each: amplitude x the anchor's phasors
  /// The elevation of components [first, n_) at the point from its anchored phasors.
  double anchored_elevation(std::size_t slot, Point& point, const Eigen::Vector3d& p, const double* t_re,
                            const double* t_im, std::size_t first, double anchor_radius);
  std::uint64_t anchorings_ = 0;
  /// Temporal phasors of `kept_times` distinct times (a sampler asks for several times per step,
  /// interleaved between points: one per sampling level in use), each n_ long; the least recently used
  /// is replaced, so that each level's latest sample time is still kept when its next one comes.
  static constexpr std::size_t kept_times = 16;
  std::vector<double> t_re_, t_im_;
  std::array<double, kept_times> times_;
  /// Multiplications by a step's rotation since each kept time's phasors were computed exactly.
  std::array<int, kept_times> chain_{};
  std::array<std::uint64_t, kept_times> used_{};  ///< when each kept time was last asked for
  std::uint64_t clock_ = 0;
  std::size_t last_time_ = 0;  ///< the kept time asked for last
  /// Rotations e^{i w_j step} of the steps by which points' times advance (a sampling level's interval,
  /// a run's time step): a time one such step after the point's previous one, if that is kept, takes its
  /// phasors times the rotation, a complex product per component instead of a sine and cosine, for up to
  /// resync_interval steps running. A step gets its rotation when it is met a second time among the last
  /// `kept_steps` without one; the least recently used rotation is replaced.
  static constexpr std::size_t kept_steps = 16;
  std::vector<double> r_re_, r_im_;
  std::array<double, kept_steps> steps_, unmatched_;
  std::array<std::uint64_t, kept_steps> step_used_{};
  std::size_t next_unmatched_ = 0;
  std::uint64_t advanced_times_ = 0, exact_times_ = 0;
  std::vector<double> cos_psi_, sin_psi_;  ///< workspace
  /// The temporal phasors at t, asked for `point` (whose previous time it takes as the step's start).
  std::pair<const double*, const double*> temporal(double t, Point& point);
  std::uint64_t exact_count_ = 0, update_count_ = 0;
};

}  // namespace seacable::waves

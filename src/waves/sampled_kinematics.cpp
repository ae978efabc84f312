// SPDX-License-Identifier: MIT
// Sampling levels by depth from the realised components, and the per-point samples and interpolation.
#include "seacable/waves/sampled_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lane_sums.hpp"
#include "vector_math.hpp"

namespace seacable::waves {
namespace {

/// A point takes the level it would have this much higher up and keeps it until it rises above that
/// level's limit or sinks this far below the next level's, so that a point heaving about a limit is not
/// re-sampled at every crossing [m].
constexpr double level_hysteresis = 2.0;

/// Acceleration variances (a w^2 f)^2 of each component with the horizontal (cosh, into h) and vertical
/// (sinh, into v) depth factors f at stretched depth zs, from decaying exponentials only: cosh and sinh of
/// k (z + d) over sinh k d are (e^{kz} +- e^{-k(z + 2d)}) / (1 - e^{-2kd}); two_d = +infinity for deep
/// water (both e^{kz}).
SEACABLE_VECTOR_CLONES void variance_kernel(std::size_t n, const double* k, const double* acc,
                                            const double* inv_den, double zs, double two_d, double* h,
                                            double* v) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    const double e = detail::exp_nonpositive(k[j] * zs),
                 image = detail::exp_nonpositive(-k[j] * (zs + two_d));
    const double fc = (e + image) * inv_den[j] * acc[j], fs = (e - image) * inv_den[j] * acc[j];
    h[j] = fc * fc, v[j] = fs * fs;
  }
}

}  // namespace

SamplingPlan::SamplingPlan(const WaveComponents& sea, double tolerance)
    : components_(sea.components),
      depth_(sea.depth),
      tolerance_(tolerance),
      sigma_eta_(std::sqrt(sea.variance())) {
  if (!(tolerance >= min_tolerance))
    throw std::invalid_argument("SamplingPlan: the tolerance must be at least " +
                                std::to_string(min_tolerance));
  if (components_.empty()) throw std::invalid_argument("SamplingPlan: the sea has no components");
  std::stable_sort(components_.begin(), components_.end(),
                   [](const WaveComponent& a, const WaveComponent& b) { return a.k < b.k; });
  for (const auto& c : components_) {
    k_.push_back(c.k);
    acceleration_amplitude_.push_back(c.amplitude * c.omega * c.omega);
    const double w2 = c.omega * c.omega;
    omega8_.push_back(w2 * w2 * w2 * w2);
    inv_den_.push_back(std::isfinite(depth_) ? 1.0 / -std::expm1(-2.0 * c.k * depth_) : 1.0);
  }
  std::vector<double> w_h, w_v;  // workspace of acceleration_variances
  const double budget = interpolation_tolerance();
  // The error is c D^4 times a frequency moment, so D_0 follows in closed form from the surface's.
  base_interval_ = std::pow(budget / relative_error(1.0, 0.0), 0.25);
  surface_margin_ = sigma_eta_;
  double k_min = std::numeric_limits<double>::infinity();
  for (const auto& c : components_)
    k_min = std::min(k_min, c.k);
  // The deepest depth worth searching: the seabed, or where the longest wave has decayed to e^-30.
  const double z_bottom = std::isfinite(depth_) ? -depth_ : -30.0 / k_min;
  for (int level = 0; level <= max_level; ++level) {
    const double d = interval(level);
    double& z = shallowest_[static_cast<std::size_t>(level)];
    if (level == 0 || relative_error(d, 0.0) <= budget) {  // D_0 meets it at the surface by construction
      z = 0.0;
    } else if ((level > 0 && !std::isfinite(shallowest_[static_cast<std::size_t>(level - 1)])) ||
               relative_error(d, z_bottom) > budget) {
      z = -std::numeric_limits<double>::infinity();
    } else {
      // The error falls with depth as the short waves die out: bisect for where it meets the tolerance,
      // below the finer level's depth (every coarser level is allowed only deeper down).
      double shallow = shallowest_[static_cast<std::size_t>(level - 1)], deep = z_bottom;
      for (int i = 0; i < 24; ++i) {  // to 6e-8 of the depth
        const double mid = 0.5 * (shallow + deep);
        (relative_error(d, mid) <= budget ? deep : shallow) = mid;
      }
      z = deep;
    }
    // The RMS wave number of the acceleration at the level's shallowest depth bounds its spatial gradient.
    const double zl = std::isfinite(z) ? z : z_bottom;
    const double sum_w = acceleration_variances(zl, w_h, w_v).first;
    double sum_wk2 = 0.0;
    for (std::size_t j = 0; j < k_.size(); ++j)
      sum_wk2 += w_h[j] * k_[j] * k_[j];
    const double k_rms = sum_w > 0.0 ? std::sqrt(sum_wk2 / sum_w) : 0.0;
    max_deviation_[static_cast<std::size_t>(level)] =
        k_rms > 0.0 ? tolerance / k_rms : std::numeric_limits<double>::infinity();
    // The highest point whose stretched depth under a trough of trough_deviations sigma is still z_L:
    // zs = h (z + a) / (h - a) (Wheeler) inverted, or z + a in deep water.
    const double a = trough_deviations * sigma_eta_;
    double& limit = limit_[static_cast<std::size_t>(level)];
    if (z >= 0.0)
      limit = std::numeric_limits<double>::infinity();
    else if (!std::isfinite(z))
      limit = -std::numeric_limits<double>::infinity();
    else
      limit = std::isfinite(depth_) && depth_ > a ? z * (depth_ - a) / depth_ - a : z - a;
  }

  // The components each depth needs: the tail (shortest waves) is dropped while it holds at most
  // (truncation_share x tolerance)^2 of the acceleration variance, horizontal and vertical.
  z_bottom_ = z_bottom;
  const double allowed = truncation_share * tolerance * truncation_share * tolerance;
  const std::size_t n = components_.size();
  truncation_.resize(kept_depths + 1);
  for (std::size_t i = 0; i <= kept_depths; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(kept_depths);
    const double zs = trough_stretched(z_bottom_ * u * u);
    const auto [total_h, total_v] = acceleration_variances(zs, w_h, w_v);
    std::size_t kept = n;
    double tail_h = 0.0, tail_v = 0.0;
    while (kept > 1) {
      tail_h += w_h[kept - 1], tail_v += w_v[kept - 1];
      if (tail_h > allowed * total_h || tail_v > allowed * total_v) break;
      --kept;
    }
    // A whole number of the kernels' 8 lanes (the remainder runs one component at a time, as slowly as
    // a block of 8), and never splitting equal k.
    kept = std::min(n, (kept + 7) / 8 * 8);
    while (kept < n && components_[kept].k == components_[kept - 1].k)
      ++kept;
    truncation_[i].components = kept;

    // The anchor radius: the tail's elevation errs by at most r^2 C / 2 (RMS), which moves the stretched
    // depth by (1 + zs/h) of it, and the acceleration by k_s times that relative. d(fc)/dz = k fs and
    // d(fs)/dz = k fc, so k_s^2 = sum (a k fs)^2 / sum (a fc)^2 (horizontal) or the same with fc and fs
    // swapped (vertical), the larger.
    double curvature2 = 0.0, slope_h = 0.0, slope_v = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double k = components_[j].k, a = components_[j].amplitude;
      if (j >= kept) curvature2 += 0.5 * a * a * k * k * k * k;
      slope_h += w_v[j] * k * k, slope_v += w_h[j] * k * k;  // w_v = (a w^2 fs)^2, w_h = (a w^2 fc)^2
    }
    const double k_s =
        std::sqrt(std::max(total_h > 0.0 ? slope_h / total_h : 0.0, total_v > 0.0 ? slope_v / total_v : 0.0));
    const double stretch = std::isfinite(depth_) ? 1.0 + zs / depth_ : 1.0;
    const double scale = k_s * stretch * std::sqrt(curvature2);
    truncation_[i].anchor_radius = scale > 0.0 ? std::sqrt(2.0 * anchoring_share * tolerance / scale)
                                               : std::numeric_limits<double>::infinity();
  }

  // The interpolation's gain: the means of w^4 and w^6 over each kinematic's variance at the mean depth,
  // not under the trough the levels assume: the gain is an average over the sea. The velocity's variance
  // is the acceleration's over w^2.
  gain_moments_.resize(kept_depths + 1);
  for (std::size_t i = 0; i <= kept_depths; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(kept_depths);
    (void)acceleration_variances(z_bottom_ * u * u, w_h, w_v);
    std::array<double, 4> m4{}, m6{}, den{};
    for (std::size_t j = 0; j < n; ++j) {
      const double w2 = components_[j].omega * components_[j].omega, w4 = w2 * w2;
      const double h = w_h[j], v = w_v[j];
      m4[0] += h * w2, m6[0] += h * w4, den[0] += h / w2;  // velocity: weights W / w^2
      m4[1] += v * w2, m6[1] += v * w4, den[1] += v / w2;
      m4[2] += h * w4, m6[2] += h * w4 * w2, den[2] += h;
      m4[3] += v * w4, m6[3] += v * w4 * w2, den[3] += v;
    }
    for (std::size_t q = 0; q < 4; ++q) {
      gain_moments_[i][q][0] = den[q] > 0.0 ? m4[q] / den[q] : 0.0;
      gain_moments_[i][q][1] = den[q] > 0.0 ? m6[q] / den[q] : 0.0;
    }
  }
}

SamplingPlan::Gain SamplingPlan::gain(double interval, double z) const {
  const double u = z < 0.0 ? std::min(z / z_bottom_, 1.0) : 0.0;
  const double x = static_cast<double>(kept_depths) * std::sqrt(u);
  const auto i = std::min(static_cast<std::size_t>(x), kept_depths - 1);
  const double f = x - static_cast<double>(i);
  const double d2 = interval * interval, d4 = d2 * d2;
  Gain out;
  for (std::size_t q = 0; q < 4; ++q) {
    const auto& a = gain_moments_[i][q];
    const auto& b = gain_moments_[i + 1][q];
    out.fourth[q] = d4 * ((1.0 - f) * a[0] + f * b[0]);
    out.sixth[q] = d4 * d2 * ((1.0 - f) * a[1] + f * b[1]);
  }
  return out;
}

double SamplingPlan::trough_stretched(double z) const {
  const double a = trough_deviations * sigma_eta_;
  const double zs = std::isfinite(depth_) && depth_ > a ? depth_ * (z + a) / (depth_ - a) : z + a;
  return std::min(zs, 0.0);
}

std::pair<double, double> SamplingPlan::acceleration_variances(double zs, std::vector<double>& w_h,
                                                               std::vector<double>& w_v) const {
  const std::size_t n = k_.size();
  w_h.resize(n);
  w_v.resize(n);
  variance_kernel(n, k_.data(), acceleration_amplitude_.data(), inv_den_.data(), zs,
                  std::isfinite(depth_) ? 2.0 * depth_ : std::numeric_limits<double>::infinity(), w_h.data(),
                  w_v.data());
  const double *h = w_h.data(), *v = w_v.data();
  double total_h = 0.0, total_v = 0.0;
  for (std::size_t j = 0; j < n; ++j)
    total_h += h[j], total_v += v[j];
  return {total_h, total_v};
}

double SamplingPlan::truncated_share(std::size_t kept, double zs) const {
  std::vector<double> w_h, w_v;
  const auto [total_h, total_v] = acceleration_variances(zs, w_h, w_v);
  double tail_h = 0.0, tail_v = 0.0;
  for (std::size_t j = kept; j < k_.size(); ++j)
    tail_h += w_h[j], tail_v += w_v[j];
  return std::max(total_h > 0.0 ? tail_h / total_h : 0.0, total_v > 0.0 ? tail_v / total_v : 0.0);
}

double SamplingPlan::relative_error(double interval, double zs) const {
  // Each component errs by c (w D)^4 relative: the error's variance is (c D^4)^2 sum W w^8.
  std::vector<double> w_h, w_v;
  const auto [total_h, total_v] = acceleration_variances(zs, w_h, w_v);
  double err_h = 0.0, err_v = 0.0;
  for (std::size_t j = 0; j < k_.size(); ++j)
    err_h += w_h[j] * omega8_[j], err_v += w_v[j] * omega8_[j];
  const double d2 = interval * interval, scale = interpolation_constant * d2 * d2;
  return scale * std::max(total_h > 0.0 ? std::sqrt(err_h / total_h) : 0.0,
                          total_v > 0.0 ? std::sqrt(err_v / total_v) : 0.0);
}

int SamplingPlan::level_at(double z) const {
  int level = 0;
  while (level < max_level && z <= limit_[static_cast<std::size_t>(level + 1)])
    ++level;
  return level;
}

SampledPointKinematics::SampledPointKinematics(std::unique_ptr<SurfacePointKinematics> exact,
                                               std::shared_ptr<const SamplingPlan> plan, std::size_t points)
    : exact_(std::move(exact)), plan_(std::move(plan)), points_(points) {}

void SampledPointKinematics::reset(std::size_t points) {
  points_.assign(points, Point{});
  exact_->reset(points);
}

Eigen::Vector3d SampledPointKinematics::predicted(const Point& point, double t) {
  // The kept calls oldest first: i0, i1, i2 (i2 the newest).
  const std::size_t i2 = point.newest, i1 = i2 == 0 ? 2 : i2 - 1, i0 = i1 == 0 ? 2 : i1 - 1;
  const auto& x = point.position;
  const auto& s = point.time;
  switch (point.calls) {
    case 3: {  // quadratic through the last three calls
      const double l0 = (t - s[i1]) * (t - s[i2]) / ((s[i0] - s[i1]) * (s[i0] - s[i2]));
      const double l1 = (t - s[i0]) * (t - s[i2]) / ((s[i1] - s[i0]) * (s[i1] - s[i2]));
      const double l2 = (t - s[i0]) * (t - s[i1]) / ((s[i2] - s[i0]) * (s[i2] - s[i1]));
      return l0 * x[i0] + l1 * x[i1] + l2 * x[i2];
    }
    case 2:
      return x[i2] + (t - s[i2]) / (s[i2] - s[i1]) * (x[i2] - x[i1]);
    default:
      return x[i2];
  }
}

void SampledPointKinematics::sample(std::size_t slot, Point& point, int k, double t) {
  ++samples_;
  const Eigen::Vector3d x = predicted(point, t);
  const auto& truncation = plan_->truncation_at(x.z());
  const auto taken = exact_->with_elevation(slot, x, t, truncation.components, truncation.anchor_radius);
  auto column = point.samples.col(k);
  column.segment<3>(0) = (taken.motion.velocity - taken.current).cast<float>();
  column.segment<3>(3) = taken.motion.acceleration.cast<float>();
  column(6) = static_cast<float>(taken.elevation);
  column.segment<3>(7) = (x - point.origin).cast<float>();
  column.segment<2>(10) = taken.current.head<2>().cast<float>();
}

WaterMotion SampledPointKinematics::exact(std::size_t slot, const Eigen::Vector3d& position, double t) {
  ++exact_calls_;
  return exact_->with_elevation(slot, position, t, SurfacePointKinematics::all_components, 0.0).motion;
}

void SampledPointKinematics::fill(std::size_t slot, Point& point, int level, double t) {
  point.level = level;
  point.interval = plan_->interval(level);
  point.rate = 1.0 / point.interval;
  point.max_deviation2 = plan_->max_deviation(level) * plan_->max_deviation(level);
  point.z_finer = plan_->level_limit(level);
  point.z_coarser = level < SamplingPlan::max_level ? plan_->level_limit(level + 1) - level_hysteresis
                                                    : -std::numeric_limits<double>::infinity();
  point.m = static_cast<std::int64_t>(std::floor(t * point.rate));
  point.repredicted = false;
  point.origin = point.position[point.newest];
  fills_ += 4;
  for (int k = 0; k < 4; ++k)
    sample(slot, point, k, static_cast<double>(point.m - 2 + k) * point.interval);
  refit(point);
}

void SampledPointKinematics::refit(Point& point) const {
  // Cubic Lagrange through f0 .. f3 at s = -2, -1, 0, 1 in powers of s: the weights -(s^3 - s) / 6,
  // (s^3 + s^2 - 2 s) / 2, -(s^3 + 2 s^2 - s - 2) / 2 and (s^3 + 3 s^2 + 2 s) / 6, collected.
  const auto& f = point.samples;
  auto& c = point.cubic;
  c.col(0) = f.col(2);
  c.col(1) = f.col(0) / 6.0f - f.col(1) + f.col(2) / 2.0f + f.col(3) / 3.0f;
  c.col(2) = (f.col(1) + f.col(3)) / 2.0f - f.col(2);
  c.col(3) = (f.col(3) - f.col(0)) / 6.0f + (f.col(1) - f.col(2)) / 2.0f;
  // The cubic's error on a harmonic, to sixth order in w D, its mean over the spectrum at the point's
  // depth taken out (SamplingPlan::gain): the gain (w D)^4 pi/24 (1 - (w D)^2 (2s^2 + 2s + 1)/6) on the
  // value and the phase (w D)^4 pi (2s + 1)/60 on its derivative in s, pi = (s+2)(s+1)s(s-1). The
  // correction is 0 at s = 0 and 1 (the samples), so it is folded into the cubic as s (s - 1)(alpha +
  // beta s) through its values at s = 1/3 and 2/3: the rest of pi's shape, s(s-1)(s-1/3)(s-2/3), is 1 %
  // of it, and a call costs what it did. Rows 0-5 (the waves' kinematics; the current is steady).
  const auto g = plan_->gain(point.interval, point.position[point.newest].z());
  Eigen::Matrix<float, 6, 1> fourth, sixth;
  for (const auto& [row, q] : {std::pair{0, 0}, {1, 0}, {2, 1}, {3, 2}, {4, 2}, {5, 3}}) {
    fourth(row) = static_cast<float>(g.fourth[static_cast<std::size_t>(q)]);
    sixth(row) = static_cast<float>(g.sixth[static_cast<std::size_t>(q)]);
  }
  const auto correction = [&c, &fourth, &sixth](float s) {
    const float pi = (s + 2.0f) * (s + 1.0f) * s * (s - 1.0f), a = pi / 24.0f,
                b = a * (2.0f * s * s + 2.0f * s + 1.0f) / 6.0f, phase = pi * (2.0f * s + 1.0f) / 60.0f;
    const auto k = c.topRows<6>();
    const Eigen::Matrix<float, 6, 1> value = ((k.col(3) * s + k.col(2)) * s + k.col(1)) * s + k.col(0);
    const Eigen::Matrix<float, 6, 1> slope = (k.col(3) * (3.0f * s) + k.col(2) * 2.0f) * s + k.col(1);
    return Eigen::Matrix<float, 6, 1>((a * fourth - b * sixth).cwiseProduct(value) -
                                      phase * fourth.cwiseProduct(slope));
  };
  // s (s - 1)(alpha + beta s) through d1 at 1/3 and d2 at 2/3, where s (s - 1) = -2/9.
  const Eigen::Matrix<float, 6, 1> d1 = correction(1.0f / 3.0f), d2 = correction(2.0f / 3.0f);
  const Eigen::Matrix<float, 6, 1> beta = -13.5f * (d2 - d1), alpha = 4.5f * d2 - 9.0f * d1;
  c.topRows<6>().col(1) -= alpha;
  c.topRows<6>().col(2) += alpha - beta;
  c.topRows<6>().col(3) += beta;
  point.submerged = submerged(point);
}

bool SampledPointKinematics::submerged(const Point& point) const {
  const auto& samples = point.samples;
  return ((samples.row(9).array() - samples.row(6).array()).cast<double>() + point.origin.z() <=
          -plan_->surface_margin())
             .all() &&
         (samples.row(6).array().cast<double>() >= -plan_->deepest_trough()).all();
}

WaterMotion SampledPointKinematics::at(std::size_t slot, const Eigen::Vector3d& p, double t) {
  Point& point = points_[slot];
  // Keep the last three calls (one per time: a repeated time keeps the newest position), in a ring.
  double gap = 0.0;
  if (point.calls > 0) {
    const double newest = point.time[point.newest];
    if (t < newest) {  // time went back (a retried step): start this point afresh
      point.calls = 0;
      point.level = -1;
    } else {
      gap = t - newest;
    }
  }
  if (point.calls > 0 && gap == 0.0) {
    point.position[point.newest] = p;
  } else {
    point.newest = point.newest == 2 ? 0 : point.newest + 1;
    point.position[point.newest] = p;
    point.time[point.newest] = t;
    if (point.calls < 3) ++point.calls;
  }

  // The point's step: the spacing of its last two kept times, so a repeated call at one time counts the
  // step that led to it (its own gap is 0, which made a node whose steps reach its interval refill its
  // four samples at every repeat). Such a node gains nothing by sampling and is evaluated exactly.
  const std::size_t previous = point.newest == 0 ? 2 : point.newest - 1;
  const double step = point.calls >= 2 ? point.time[point.newest] - point.time[previous] : 0.0;

  // A point keeps its level while it stays between the limit of that level (above it, a finer one is
  // needed) and `level_hysteresis` below the next level's limit (there a coarser one will do).
  if (point.level >= 0 && !(p.z() <= point.z_finer && p.z() > point.z_coarser)) point.level = -1;
  if (point.level < 0) {
    const int level = plan_->level_at(p.z() + level_hysteresis);
    if (step >= plan_->interval(level)) return exact(slot, p, t);  // steps too long to gain by sampling
    fill(slot, point, level, t);
  } else if (step >= point.interval) {
    point.level = -1;
    return exact(slot, p, t);
  }
  const double d = point.interval, steps = t * point.rate;
  // floor, without a library call at every step for the usual t >= 0
  auto m = static_cast<std::int64_t>(steps);
  if (static_cast<double>(m) > steps) --m;
  if (m > point.m + 2) {
    fill(slot, point, point.level, t);
  } else if (m > point.m) {
    for (; point.m < m; ++point.m) {  // the samples move on by one interval; the new one is predicted
      for (int k = 0; k < 3; ++k)
        point.samples.col(k) = point.samples.col(k + 1);
      sample(slot, point, 3, static_cast<double>(point.m + 2) * d);
    }
    point.repredicted = false;
    refit(point);
  }

  // The cubic at s = t / d - m in [0, 1), by Horner's rule.
  const auto s = static_cast<float>(steps - static_cast<double>(point.m));
  const auto interpolate = [&point, s] {
    const auto& c = point.cubic;
    return Eigen::Matrix<float, 12, 1>(((c.col(3) * s + c.col(2)) * s + c.col(1)) * s + c.col(0));
  };
  Eigen::Matrix<float, 12, 1> value = interpolate();
  const Eigen::Vector3d offset = p - point.origin;
  if ((offset - value.segment<3>(7).cast<double>()).squaredNorm() > point.max_deviation2) {
    if (point.repredicted) return exact(slot, p, t);
    sample(slot, point, 3, static_cast<double>(point.m + 1) * d);
    point.repredicted = true;
    ++repredictions_;
    refit(point);
    value = interpolate();
    if ((offset - value.segment<3>(7).cast<double>()).squaredNorm() > point.max_deviation2)
      return exact(slot, p, t);
  }
  // Interpolate only well under the surface (nearer, the surface may cross the point between samples)
  // and under a trough no deeper than the plan allows for.
  const auto eta = static_cast<double>(value(6));
  if (!point.submerged || p.z() > eta - plan_->surface_margin() || eta < -plan_->deepest_trough())
    return exact(slot, p, t);

  ++interpolated_;
  WaterMotion out;
  out.velocity = value.segment<3>(0).cast<double>();
  out.velocity.head<2>() += value.segment<2>(10).cast<double>();
  out.acceleration = value.segment<3>(3).cast<double>();
  return out;
}

}  // namespace seacable::waves

// SPDX-License-Identifier: MIT
// Kept phasors and depth factors of moving points, multiplied by their increments.
#include "seacable/waves/airy_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "lane_sums.hpp"
#include "vector_math.hpp"

namespace seacable::waves {
namespace {
using detail::for_each_in_lanes;
using detail::KinematicsLanes;

// Taylor coefficients of cos and sin(x)/x in x^2 (alternating) and of cosh and sinh(x)/x (their moduli).
constexpr double cos_coefficient[6] = {1.0, -1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800};
constexpr double sin_coefficient[6] = {1.0, -1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800};
constexpr double cosh_coefficient[6] = {1.0, 1.0 / 2, 1.0 / 24, 1.0 / 720, 1.0 / 40320, 1.0 / 3628800};
constexpr double sinh_coefficient[6] = {1.0, 1.0 / 6, 1.0 / 120, 1.0 / 5040, 1.0 / 362880, 1.0 / 39916800};

/// The largest |increment| served by polynomials of 2, 3, 4 and 5 terms in x^2: the first omitted terms,
/// x^(2m+2) / (2m+2)! (cos, cosh) and x^(2m+3) / (2m+3)! (sin, sinh), are then at most 1.0e-18, 1.6e-17,
/// 2.8e-17 and 1.2e-16 (1.6e-16 of e^-0.25 for the depth factor): within truncation_bound.
constexpr double tier_limit[4] = {3e-3, 3e-2, 0.1, 0.25};

/// Polynomial terms for an increment of at most `bound` in magnitude; 0 for none, -1 for an exact evaluation.
int terms_for(double bound) {
  if (bound == 0.0) return 0;
  for (int i = 0; i < 4; ++i)
    if (bound <= tier_limit[i]) return i + 2;
  return -1;
}

template <int terms>
[[gnu::always_inline]] inline double polynomial(const double (&c)[6], double z) {
  double p = c[terms];
  for (int m = terms - 1; m >= 0; --m)
    p = p * z + c[m];
  return p;
}

/// Multiplies the kept spatial phasors X_j by e^{-i (kx_j dx + ky_j dy)} (terms > 0) and writes
/// e^{i psi_j} = T_j X_j as (cos psi, sin psi).
template <int terms>
[[gnu::always_inline]] inline void rotate_body(std::size_t n, const double* kx, const double* ky, double dx,
                                               double dy, const double* t_re, const double* t_im,
                                               double* x_re, double* x_im, double* cos_psi, double* sin_psi) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    double xr = x_re[j], xi = x_im[j];
    if constexpr (terms > 0) {
      const double theta = kx[j] * dx + ky[j] * dy;
      const double z = theta * theta;
      const double c = polynomial<terms>(cos_coefficient, z);
      const double s = theta * polynomial<terms>(sin_coefficient, z);
      const double r = xr * c + xi * s;
      xi = xi * c - xr * s;
      xr = r;
      x_re[j] = xr;
      x_im[j] = xi;
    }
    cos_psi[j] = t_re[j] * xr - t_im[j] * xi;
    sin_psi[j] = t_re[j] * xi + t_im[j] * xr;
  }
}

#define SEACABLE_ROTATE(terms)                                                                               \
  SEACABLE_VECTOR_CLONES void rotate_##terms(std::size_t n, const double* kx, const double* ky, double dx,   \
                                             double dy, const double* t_re, const double* t_im,              \
                                             double* x_re, double* x_im, double* cos_psi, double* sin_psi) { \
    rotate_body<terms>(n, kx, ky, dx, dy, t_re, t_im, x_re, x_im, cos_psi, sin_psi);                         \
  }
SEACABLE_ROTATE(0)
SEACABLE_ROTATE(2)
SEACABLE_ROTATE(3)
SEACABLE_ROTATE(4)
SEACABLE_ROTATE(5)
#undef SEACABLE_ROTATE

void rotate_kernel(int terms, std::size_t n, const double* kx, const double* ky, double dx, double dy,
                   const double* t_re, const double* t_im, double* x_re, double* x_im, double* cos_psi,
                   double* sin_psi) {
  switch (terms) {
    case 2:
      return rotate_2(n, kx, ky, dx, dy, t_re, t_im, x_re, x_im, cos_psi, sin_psi);
    case 3:
      return rotate_3(n, kx, ky, dx, dy, t_re, t_im, x_re, x_im, cos_psi, sin_psi);
    case 4:
      return rotate_4(n, kx, ky, dx, dy, t_re, t_im, x_re, x_im, cos_psi, sin_psi);
    case 5:
      return rotate_5(n, kx, ky, dx, dy, t_re, t_im, x_re, x_im, cos_psi, sin_psi);
    default:
      return rotate_0(n, kx, ky, dx, dy, t_re, t_im, x_re, x_im, cos_psi, sin_psi);
  }
}

/// e^{-i (kx_j x + ky_j y)} (|argument| within the vectorised reduction's range).
SEACABLE_VECTOR_CLONES void spatial_kernel(std::size_t n, const double* kx, const double* ky, double x,
                                           double y, double* re, double* im) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j)
    detail::sin_cos(-(kx[j] * x + ky[j] * y), im[j], re[j]);
}

/// e^{i w_j step}.
SEACABLE_VECTOR_CLONES void rotation_kernel(std::size_t n, const double* omega, double step, double* re,
                                            double* im) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j)
    detail::sin_cos(omega[j] * step, im[j], re[j]);
}

/// (re, im) = (from_re + i from_im) (r_re + i r_im), element by element (in place allowed).
SEACABLE_VECTOR_CLONES void advance_kernel(std::size_t n, const double* from_re, const double* from_im,
                                           const double* r_re, const double* r_im, double* re, double* im) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    const double a = from_re[j] * r_re[j] - from_im[j] * r_im[j];
    im[j] = from_re[j] * r_im[j] + from_im[j] * r_re[j];
    re[j] = a;
  }
}

/// e^{k_j zs} and e^{-k_j zs} (zs <= 0, k_j |zs| <= 30).
SEACABLE_VECTOR_CLONES void depth_kernel(std::size_t n, const double* k, double zs, double* e, double* em) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    e[j] = detail::exp_nonpositive(k[j] * zs);
    em[j] = 1.0 / e[j];
  }
}

/// sum_j Re P_j + theta_j Im P_j, P_j = T_j A_j, theta_j = kx_j dx + ky_j dy: the elevation of components
/// with anchored phasors A_j = a_j e^{-i k_j . x0} at x0 + (dx, dy), to first order in theta
/// (a_j cos psi_j = Re(P_j e^{-i theta_j})).
SEACABLE_VECTOR_CLONES double anchored_kernel(std::size_t n, const double* t_re, const double* t_im,
                                              const double* a_re, const double* a_im, const double* kx,
                                              const double* ky, double dx, double dy) {
  double partial[detail::lanes] = {};
  for_each_in_lanes(n, [&](std::size_t j, std::size_t l) {
    const double re = t_re[j] * a_re[j] - t_im[j] * a_im[j];
    const double im = t_re[j] * a_im[j] + t_im[j] * a_re[j];
    partial[l] += re + (kx[j] * dx + ky[j] * dy) * im;
  });
  return detail::total(partial);
}

/// Per-component arrays of the kinematics sum, from the first component summed.
struct TrackedTerms {
  const double *k, *e2kh, *inv_den, *a_omega, *a_omega2, *cos_heading, *sin_heading, *cos_psi, *sin_psi;
  double *e, *em;
};

/// As AiryWaves's sum, with the depth factors e^{kz'}, e^{-kz'} kept: first multiplied by e^{+-k dz}
/// (terms > 0), then used; with `image` they include the seabed's image term e^{-k(z'+2h)}.
template <int terms, bool image>
[[gnu::always_inline]] inline void tracked_sum_body(std::size_t n, const TrackedTerms& in, double dz,
                                                    double* out) {
  KinematicsLanes sums;
  for_each_in_lanes(n, [&](std::size_t j, std::size_t l) {
    double e = in.e[j], em = in.em[j];
    if constexpr (terms > 0) {
      const double zeta = in.k[j] * dz;
      const double z = zeta * zeta;
      const double even = polynomial<terms>(cosh_coefficient, z);
      const double odd = zeta * polynomial<terms>(sinh_coefficient, z);
      e = e * (even + odd);
      em = em * (even - odd);
      in.e[j] = e;
      in.em[j] = em;
    }
    double fc = e, fs = e;
    if constexpr (image) {
      const double back = in.e2kh[j] * em;  // e^{-k z'} e^{-2kh} <= e^{-kh}
      fc = (e + back) * in.inv_den[j], fs = (e - back) * in.inv_den[j];
    }
    sums.add(l, in.a_omega[j], in.a_omega2[j], fc, fs, in.cos_psi[j], in.sin_psi[j], in.cos_heading[j],
             in.sin_heading[j]);
  });
  sums.add_totals_to(out);
}

// One function per variant, as AiryWaves's kernels: with all of them inlined into one function, GCC 12
// left the loops scalar.
#define SEACABLE_TRACKED_SUM(terms, image)                                                         \
  SEACABLE_VECTOR_CLONES void tracked_sum_##terms##_##image(std::size_t n, const TrackedTerms& in, \
                                                            double dz, double* out) {              \
    tracked_sum_body<terms, image>(n, in, dz, out);                                                \
  }
SEACABLE_TRACKED_SUM(0, true)
SEACABLE_TRACKED_SUM(2, true)
SEACABLE_TRACKED_SUM(3, true)
SEACABLE_TRACKED_SUM(4, true)
SEACABLE_TRACKED_SUM(5, true)
SEACABLE_TRACKED_SUM(0, false)
SEACABLE_TRACKED_SUM(2, false)
SEACABLE_TRACKED_SUM(3, false)
SEACABLE_TRACKED_SUM(4, false)
SEACABLE_TRACKED_SUM(5, false)
#undef SEACABLE_TRACKED_SUM

void tracked_sum_kernel(int terms, bool image, std::size_t n, const TrackedTerms& in, double dz,
                        double* out) {
  switch (terms) {
    case 2:
      return image ? tracked_sum_2_true(n, in, dz, out) : tracked_sum_2_false(n, in, dz, out);
    case 3:
      return image ? tracked_sum_3_true(n, in, dz, out) : tracked_sum_3_false(n, in, dz, out);
    case 4:
      return image ? tracked_sum_4_true(n, in, dz, out) : tracked_sum_4_false(n, in, dz, out);
    case 5:
      return image ? tracked_sum_5_true(n, in, dz, out) : tracked_sum_5_false(n, in, dz, out);
    default:
      return image ? tracked_sum_0_true(n, in, dz, out) : tracked_sum_0_false(n, in, dz, out);
  }
}
}  // namespace

AiryPointTracker::AiryPointTracker(const AiryWaves& waves, std::size_t points)
    : waves_(waves),
      n_(waves.size()),
      t_re_(kept_times * n_),
      t_im_(kept_times * n_),
      r_re_(kept_steps * n_),
      r_im_(kept_steps * n_),
      cos_psi_(n_),
      sin_psi_(n_) {
  times_.fill(std::numeric_limits<double>::quiet_NaN());
  steps_.fill(std::numeric_limits<double>::quiet_NaN());
  unmatched_.fill(std::numeric_limits<double>::quiet_NaN());
  reset(points);
}

std::pair<const double*, const double*> AiryPointTracker::temporal(double t, Point& point) {
  ++clock_;
  const double previous = point.t;
  point.t = t;
  if (times_[last_time_] == t) {  // the commonest case: the points of a level one after another
    used_[last_time_] = clock_;
    return {t_re_.data() + last_time_ * n_, t_im_.data() + last_time_ * n_};
  }
  std::size_t c = 0, from = kept_times;
  for (std::size_t i = 0; i < kept_times; ++i) {
    if (times_[i] == t) {
      used_[i] = clock_;
      last_time_ = i;
      return {t_re_.data() + i * n_, t_im_.data() + i * n_};
    }
    if (times_[i] == previous) from = i;
    if (used_[i] < used_[c]) c = i;
  }
  used_[c] = clock_;
  times_[c] = t;
  last_time_ = c;
  double *re = t_re_.data() + c * n_, *im = t_im_.data() + c * n_;
  const double step = t - previous;
  if (from < kept_times && chain_[from] < resync_interval && step > 0.0 &&
      waves_.max_omega_ * step <= detail::sin_cos_max_argument) {
    std::size_t r = kept_steps;
    for (std::size_t i = 0; i < kept_steps && r == kept_steps; ++i)
      if (steps_[i] == step) r = i;
    if (r == kept_steps && std::find(unmatched_.begin(), unmatched_.end(), step) != unmatched_.end()) {
      r = static_cast<std::size_t>(std::min_element(step_used_.begin(), step_used_.end()) -
                                   step_used_.begin());
      steps_[r] = step;
      rotation_kernel(n_, waves_.omega_.data(), step, r_re_.data() + r * n_, r_im_.data() + r * n_);
    }
    if (r < kept_steps) {
      step_used_[r] = clock_;
      advance_kernel(n_, t_re_.data() + from * n_, t_im_.data() + from * n_, r_re_.data() + r * n_,
                     r_im_.data() + r * n_, re, im);
      chain_[c] = chain_[from] + 1;
      ++advanced_times_;
      return {re, im};
    }
    unmatched_[next_unmatched_] = step;
    next_unmatched_ = (next_unmatched_ + 1) % kept_steps;
  }
  waves_.phases(Eigen::Vector3d::Zero(), t, 0, n_, re, im);
  chain_[c] = 0;
  ++exact_times_;
  return {re, im};
}

void AiryPointTracker::reset(std::size_t points) {
  points_.assign(points, Point{});
  for (auto* v : {&x_re_, &x_im_, &e_, &em_, &anchor_re_, &anchor_im_})
    v->assign(points * n_, 0.0);
}

double AiryPointTracker::anchored_elevation(std::size_t slot, Point& point, const Eigen::Vector3d& p,
                                            const double* t_re, const double* t_im, std::size_t first,
                                            double anchor_radius) {
  double *a_re = anchor_re_.data() + slot * n_, *a_im = anchor_im_.data() + slot * n_;
  double dx = p.x() - point.ax, dy = p.y() - point.ay;
  if (!point.anchored || !(dx * dx + dy * dy <= anchor_radius * anchor_radius)) {
    exact_phasors(p, a_re, a_im, n_);
    for (std::size_t j = 0; j < n_; ++j) {
      a_re[j] *= waves_.amplitude_[j];
      a_im[j] *= waves_.amplitude_[j];
    }
    point.anchored = true;
    point.ax = p.x(), point.ay = p.y();
    dx = dy = 0.0;
    ++anchorings_;
  }
  return anchored_kernel(n_ - first, t_re + first, t_im + first, a_re + first, a_im + first,
                         waves_.kx_.data() + first, waves_.ky_.data() + first, dx, dy);
}

void AiryPointTracker::exact_phasors(const Eigen::Vector3d& p, double* re, double* im,
                                     std::size_t count) const {
  const double x = p.x(), y = p.y();
  const double *kx = waves_.kx_.data(), *ky = waves_.ky_.data();
  if (waves_.max_k_ * (std::abs(x) + std::abs(y)) > detail::sin_cos_max_argument) {
    for (std::size_t j = 0; j < count; ++j) {  // beyond the vectorised reduction's range: the C library
      const double a = -(kx[j] * x + ky[j] * y);
      re[j] = std::cos(a);
      im[j] = std::sin(a);
    }
    return;
  }
  spatial_kernel(count, kx, ky, x, y, re, im);
}

std::pair<WaterMotion, double> AiryPointTracker::with_elevation(std::size_t slot, const Eigen::Vector3d& p,
                                                                double t, std::size_t components,
                                                                double anchor_radius) {
  Point& point = points_[slot];
  const auto [t_re, t_im] = temporal(t, point);  // once per time for all points: e^{i (w t + phase)}
  // The components whose phases are evaluated here; the others' elevation comes from the anchor.
  const std::size_t m = std::min(components, n_);
  double *x_re = x_re_.data() + slot * n_, *x_im = x_im_.data() + slot * n_;
  double dx = 0.0, dy = 0.0;
  int terms = -1;
  if (point.updates >= 0 && point.updates < resync_interval && point.rotated >= m) {
    // The increment is that of the stored position, itself exact: the kept phasors follow the sum of the
    // rounded increments, within a few ulp of each increment (not of the position) of the point's track.
    // Only the m longest waves are rotated, so the largest of their k sets the polynomial.
    dx = p.x() - point.x, dy = p.y() - point.y;
    terms = terms_for((m == n_ ? waves_.max_k_ : waves_.k_[m - 1]) * std::sqrt(dx * dx + dy * dy));
  }
  if (terms < 0) {
    exact_phasors(p, x_re, x_im, m);
    point.updates = 0;
    point.depth_valid = 0;
    terms = 0;
    ++exact_count_;
  } else {
    ++point.updates;
    ++update_count_;
  }
  rotate_kernel(terms, m, waves_.kx_.data(), waves_.ky_.data(), dx, dy, t_re, t_im, x_re, x_im,
                cos_psi_.data(), sin_psi_.data());
  point.x = p.x(), point.y = p.y();
  point.rotated = m;
  double eta = detail::dot_kernel(m, waves_.amplitude_.data(), cos_psi_.data());
  if (m < n_) eta += anchored_elevation(slot, point, p, t_re, t_im, m, anchor_radius);
  if (p.z() > eta) return {WaterMotion{}, eta};

  const double zs = std::min(waves_.stretched_z(p.z(), eta), 0.0);
  const std::size_t reach = std::min(waves_.reaching(zs, point.reach_hint), m);
  std::size_t kept = std::min(point.depth_valid, reach);
  const double dz = zs - point.zs;
  int depth_terms = 0;
  if (kept > 0) {
    // The longest waves' depth factors are updated while k |dz| is within the polynomials' range; the
    // shorter ones' (sorted by k) computed afresh, rather than all of them when the shortest is out of it.
    // (A walk: each component it passes gets an exp below, which costs more than the step.)
    while (kept > 0 && !(waves_.k_[kept - 1] * std::abs(dz) <= tier_limit[3]))
      --kept;
    if (kept > 0) depth_terms = terms_for(waves_.k_[kept - 1] * std::abs(dz));
  }
  double *e = e_.data() + slot * n_, *em = em_.data() + slot * n_;
  if (reach > kept) depth_kernel(reach - kept, waves_.k_.data() + kept, zs, e + kept, em + kept);
  point.zs = zs;
  point.depth_valid = reach;

  double out[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  add_sum(0, kept, depth_terms, dz, e, em, out);
  add_sum(kept, reach, 0, dz, e, em, out);
  WaterMotion motion;
  motion.velocity = {out[0], out[1], out[2]};
  motion.acceleration = {out[3], out[4], out[5]};
  return {motion, eta};
}

void AiryPointTracker::add_sum(std::size_t begin, std::size_t end, int terms, double dz, double* e,
                               double* em, double* out) const {
  if (end <= begin) return;
  const AiryWaves& w = waves_;
  const TrackedTerms in{w.k_.data() + begin,
                        w.e2kh_.data() + begin,
                        w.inv_den_.data() + begin,
                        w.a_omega_.data() + begin,
                        w.a_omega2_.data() + begin,
                        w.cos_heading_.data() + begin,
                        w.sin_heading_.data() + begin,
                        cos_psi_.data() + begin,
                        sin_psi_.data() + begin,
                        e + begin,
                        em + begin};
  // Every component takes the image kernel in finite depth, in one pass: past k (h + z') = 20 (where
  // AiryWaves::sum switches kernels) the image term is below half an ulp of e^{kz'} and 1 / (1 - e^{-2kh})
  // rounds to 1, so each term is the same, and one kernel call instead of two saved about 30 ns a sample.
  tracked_sum_kernel(terms, !w.deep_, end - begin, in, dz, out);
}

}  // namespace seacable::waves

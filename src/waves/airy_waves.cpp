// SPDX-License-Identifier: MIT
// Airy wave kinematics with depth factors in a form that neither overflows nor loses accuracy at large kh.
#include "seacable/waves/airy_waves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "lane_sums.hpp"
#include "seacable/waves/airy_tracker.hpp"
#include "vector_math.hpp"

namespace seacable::waves {

SEACABLE_VECTOR_CLONES double detail::dot_kernel(std::size_t n, const double* a, const double* b) {
  double partial[detail::lanes] = {};
  detail::for_each_in_lanes(n, [&](std::size_t j, std::size_t l) { partial[l] += a[j] * b[j]; });
  return detail::total(partial);
}

namespace {
using detail::dot_kernel;
using detail::for_each_in_lanes;
using detail::KinematicsLanes;
/// Depth factors below e^-30 = 9e-14 are dropped.
constexpr double max_decay_exponent = 30.0;
/// Phases evaluated per pass, kept on the stack: 2 x 2 KiB.
constexpr std::size_t chunk = 256;
/// Phases kept for a one-pass evaluation of elevation and kinematics: 2 x 4 KiB.
constexpr std::size_t max_cached_phases = 512;
/// e^{-2kh} below this is set to 0: its share of a depth factor is then below 1e-174 (k|z'| <= 30), and
/// no subnormal numbers slow the sums.
constexpr double negligible_e2kh = 1e-200;
/// Past k (h + z') = 20 the image term e^{-k(z'+2h)} is below 4e-18 of e^{kz'}: under half an ulp.
constexpr double image_decay_exponent = 20.0;

/// cos and sin of psi_j = w_j t - kx_j x - ky_j y + phase_j, j < n (|psi| within the reduction's range).
SEACABLE_VECTOR_CLONES void phase_kernel(std::size_t n, const double* omega, const double* kx,
                                         const double* ky, const double* phase, double x, double y, double t,
                                         double* cos_psi, double* sin_psi) {
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j)
    detail::sin_cos(omega[j] * t - kx[j] * x - ky[j] * y + phase[j], sin_psi[j], cos_psi[j]);
}

/// Per-component arrays of the kinematics sum, from the first component summed.
struct SumTerms {
  const double *k, *e2kh, *inv_den, *a_omega, *a_omega2, *cos_heading, *sin_heading, *cos_psi, *sin_psi;
};

/// Adds the n components' velocity (u_x, u_y, w) and acceleration (a_x, a_y, a_z) at stretched depth zs
/// into out; with `image`, the depth factors include the seabed's image term e^{-k(z'+2h)}.
template <bool image>
[[gnu::always_inline]] inline void sum_kernel_body(std::size_t n, const SumTerms& in, double zs,
                                                   double* out) {
  KinematicsLanes sums;
  for_each_in_lanes(n, [&](std::size_t j, std::size_t l) {
    const double e = detail::exp_nonpositive(in.k[j] * zs);
    double fc = e, fs = e;
    if constexpr (image) {
      const double back = in.e2kh[j] / e;  // e^{-k z'} e^{-2kh} <= e^{-kh}
      fc = (e + back) * in.inv_den[j], fs = (e - back) * in.inv_den[j];
    }
    sums.add(l, in.a_omega[j], in.a_omega2[j], fc, fs, in.cos_psi[j], in.sin_psi[j], in.cos_heading[j],
             in.sin_heading[j]);
  });
  sums.add_totals_to(out);
}

SEACABLE_VECTOR_CLONES void sum_kernel_image(std::size_t n, const SumTerms& in, double zs, double* out) {
  sum_kernel_body<true>(n, in, zs, out);
}

SEACABLE_VECTOR_CLONES void sum_kernel_deep(std::size_t n, const SumTerms& in, double zs, double* out) {
  sum_kernel_body<false>(n, in, zs, out);
}
}  // namespace

AiryWaves::AiryWaves(const WaveComponents& sea, Stretching stretching)
    : depth_(sea.depth), deep_(std::isinf(sea.depth)), stretching_(stretching) {
  std::vector<std::size_t> order(sea.components.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sea.components[a].k < sea.components[b].k; });
  for (std::size_t i : order) {
    const auto& c = sea.components[i];
    omega_.push_back(c.omega);
    k_.push_back(c.k);
    kx_.push_back(c.k * std::cos(c.heading));
    ky_.push_back(c.k * std::sin(c.heading));
    amplitude_.push_back(c.amplitude);
    phase_.push_back(c.phase);
    cos_heading_.push_back(std::cos(c.heading));
    sin_heading_.push_back(std::sin(c.heading));
    a_omega_.push_back(c.amplitude * c.omega);
    a_omega2_.push_back(c.amplitude * c.omega * c.omega);
    // cosh k(z+h) / sinh kh = (e^{kz} + e^{-kz} e^{-2kh}) / (1 - e^{-2kh}), and likewise for sinh with a
    // minus: neither overflows nor cancels at large kh.
    const double e2kh = deep_ ? 0.0 : std::exp(-2.0 * c.k * depth_);
    e2kh_.push_back(e2kh < negligible_e2kh ? 0.0 : e2kh);
    inv_den_.push_back(1.0 / (1.0 - e2kh_.back()));
  }
  for (const auto& c : sea.components) {
    max_omega_ = std::max(max_omega_, std::abs(c.omega));
    max_k_ = std::max(max_k_, std::abs(c.k));
    max_phase_ = std::max(max_phase_, std::abs(c.phase));
  }
}

void AiryWaves::phases(const Eigen::Vector3d& p, double t, std::size_t begin, std::size_t n, double* cos_psi,
                       double* sin_psi) const {
  const double x = p.x(), y = p.y();
  const double *omega = omega_.data() + begin, *kx = kx_.data() + begin, *ky = ky_.data() + begin,
               *phase = phase_.data() + begin;
  if (max_omega_ * std::abs(t) + max_k_ * (std::abs(x) + std::abs(y)) + max_phase_ >
      detail::sin_cos_max_argument) {
    for (std::size_t j = 0; j < n; ++j) {  // beyond the vectorised reduction's range: the C library
      const double psi = omega[j] * t - kx[j] * x - ky[j] * y + phase[j];
      cos_psi[j] = std::cos(psi);
      sin_psi[j] = std::sin(psi);
    }
    return;
  }
  phase_kernel(n, omega, kx, ky, phase, x, y, t, cos_psi, sin_psi);
}

std::unique_ptr<MovingPointKinematics> AiryWaves::track(std::size_t points) const {
  return std::make_unique<AiryPointTracker>(*this, points);
}

double AiryWaves::elevation(double x, double y, double t) const {
  std::array<double, chunk> c, s;
  double eta = 0.0;
  for (std::size_t begin = 0; begin < omega_.size(); begin += chunk) {
    const std::size_t n = std::min(chunk, omega_.size() - begin);
    phases({x, y, 0.0}, t, begin, n, c.data(), s.data());
    eta += dot_kernel(n, amplitude_.data() + begin, c.data());
  }
  return eta;
}

double AiryWaves::stretched_z(double z, double eta) const {
  if (stretching_ == Stretching::vertical) return std::min(z, 0.0);
  return deep_ ? z - eta : depth_ * (z - eta) / (depth_ + eta);
}

WaterMotion AiryWaves::at(const Eigen::Vector3d& p, double t) const {
  return with_elevation(p, t).first;
}

std::size_t AiryWaves::reaching(double zs) const {
  if (!(zs < 0.0)) return k_.size();
  return static_cast<std::size_t>(std::upper_bound(k_.begin(), k_.end(), max_decay_exponent / -zs) -
                                  k_.begin());
}

std::size_t AiryWaves::reaching(double zs, std::size_t& hint) const {
  if (!(zs < 0.0)) return k_.size();
  // The number of leading k_j <= limit, std::upper_bound's answer, by a walk from the hint.
  const double limit = max_decay_exponent / -zs;
  std::size_t r = std::min(hint, k_.size());
  while (r < k_.size() && !(limit < k_[r]))
    ++r;
  while (r > 0 && limit < k_[r - 1])
    --r;
  return hint = r;
}

std::pair<WaterMotion, double> AiryWaves::with_elevation(const Eigen::Vector3d& p, double t) const {
  if (omega_.size() > max_cached_phases) {
    const double eta = elevation(p.x(), p.y(), t);
    return {at_elevation(p, t, eta), eta};
  }
  // One evaluation of each phase serves the elevation and the kinematics.
  std::array<double, max_cached_phases> cos_psi, sin_psi;
  const std::size_t n = omega_.size();
  phases(p, t, 0, n, cos_psi.data(), sin_psi.data());
  const double eta = dot_kernel(n, amplitude_.data(), cos_psi.data());
  if (p.z() > eta) return {WaterMotion{}, eta};
  const double zs = std::min(stretched_z(p.z(), eta), 0.0);
  return {sum(p, t, zs, reaching(zs), cos_psi.data(), sin_psi.data()), eta};
}

WaterMotion AiryWaves::at_elevation(const Eigen::Vector3d& p, double t, double eta) const {
  if (p.z() > eta) return {};
  const double zs = std::min(stretched_z(p.z(), eta), 0.0);
  return sum(p, t, zs, reaching(zs), nullptr, nullptr);
}

std::size_t AiryWaves::with_image(double zs, std::size_t n) const {
  if (deep_) return 0;
  return std::min(
      n, static_cast<std::size_t>(
             std::upper_bound(k_.begin(), k_.end(), image_decay_exponent / (depth_ + zs)) - k_.begin()));
}

WaterMotion AiryWaves::sum(const Eigen::Vector3d& p, double t, double zs, std::size_t n,
                           const double* cos_psi, const double* sin_psi) const {
  // Components [0, n_image) need the seabed's image term at this depth; the shorter ones do not.
  const std::size_t n_image = with_image(zs, n);
  double out[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  std::array<double, chunk> c_buffer, s_buffer;
  for (std::size_t begin = 0; begin < n; begin += chunk) {
    const std::size_t m = std::min(chunk, n - begin);
    SumTerms in{k_.data() + begin,
                e2kh_.data() + begin,
                inv_den_.data() + begin,
                a_omega_.data() + begin,
                a_omega2_.data() + begin,
                cos_heading_.data() + begin,
                sin_heading_.data() + begin,
                cos_psi ? cos_psi + begin : nullptr,
                sin_psi ? sin_psi + begin : nullptr};
    if (cos_psi == nullptr) {
      phases(p, t, begin, m, c_buffer.data(), s_buffer.data());
      in.cos_psi = c_buffer.data(), in.sin_psi = s_buffer.data();
    }
    const std::size_t with_image = std::clamp(n_image, begin, begin + m) - begin;
    sum_kernel_image(with_image, in, zs, out);
    for (auto* array : {&in.k, &in.e2kh, &in.inv_den, &in.a_omega, &in.a_omega2, &in.cos_heading,
                        &in.sin_heading, &in.cos_psi, &in.sin_psi})
      *array += with_image;
    sum_kernel_deep(m - with_image, in, zs, out);
  }
  WaterMotion motion;
  motion.velocity = {out[0], out[1], out[2]};
  motion.acceleration = {out[3], out[4], out[5]};
  return motion;
}

}  // namespace seacable::waves

// SPDX-License-Identifier: MIT
// Airy wave kinematics with depth factors in a form that neither overflows nor loses accuracy at large kh.
#include "seacable/waves/airy_waves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace seacable::waves {
namespace {
/// Depth factors below e^-30 = 9e-14 are dropped.
constexpr double max_decay_exponent = 30.0;
/// Phases kept on the stack for a one-pass evaluation: 2 x 4 KiB.
constexpr std::size_t max_cached_phases = 512;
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
    // cosh k(z+h) / sinh kh = (e^{kz} + e^{-kz} e^{-2kh}) / (1 - e^{-2kh}), and likewise for sinh with a
    // minus.
    // Where e^{-2kh} < 1e-300 (kh > 345) the deep-water factors are exact in double precision.
    const double e2kh = deep_ ? 0.0 : std::exp(-2.0 * c.k * depth_);
    e2kh_.push_back(e2kh);
    inv_den_.push_back(1.0 / (1.0 - e2kh));
  }
}

double AiryWaves::elevation(double x, double y, double t) const {
  double eta = 0.0;
  for (std::size_t j = 0; j < omega_.size(); ++j)
    eta += amplitude_[j] * std::cos(omega_[j] * t - kx_[j] * x - ky_[j] * y + phase_[j]);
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

std::pair<WaterMotion, double> AiryWaves::with_elevation(const Eigen::Vector3d& p, double t) const {
  if (omega_.size() > max_cached_phases) {
    const double eta = elevation(p.x(), p.y(), t);
    return {at_elevation(p, t, eta), eta};
  }
  // One evaluation of each phase serves the elevation and the kinematics.
  std::array<double, max_cached_phases> cos_psi, sin_psi;
  double eta = 0.0;
  for (std::size_t j = 0; j < omega_.size(); ++j) {
    const double psi = omega_[j] * t - kx_[j] * p.x() - ky_[j] * p.y() + phase_[j];
    cos_psi[j] = std::cos(psi);
    sin_psi[j] = std::sin(psi);
    eta += amplitude_[j] * cos_psi[j];
  }
  if (p.z() > eta) return {WaterMotion{}, eta};
  const double zs = std::min(stretched_z(p.z(), eta), 0.0);
  return {sum(p, t, zs, reaching(zs), cos_psi.data(), sin_psi.data()), eta};
}

WaterMotion AiryWaves::at_elevation(const Eigen::Vector3d& p, double t, double eta) const {
  if (p.z() > eta) return {};
  const double zs = std::min(stretched_z(p.z(), eta), 0.0);
  return sum(p, t, zs, reaching(zs), nullptr, nullptr);
}

WaterMotion AiryWaves::sum(const Eigen::Vector3d& p, double t, double zs, std::size_t n,
                           const double* cos_psi, const double* sin_psi) const {
  double uh_x = 0.0, uh_y = 0.0, w = 0.0, ah_x = 0.0, ah_y = 0.0, aw = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    double c, s;
    if (cos_psi) {
      c = cos_psi[j], s = sin_psi[j];
    } else {
      const double psi = omega_[j] * t - kx_[j] * p.x() - ky_[j] * p.y() + phase_[j];
      c = std::cos(psi), s = std::sin(psi);
    }
    const double e = std::exp(k_[j] * zs);
    double fc = e, fs = e;
    if (e2kh_[j] > 0.0) {
      const double back = e2kh_[j] / e;  // e^{-k z'} e^{-2kh} <= e^{-kh}
      fc = (e + back) * inv_den_[j];
      fs = (e - back) * inv_den_[j];
    }
    const double aw1 = amplitude_[j] * omega_[j];
    const double aw2 = aw1 * omega_[j];
    const double horizontal_u = aw1 * fc * c, horizontal_a = -aw2 * fc * s;
    uh_x += horizontal_u * cos_heading_[j];
    uh_y += horizontal_u * sin_heading_[j];
    ah_x += horizontal_a * cos_heading_[j];
    ah_y += horizontal_a * sin_heading_[j];
    w -= aw1 * fs * s;
    aw -= aw2 * fs * c;
  }
  WaterMotion m;
  m.velocity = {uh_x, uh_y, w};
  m.acceleration = {ah_x, ah_y, aw};
  return m;
}

}  // namespace seacable::waves

// SPDX-License-Identifier: MIT
// Linear (Airy) wave kinematics of a sum of components, finite or infinite depth, stretched to the surface.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "seacable/waves/water_kinematics.hpp"
#include "seacable/waves/wave_components.hpp"

namespace seacable::waves {

/// What the kinematics are above the mean level (linear theory defines them only up to z = 0).
enum class Stretching {
  wheeler,  ///< evaluated at z' = h (z - eta) / (h + eta) (z' = z - eta in deep water): the surface maps to 0
  vertical,  ///< linear theory below z = 0, the z = 0 values held up to the surface
};

/// Per component, with psi = omega t - k (x cos b + y sin b) + phase, C = cosh k(z'+h) / sinh kh and
/// S = sinh k(z'+h) / sinh kh (both e^(k z') in deep water):
///   eta = a cos psi,  u_h = a w C cos psi,  w = -a w S sin psi,
///   du_h/dt = -a w^2 C sin psi,  dw/dt = -a w^2 S cos psi   (local accelerations, linear theory).
/// Zero above the free surface. Components are kept sorted by k, and a point at z' skips those with
/// k |z'| > 30 (a depth factor below 1e-13): deep nodes evaluate only the long waves that reach them.
/// The sums run over contiguous arrays with sin, cos and exp written to vectorise
/// (src/waves/vector_math.hpp); they agree with the C library's to a few ulp per term (tested against the
/// direct sum). Immutable after construction, so safe to call from many threads.
class AiryWaves final : public WaterKinematics {
 public:
  explicit AiryWaves(const WaveComponents& sea, Stretching stretching = Stretching::wheeler);

  [[nodiscard]] WaterMotion at(const Eigen::Vector3d& position, double t) const override;
  [[nodiscard]] double elevation(double x, double y, double t) const override;
  /// An AiryPointTracker: each point's next evaluation is updated from its last (a few multiply-adds per
  /// component instead of a sine, a cosine and an exponential).
  [[nodiscard]] std::unique_ptr<MovingPointKinematics> track(std::size_t points) const override;
  /// The kinematics at a point under a surface of known elevation `eta` there (computed once by the
  /// caller when it needs it too, e.g. to stretch a current profile).
  [[nodiscard]] WaterMotion at_elevation(const Eigen::Vector3d& position, double t, double eta) const;
  /// The kinematics and the elevation above the point, in one pass over the components when there are at
  /// most 512 of them (the phases are kept on the stack), in two otherwise.
  [[nodiscard]] std::pair<WaterMotion, double> with_elevation(const Eigen::Vector3d& position,
                                                              double t) const;
  /// The depth coordinate at which linear theory is evaluated for a point at z under elevation eta [m].
  [[nodiscard]] double stretched_z(double z, double eta) const;
  [[nodiscard]] double depth() const { return depth_; }
  [[nodiscard]] std::size_t size() const { return omega_.size(); }

 private:
  friend class AiryPointTracker;
  /// Sums the kinematics of the first n components (sorted by k) at stretched depth zs, given cos psi and
  /// sin psi of each (or null: computed here).
  [[nodiscard]] WaterMotion sum(const Eigen::Vector3d& p, double t, double zs, std::size_t n,
                                const double* cos_psi, const double* sin_psi) const;
  [[nodiscard]] std::size_t reaching(double zs) const;
  /// Of the first n components, how many need the seabed's image term at stretched depth zs.
  [[nodiscard]] std::size_t with_image(double zs, std::size_t n) const;
  /// As reaching, searching from `hint` (the count at the point's previous depth, updated): a moving
  /// point's count changes by a component or two between calls, and the binary search's unpredictable
  /// branches cost as much as 20 components of the sum. The same count.
  [[nodiscard]] std::size_t reaching(double zs, std::size_t& hint) const;
  /// cos psi and sin psi of components [begin, begin + n) at (p.x, p.y) and t.
  void phases(const Eigen::Vector3d& p, double t, std::size_t begin, std::size_t n, double* cos_psi,
              double* sin_psi) const;

  double depth_;
  bool deep_;
  Stretching stretching_;
  // Structure of arrays, sorted by k, for a vectorisable inner loop.
  std::vector<double> omega_, k_, kx_, ky_, amplitude_, phase_, cos_heading_, sin_heading_, a_omega_,
      a_omega2_, e2kh_, inv_den_;
  // Bounds of |psi| = |w t - k . x + phase| for the vectorised argument reduction.
  double max_omega_ = 0.0, max_k_ = 0.0, max_phase_ = 0.0;
};

}  // namespace seacable::waves

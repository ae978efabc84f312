// SPDX-License-Identifier: MIT
// Crane-tip motion by FFT synthesis of the ship's six DOF.
#include "seacable/vessel/crane_tip_series.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <stdexcept>

#include "seacable/vessel/rao_response.hpp"
#include "seacable/waves/fourier_synthesis.hpp"

namespace seacable::vessel {

SampledPointMotion crane_tip_series(const waves::WaveComponents& sea, const RaoTable& rao,
                                    const ShipPlacement& placement, const Eigen::Vector3d& offset, double dt,
                                    double duration) {
  if (!(duration > 0.0) || duration > sea.repeat_period * (1.0 + 1e-12))
    throw std::invalid_argument(
        "crane-tip series: the duration must be in (0, the repeat period of the sea]");
  const auto count = static_cast<std::size_t>(std::ceil(duration / dt - 1e-9)) + 1;
  const auto harmonics = dof_harmonics(sea, rao, placement);
  std::vector<double> omega;
  omega.reserve(harmonics.size());
  for (const auto& h : harmonics)
    omega.push_back(h.omega);
  waves::FourierSynthesiser synthesiser(sea.repeat_period, dt);
  std::vector<std::complex<double>> c(harmonics.size());
  std::vector<double> series(count);
  std::vector<SixDofState> dof(count);
  const std::complex<double> i_unit(0.0, 1.0);
  for (int k = 0; k < 6; ++k) {
    for (int derivative = 0; derivative < 3; ++derivative) {
      for (std::size_t j = 0; j < harmonics.size(); ++j) {
        const std::complex<double> factor = derivative == 0   ? 1.0
                                            : derivative == 1 ? i_unit * harmonics[j].omega
                                                              : -harmonics[j].omega * harmonics[j].omega;
        c[j] = factor * harmonics[j].c[static_cast<std::size_t>(k)];
      }
      synthesiser.synthesise(omega, c, series);
      for (std::size_t n = 0; n < count; ++n) {
        auto& target = derivative == 0   ? dof[n].displacement
                       : derivative == 1 ? dof[n].velocity
                                         : dof[n].acceleration;
        target[k] = series[n];
      }
    }
  }
  std::vector<double> times(count);
  std::vector<PointState> states(count);
  for (std::size_t n = 0; n < count; ++n) {
    times[n] = static_cast<double>(n) * dt;
    states[n] = ship_point_state(placement, offset, dof[n]);
  }
  return SampledPointMotion(std::move(times), std::move(states));
}

double sample_interval(const waves::WaveComponents& sea, const RaoTable& rao, const ShipPlacement& placement,
                       const Eigen::Vector3d& offset, double tolerance) {
  // The constant of the acceleration's RMS error, 3.3176e-4 (w h)^4 relative: sqrt of the mean over the
  // interval and the phase of the squared second derivative of the remainder, computed numerically.
  constexpr double hermite_constant = 3.3176e-4;
  const auto harmonics = dof_harmonics(sea, rao, placement);
  // Sums of W = |w^2 A|^2 over the components and the axes, A the point's complex amplitude, and of W w^8:
  // the error relative to the RMS of the acceleration vector (an axis that hardly moves does not set it).
  double variance = 0.0, moment = 0.0;
  const Eigen::Vector3cd r = offset.cast<std::complex<double>>();
  for (const auto& h : harmonics) {
    const auto& c = h.c;
    const Eigen::Vector3cd translation(c[0], c[1], c[2]), rotation(c[3], c[4], c[5]);
    const double w2 = h.omega * h.omega, w8 = w2 * w2 * w2 * w2;
    const double v = (translation + rotation.cross(r)).squaredNorm() * w2 * w2;
    variance += v;
    moment += v * w8;
  }
  // error(h) = hermite_constant h^4 sqrt(moment / variance) <= tolerance
  const double longest =
      moment > 0.0 ? std::pow(tolerance / (hermite_constant * std::sqrt(moment / variance)), 0.25) : 1.0;
  // q >= 1 / longest samples a second, the FFT-friendly count, at most max_samples_per_second (itself
  // 5-smooth).
  const double needed = std::min(1.0 / longest, static_cast<double>(max_samples_per_second));
  const auto q = std::min(waves::five_smooth_at_least(static_cast<std::uint64_t>(std::ceil(needed))),
                          static_cast<std::uint64_t>(max_samples_per_second));
  return 1.0 / static_cast<double>(q);
}

}  // namespace seacable::vessel

// SPDX-License-Identifier: MIT
// Crane-tip motion by FFT synthesis of the ship's six DOF.
#include "seacable/vessel/crane_tip_series.hpp"

#include <cmath>
#include <complex>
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

}  // namespace seacable::vessel

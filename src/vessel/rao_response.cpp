// SPDX-License-Identifier: MIT
// Ship response by superposition of the RAO-weighted wave components.
#include "seacable/vessel/rao_response.hpp"

#include <cmath>

namespace seacable::vessel {

std::vector<DofHarmonic> dof_harmonics(const waves::WaveComponents& sea, const RaoTable& rao,
                                       const ShipPlacement& placement) {
  std::vector<DofHarmonic> out;
  out.reserve(sea.components.size());
  for (const auto& w : sea.components) {
    const double phase = w.phase - w.k * (placement.position.x() * std::cos(w.heading) +
                                          placement.position.y() * std::sin(w.heading));
    const std::complex<double> wave = std::polar(w.amplitude, phase);
    const Rao6 h = rao.at(w.omega, w.heading - placement.heading);
    DofHarmonic d{w.omega, {}};
    for (std::size_t k = 0; k < 6; ++k)
      d.c[k] = h[k] * wave;
    out.push_back(d);
  }
  return out;
}

SixDofState six_dof_at(const std::vector<DofHarmonic>& harmonics, double t) {
  SixDofState s;
  for (const auto& d : harmonics) {
    const std::complex<double> e = std::polar(1.0, d.omega * t);
    const double w2 = d.omega * d.omega;
    for (int k = 0; k < 6; ++k) {
      const std::complex<double> x = d.c[static_cast<std::size_t>(k)] * e;
      s.displacement[k] += x.real();
      s.velocity[k] -= d.omega * x.imag();  // Re{i w x}
      s.acceleration[k] -= w2 * x.real();   // Re{-w^2 x}
    }
  }
  return s;
}

RaoPointMotion::RaoPointMotion(const waves::WaveComponents& sea, const RaoTable& rao,
                               const ShipPlacement& placement, const Eigen::Vector3d& offset)
    : harmonics_(dof_harmonics(sea, rao, placement)), placement_(placement), offset_(offset) {}

PointState RaoPointMotion::at(double t) const {
  return ship_point_state(placement_, offset_, six_dof_at(harmonics_, t));
}

}  // namespace seacable::vessel

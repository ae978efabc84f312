// SPDX-License-Identifier: MIT
// The ship's response to a realised sea through its RAOs: complex DOF amplitudes per wave component, the
// 6-DOF motion at any time, and the motion of a point on the ship (direct evaluation).
#pragma once

#include <vector>

#include "seacable/vessel/rao_table.hpp"
#include "seacable/vessel/ship_point.hpp"
#include "seacable/waves/wave_components.hpp"

namespace seacable::vessel {

/// Per wave component, the frequency and the complex amplitude of each DOF: x_k(t) = Re{c_k e^(i w t)}, with
/// c_k = H_k(w, heading - ship heading) a e^(i (phase - k . X0)), the wave's phase at the reference point.
struct DofHarmonic {
  double omega = 0.0;
  Rao6 c{};
};

[[nodiscard]] std::vector<DofHarmonic> dof_harmonics(const waves::WaveComponents& sea, const RaoTable& rao,
                                                     const ShipPlacement& placement);

/// The 6-DOF state at time t from the harmonics (exact derivatives).
[[nodiscard]] SixDofState six_dof_at(const std::vector<DofHarmonic>& harmonics, double t);

/// A ship point moved by the ship's linear response to the sea, evaluated exactly at any t: cost
/// proportional to the number of components per call. For long runs in an irregular sea, synthesise
/// the motion once with crane_tip_series (vessel/crane_tip_series.hpp) and sample it instead.
class RaoPointMotion final : public PointMotion {
 public:
  RaoPointMotion(const waves::WaveComponents& sea, const RaoTable& rao, const ShipPlacement& placement,
                 const Eigen::Vector3d& offset);
  [[nodiscard]] PointState at(double t) const override;

 private:
  std::vector<DofHarmonic> harmonics_;
  ShipPlacement placement_;
  Eigen::Vector3d offset_;
};

}  // namespace seacable::vessel

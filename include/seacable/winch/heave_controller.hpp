// SPDX-License-Identifier: MIT
// Active heave compensation: the winch's line-speed command from payload and crane-tip heave.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "seacable/model/winch.hpp"

namespace seacable::winch {

/// What the controller measures at a step [m, m/s]: heave up from the static position.
struct HeaveMeasurement {
  double payload_heave = 0.0, payload_velocity = 0.0;
  double tip_heave = 0.0, tip_velocity = 0.0;
};

/// PID or LQR law, delay and winch lag of model::HeaveController (see there for the equations). Called
/// once per step of dt; allocates only at construction (the delay line is a ring buffer).
class HeaveController {
 public:
  HeaveController(const model::HeaveController& c, double dt);

  /// The line-speed reference at time t [m/s] (> 0 pays out), with `payout` the winch's payout since the
  /// start [m].
  [[nodiscard]] double speed_reference(const HeaveMeasurement& m, double payout);

  /// LQR gains G of u0 = -G X (X = [z, z', u] or, with a delay, [z, z', u, u0d, u0d']); empty for PID.
  [[nodiscard]] const Eigen::RowVectorXd& gains() const noexcept { return gains_; }

  /// The state-space model of the LQR design: A, B of X' = A X + B u0.
  static void design_model(const model::HeaveController& c, Eigen::MatrixXd& a, Eigen::MatrixXd& b);

 private:
  model::HeaveController c_;
  double dt_;
  Eigen::RowVectorXd gains_;
  double integral_ = 0.0;
  double pade_ = 0.0, pade_rate_ = 0.0;  ///< the design's model of the delayed command and its rate
  double previous_speed_ = 0.0;
  /// Delay line of (command, fed-forward tip speed), one entry per step.
  std::vector<double> command_, feed_;
  std::size_t head_ = 0;
  std::size_t filled_ = 0;
};

}  // namespace seacable::winch

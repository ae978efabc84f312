// SPDX-License-Identifier: MIT
// PID and LQR heave compensation laws, with the delay and the winch's first-order lag.
#include "seacable/winch/heave_controller.hpp"

#include <algorithm>
#include <cmath>

#include "seacable/winch/riccati.hpp"

namespace seacable::winch {

void HeaveController::design_model(const model::HeaveController& c, Eigen::MatrixXd& a, Eigen::MatrixXd& b) {
  // a z'' + b z' + z = z_t - u (z_t enters as the disturbance), u' = K (u0d - u); with a delay r, the
  // delayed command u0d follows u0 by Huang's second-order expansion (r^2/2) u0d'' + r u0d' + u0d = u0.
  const double k = c.bandwidth;
  const bool delayed = c.delay > 0.0;
  const Eigen::Index n = delayed ? 5 : 3;
  a = Eigen::MatrixXd::Zero(n, n);
  b = Eigen::MatrixXd::Zero(n, 1);
  a(0, 1) = 1.0;
  a(1, 0) = -1.0 / c.model_a;
  a(1, 1) = -c.model_b / c.model_a;
  a(1, 2) = -1.0 / c.model_a;
  a(2, 2) = -k;
  if (!delayed) {
    b(2, 0) = k;
    return;
  }
  const double r = c.delay;
  a(2, 3) = k;
  a(3, 4) = 1.0;
  a(4, 3) = -2.0 / (r * r);
  a(4, 4) = -2.0 / r;
  b(4, 0) = 2.0 / (r * r);
}

HeaveController::HeaveController(const model::HeaveController& c, double dt) : c_(c), dt_(dt) {
  const auto steps = static_cast<std::size_t>(std::ceil(c.delay / dt - 1e-9)) + 1;
  command_.assign(steps, 0.0);
  feed_.assign(steps, 0.0);
  if (c.law != model::ControlLaw::lqr) return;
  Eigen::MatrixXd a, b;
  design_model(c, a, b);
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(a.rows(), a.rows());
  q(0, 0) = c.q_heave;
  q(1, 1) = c.q_velocity;
  q(2, 2) = c.q_payout;
  gains_ = lqr_gain(a, b, q, Eigen::MatrixXd::Constant(1, 1, c.r));
}

double HeaveController::speed_reference(const HeaveMeasurement& m, double payout) {
  double command = 0.0;
  if (c_.law == model::ControlLaw::pid) {
    integral_ += m.payload_heave * dt_;
    command = c_.kp * m.payload_heave + c_.ki * integral_ + c_.kd * m.payload_velocity;
  } else {
    Eigen::VectorXd x(gains_.size());
    // With feed-forward, the payout state is the payout beyond what the feed-forward asks for: the
    // regulator then does not pull the winch back from following the crane tip.
    x.head(3) << m.payload_heave, m.payload_velocity, payout - c_.feed_forward * m.tip_heave;
    if (x.size() == 5) x.tail(2) << pade_, pade_rate_;
    command = -gains_.dot(x);
    // The design's model of the delayed command, advanced with the command (semi-implicit Euler).
    if (x.size() == 5) {
      const double r = c_.delay;
      pade_rate_ += dt_ * (2.0 / (r * r) * (command - pade_) - 2.0 / r * pade_rate_);
      pade_ += dt_ * pade_rate_;
    }
  }
  command += c_.feed_forward * m.tip_heave;
  // The delay line: the entry written `delay` steps ago is the one the winch acts on now.
  command_[head_] = command;
  feed_[head_] = c_.feed_forward * m.tip_velocity;
  filled_ = std::min(filled_ + 1, command_.size());
  const std::size_t oldest = filled_ < command_.size() ? 0 : (head_ + 1) % command_.size();
  const double delayed_command = filled_ < command_.size() ? 0.0 : command_[oldest];
  const double delayed_feed = filled_ < command_.size() ? 0.0 : feed_[oldest];
  head_ = (head_ + 1) % command_.size();
  double speed = c_.bandwidth * (delayed_command - payout) + delayed_feed;
  if (c_.max_acceleration) {
    const double change = *c_.max_acceleration * dt_;
    speed = std::clamp(speed, previous_speed_ - change, previous_speed_ + change);
  }
  previous_speed_ = speed;
  return speed;
}

}  // namespace seacable::winch

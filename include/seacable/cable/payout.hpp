// SPDX-License-Identifier: MIT
// Winch payout and haul-in: the line's length in time, and node insertion and merging at the winch end
// that keep segments near their nominal length without disturbing the tension.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "seacable/cable/discretisation.hpp"
#include "seacable/model/line.hpp"

namespace seacable::cable {

struct MotionState;

/// What sets the unstretched length of a line with a winch at end B: a prescribed schedule, or a drum.
class LineLength {
 public:
  virtual ~LineLength() = default;
  /// Winch speed at time t [m/s] (> 0 paying out).
  [[nodiscard]] virtual double speed(double t) const = 0;
  /// Unstretched length at time t [m].
  [[nodiscard]] virtual double length(double t) const = 0;
};

/// L(t) = L0 + integral of the winch speed, held at final_length once reached.
class PayoutSchedule final : public LineLength {
 public:
  PayoutSchedule(const model::Payout& payout, double initial_length);
  /// Winch speed at time t [m/s] (0 before the start and after the final length is reached).
  [[nodiscard]] double speed(double t) const override;
  /// Unstretched length at time t [m].
  [[nodiscard]] double length(double t) const override;

 private:
  [[nodiscard]] double free_length(double t) const;  ///< without the final-length stop
  [[nodiscard]] double raw_speed(double t) const;
  model::Payout payout_;
  double initial_;
};

/// The length of a line whose winch is integrated alongside the cable (a drum): over a step from t0 it
/// changes at the constant speed set at t0, L(t) = L0 + v (t - t0); set() starts the next step.
class SteppedLength final : public LineLength {
 public:
  explicit SteppedLength(double initial_length) : length_(initial_length) {}
  void set(double t0, double length, double speed) noexcept { t0_ = t0, length_ = length, speed_ = speed; }
  [[nodiscard]] double speed(double) const override { return speed_; }
  [[nodiscard]] double length(double t) const override { return length_ + speed_ * (t - t0_); }

 private:
  double t0_ = 0.0, length_, speed_ = 0.0;
};

/// Nodes at the winch end (end B) of line `line`: when its end segment has grown beyond 1.5 nominal
/// lengths it is split into a nominal segment and the rest, the new node on the chord where both parts
/// keep the old strain, moving with the interpolated velocity and acceleration (so tension, mass and
/// momentum are continuous); when it has shrunk below half a nominal length it is merged into the segment
/// below. `positions` and `velocities` are those of all nodes at the state's time. Returns true when the
/// node set changed (the state's columns are then resized to the new free nodes).
bool regrid_winch_end(Discretisation& d, int line, double nominal_length, const Eigen::Matrix3Xd& positions,
                      const Eigen::Matrix3Xd& velocities, MotionState& state);

}  // namespace seacable::cable

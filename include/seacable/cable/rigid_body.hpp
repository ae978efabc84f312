// SPDX-License-Identifier: MIT
// A rigid body in six degrees of freedom: its properties about the centre of gravity, its state (a unit
// quaternion, free of gimbal lock), its own loads and the Newton-Euler equations in body axes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "seacable/model/body.hpp"
#include "seacable/vessel/point_motion.hpp"
#include "seacable/waves/water_kinematics.hpp"

namespace seacable::cable {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Pose and velocity of a body: everything about its centre of gravity (CoG).
struct RigidBodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< m: CoG, global
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to global
  Vector6 velocity = Vector6::Zero();      ///< [u; omega] in body axes: m/s of the CoG, rad/s
  Vector6 acceleration = Vector6::Zero();  ///< d/dt of `velocity` in body axes (the last step's)

  [[nodiscard]] Eigen::Matrix3d rotation() const { return orientation.toRotationMatrix(); }
  /// Global position and velocity of a point at `p` (body axes, from the CoG).
  [[nodiscard]] Eigen::Vector3d point(const Eigen::Vector3d& p) const { return position + rotation() * p; }
  [[nodiscard]] Eigen::Vector3d point_velocity(const Eigen::Vector3d& p) const {
    return rotation() * (velocity.head<3>() + velocity.tail<3>().cross(p));
  }
};

/// Rotation body to global of roll, pitch, yaw [rad]: Rz(yaw) Ry(pitch) Rx(roll).
[[nodiscard]] Eigen::Quaterniond orientation_from_angles(const Eigen::Vector3d& roll_pitch_yaw);
/// Roll, pitch, yaw [rad] of an orientation (pitch in [-pi/2, pi/2]): for reports only, the state is the
/// quaternion.
[[nodiscard]] Eigen::Vector3d angles_from_orientation(const Eigen::Quaterniond& q);

/// The properties of a model::Body, moved to its CoG.
class RigidBody {
 public:
  RigidBody(const model::Body& body, double water_density, double gravity);

  [[nodiscard]] model::BodyKind kind() const noexcept { return kind_; }
  [[nodiscard]] bool is_free() const noexcept { return kind_ == model::BodyKind::free; }
  [[nodiscard]] double mass() const noexcept { return mass_; }
  [[nodiscard]] double volume() const noexcept { return volume_; }
  /// Centre of buoyancy in body axes from the CoG.
  [[nodiscard]] const Eigen::Vector3d& buoyancy_centre() const noexcept { return buoyancy_centre_; }
  /// Connection points in body axes from the CoG.
  [[nodiscard]] const std::vector<Eigen::Vector3d>& connections() const noexcept { return connections_; }
  [[nodiscard]] const RigidBodyState& initial_state() const noexcept { return initial_; }
  /// The centre of buoyancy is below the mean water level: added mass, buoyancy and drag act.
  [[nodiscard]] bool submerged(const RigidBodyState& s) const { return s.point(buoyancy_centre_).z() <= 0.0; }
  /// Rigid-body mass matrix about the CoG, with the added mass when submerged.
  [[nodiscard]] const Matrix6& mass_matrix(bool submerged) const noexcept { return submerged ? wet_ : dry_; }

  /// Pose of a non-free body at time t (the excitation scale e ramps a prescribed motion in).
  [[nodiscard]] RigidBodyState prescribed_state(double t, double e, double de) const;

  /// The body's own generalised load in body axes [N; N m]: weight, buoyancy, fluid inertia of the water's
  /// acceleration, linear and quadratic damping and drag on the velocity through the water (`water` at the
  /// CoG). Not the line forces, not the gyroscopic terms.
  [[nodiscard]] Vector6 own_load(const RigidBodyState& s, const waves::WaterMotion& water) const;

  /// Newton-Euler in body axes about the CoG, M nu' + C(nu) nu = tau (Fossen 2011, Handbook of Marine Craft
  /// Hydrodynamics, eqs. 3.3 and 6.43: the Coriolis-centripetal matrix of a symmetric M, which also covers
  /// the added mass's Munk moments): nu' for the total load `tau`.
  [[nodiscard]] Vector6 acceleration(const RigidBodyState& s, const Vector6& tau) const;

  /// The Coriolis-centripetal load C(nu) nu of acceleration() [N; N m].
  [[nodiscard]] Vector6 coriolis(const RigidBodyState& s) const;
  /// d(C(nu) nu)/d nu: the gyroscopic terms' share of an implicit scheme's Jacobian [kg, kg m, kg m^2 / s].
  [[nodiscard]] Matrix6 coriolis_tangent(const RigidBodyState& s) const;
  /// -d(own_load)/d nu, diagonal: the linear and quadratic damping and drag on the velocity through the
  /// water `water` (zero out of the water); `quadratic` false leaves the quadratic part out.
  [[nodiscard]] Vector6 damping_tangent(const RigidBodyState& s, const waves::WaterMotion& water,
                                        bool quadratic = true) const;

  /// Kinetic energy 1/2 nu^T M nu [J].
  [[nodiscard]] double kinetic_energy(const RigidBodyState& s) const;

 private:
  model::BodyKind kind_;
  double mass_, volume_, rho_, g_;
  Eigen::Vector3d buoyancy_centre_;  ///< body axes from the CoG
  Matrix6 dry_, wet_, dry_inverse_, wet_inverse_;
  Vector6 linear_, quadratic_;  ///< quadratic includes the drag 0.5 rho Cd A of the translations
  std::vector<Eigen::Vector3d> connections_;
  RigidBodyState initial_;
  std::shared_ptr<const vessel::PointMotion> motion_;  ///< of the CoG, for prescribed bodies
};

/// Symplectic Euler on a body: nu += dt nu'; x += dt R u; q <- q exp(dt omega / 2) (the exact rotation of
/// the new body-axis angular velocity over the step, then renormalised).
void advance_body(RigidBodyState& s, const Vector6& acceleration, double dt);

/// The pose `s` moved by an increment in its body axes: the CoG by R dq.head, then turned by the rotation
/// vector dq.tail (q <- q exp(dq.tail / 2)); velocities untouched.
[[nodiscard]] RigidBodyState moved_in_body_axes(const RigidBodyState& s, const Vector6& dq);

}  // namespace seacable::cable

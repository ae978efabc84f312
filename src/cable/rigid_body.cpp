// SPDX-License-Identifier: MIT
// Rigid-body properties about the CoG, loads and Newton-Euler equations.
#include "seacable/cable/rigid_body.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace seacable::cable {
namespace {

/// A symmetric matrix from its diagonal (n values) or all of it (n x n, row by row); zero when empty.
template <int N>
Eigen::Matrix<double, N, N> body_matrix(const std::vector<double>& v) {
  Eigen::Matrix<double, N, N> m = Eigen::Matrix<double, N, N>::Zero();
  if (v.size() == static_cast<std::size_t>(N)) {
    for (int k = 0; k < N; ++k)
      m(k, k) = v[static_cast<std::size_t>(k)];
  } else if (v.size() == static_cast<std::size_t>(N * N)) {
    m = Eigen::Map<const Eigen::Matrix<double, N, N, Eigen::RowMajor>>(v.data());
  }
  return m;
}

Vector6 body_vector(const std::vector<double>& v) {
  Vector6 out = Vector6::Zero();
  if (v.size() == 6)
    for (int k = 0; k < 6; ++k)
      out[k] = v[static_cast<std::size_t>(k)];
  return out;
}

}  // namespace

Eigen::Quaterniond orientation_from_angles(const Eigen::Vector3d& a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()));
}

Eigen::Vector3d angles_from_orientation(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  // R = Rz(psi) Ry(theta) Rx(phi): r20 = -sin(theta), r21 = cos(theta) sin(phi), r10 = sin(psi) cos(theta).
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

RigidBody::RigidBody(const model::Body& body, double water_density, double gravity)
    : kind_(body.kind), mass_(body.mass), volume_(body.volume), rho_(water_density), g_(gravity) {
  const Eigen::Vector3d& cog = body.centre_of_gravity;
  buoyancy_centre_ = body.centre_of_buoyancy.value_or(cog) - cog;
  for (const auto& c : body.connections)
    connections_.push_back(c.position - cog);
  dry_.setZero();
  dry_.topLeftCorner<3, 3>() = mass_ * Eigen::Matrix3d::Identity();
  dry_.bottomRightCorner<3, 3>() = body_matrix<3>(body.inertia);
  wet_ = dry_ + body_matrix<6>(body.added_mass);
  // A fixed or prescribed body has no mass to invert; its matrices stay unused.
  if (is_free()) {
    dry_inverse_ = dry_.inverse();
    wet_inverse_ = wet_.inverse();
  }
  linear_ = body_vector(body.linear_damping);
  quadratic_ = body_vector(body.quadratic_damping);
  quadratic_.head<3>() += 0.5 * water_density * body.cd.cwiseProduct(body.drag_area);
  initial_.orientation = orientation_from_angles(body.orientation);
  initial_.position = body.position + initial_.rotation() * cog;
  if (body.kind == model::BodyKind::prescribed && body.motion)
    motion_ = std::make_shared<vessel::RegularPointMotion>(initial_.position, *body.motion);
}

RigidBodyState RigidBody::prescribed_state(double t, double e, double de) const {
  RigidBodyState s = initial_;
  if (motion_ == nullptr) return s;
  // Ramped as the prescribed points are (CableSystem::place_nodes): r0 + e (r - r0).
  const vessel::PointState p = motion_->at(t);
  s.position = initial_.position + e * (p.position - initial_.position);
  s.velocity.head<3>() = s.rotation().transpose() * (e * p.velocity + de * (p.position - initial_.position));
  return s;
}

Vector6 RigidBody::own_load(const RigidBodyState& s, const waves::WaterMotion& water) const {
  const Eigen::Matrix3d rt = s.rotation().transpose();
  Vector6 tau = Vector6::Zero();
  tau.head<3>() = rt * Eigen::Vector3d(0.0, 0.0, -mass_ * g_);
  if (!submerged(s)) return tau;
  const Eigen::Vector3d buoyancy = rt * Eigen::Vector3d(0.0, 0.0, rho_ * volume_ * g_);
  tau.head<3>() += buoyancy;
  tau.tail<3>() += buoyancy_centre_.cross(buoyancy);
  // The water's acceleration: Froude-Krylov at the centre of buoyancy, and the added mass's share.
  const Eigen::Vector3d a = rt * water.acceleration;
  const Eigen::Vector3d froude_krylov = rho_ * volume_ * a;
  tau.head<3>() += froude_krylov + (wet_ - dry_).topLeftCorner<3, 3>() * a;
  tau.tail<3>() += buoyancy_centre_.cross(froude_krylov) + (wet_ - dry_).bottomLeftCorner<3, 3>() * a;
  Vector6 relative = s.velocity;
  relative.head<3>() -= rt * water.velocity;
  tau -= linear_.cwiseProduct(relative) + quadratic_.cwiseProduct(relative.cwiseAbs().cwiseProduct(relative));
  return tau;
}

Vector6 RigidBody::coriolis(const RigidBodyState& s) const {
  const Vector6 p = mass_matrix(submerged(s)) * s.velocity;  // generalised momentum in body axes
  const Eigen::Vector3d u = s.velocity.head<3>(), w = s.velocity.tail<3>();
  Vector6 c;
  c.head<3>() = w.cross(p.head<3>());
  c.tail<3>() = u.cross(p.head<3>()) + w.cross(p.tail<3>());
  return c;
}

Matrix6 RigidBody::coriolis_tangent(const RigidBodyState& s) const {
  // c = [w x p1; u x p1 + w x p2], p = M nu: each cross product differentiated in both of its factors.
  const Matrix6& m = mass_matrix(submerged(s));
  const Vector6 p = m * s.velocity;
  const auto skew = [](const Eigen::Vector3d& v) {
    Eigen::Matrix3d k;
    k << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return k;
  };
  const Eigen::Matrix3d su = skew(s.velocity.head<3>()), sw = skew(s.velocity.tail<3>());
  const Eigen::Matrix3d sp1 = skew(p.head<3>()), sp2 = skew(p.tail<3>());
  Matrix6 j;
  j.topRows<3>() = sw * m.topRows<3>();
  j.block<3, 3>(0, 3) -= sp1;  // d(w x p1)/dw = -S(p1)
  j.bottomRows<3>() = su * m.topRows<3>() + sw * m.bottomRows<3>();
  j.block<3, 3>(3, 0) -= sp1;  // d(u x p1)/du = -S(p1)
  j.block<3, 3>(3, 3) -= sp2;  // d(w x p2)/dw = -S(p2)
  return j;
}

Vector6 RigidBody::damping_tangent(const RigidBodyState& s, const waves::WaterMotion& water,
                                   bool quadratic) const {
  if (!submerged(s)) return Vector6::Zero();
  Vector6 relative = s.velocity;
  relative.head<3>() -= s.rotation().transpose() * water.velocity;
  Vector6 d = linear_;
  if (quadratic) d += 2.0 * quadratic_.cwiseProduct(relative.cwiseAbs());
  return d;
}

Vector6 RigidBody::acceleration(const RigidBodyState& s, const Vector6& tau) const {
  return (submerged(s) ? wet_inverse_ : dry_inverse_) * (tau - coriolis(s));
}

double RigidBody::kinetic_energy(const RigidBodyState& s) const {
  return 0.5 * s.velocity.dot(mass_matrix(submerged(s)) * s.velocity);
}

void advance_body(RigidBodyState& s, const Vector6& acceleration, double dt) {
  s.acceleration = acceleration;
  s.velocity += dt * acceleration;
  s.position += dt * (s.rotation() * s.velocity.head<3>());
  const Eigen::Vector3d turn = dt * s.velocity.tail<3>();
  const double angle = turn.norm();
  if (angle > 0.0) s.orientation = s.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle));
  s.orientation.normalize();
}

RigidBodyState moved_in_body_axes(const RigidBodyState& s, const Vector6& dq) {
  RigidBodyState out = s;
  out.position += s.rotation() * dq.head<3>();
  const Eigen::Vector3d turn = dq.tail<3>();
  if (const double angle = turn.norm(); angle > 0.0)
    out.orientation = s.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle));
  out.orientation.normalize();
  return out;
}

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// The implicit scheme: generalised-alpha with Newton iterations.
#include <Eigen/LU>
#include <cmath>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {
namespace {

/// d(connection point)/d(body-axis pose increment) at pose R: [R, -R S(p)] (3 x 6).
Eigen::Matrix<double, 3, 6> connection_jacobian(const Eigen::Matrix3d& r, const Eigen::Vector3d& p) {
  Eigen::Matrix3d skew;
  skew << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
  Eigen::Matrix<double, 3, 6> g;
  g.leftCols<3>() = r;
  g.rightCols<3>() = -r * skew;
  return g;
}

}  // namespace

GeneralisedAlpha::GeneralisedAlpha(const CableSystem& system, double rho_infinity, double tolerance,
                                   int max_iterations)
    : alpha_m_((2.0 * rho_infinity - 1.0) / (rho_infinity + 1.0)),
      alpha_f_(rho_infinity / (rho_infinity + 1.0)),
      gamma_(0.5 - alpha_m_ + alpha_f_),
      beta_(0.25 * (1.0 - alpha_m_ + alpha_f_) * (1.0 - alpha_m_ + alpha_f_)),
      tolerance_(tolerance),
      max_iterations_(max_iterations),
      solver_(system.free_count(), system.edges()) {
  jacobian_.resize(system.free_count(), system.edges());
  const int n = system.free_count();
  for (auto* m : {&a_next_, &x_next_, &v_next_, &x_mid_, &v_mid_, &residual_})
    m->resize(3, n);
  const std::size_t bodies = system.bodies().size();
  body_acceleration_.assign(bodies, Vector6::Zero());
  body_increment_.assign(bodies, Vector6::Zero());
  body_correction_.assign(bodies, Vector6::Zero());
  body_mid_.resize(bodies);
  border_solutions_.assign(6 * bodies, Eigen::Matrix3Xd::Zero(3, n));
  border_columns_ = border_solutions_;
  schur_.resize(static_cast<Eigen::Index>(6 * bodies), static_cast<Eigen::Index>(6 * bodies));
  schur_rhs_.resize(static_cast<Eigen::Index>(6 * bodies));
}

void GeneralisedAlpha::solve_with_bodies(const CableSystem& system, const Loads& loads, const MotionState& s,
                                         double ck, double cc) {
  // [A B; B^T C] [da; dnu'] = [r; r_b]: A the node blocks (factorised), B the connection segments'
  // border, C the bodies' blocks. dnu' = (C - B^T A^-1 B)^-1 (r_b - B^T A^-1 r), da = A^-1 (r - B dnu').
  const auto& bodies = system.bodies();
  schur_.setZero();
  for (auto& y : border_solutions_)
    y.setZero();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const auto k = static_cast<Eigen::Index>(6 * b);
    if (!bodies[b].is_free()) {  // no unknowns: an identity block keeps the complement nonsingular
      schur_.block<6, 6>(k, k).setIdentity();
      schur_rhs_.segment<6>(k).setZero();
      continue;
    }
    const RigidBodyState& mid = body_mid_[b];
    const Matrix6& m = bodies[b].mass_matrix(bodies[b].submerged(mid));
    schur_.block<6, 6>(k, k) = (1.0 - alpha_m_) * m;
    schur_rhs_.segment<6>(k) =
        loads.body_load[b] - bodies[b].coriolis(mid) -
        m * ((1.0 - alpha_m_) * body_acceleration_[b] + alpha_m_ * s.bodies[b].acceleration);
  }
  const auto border = [&](const Loads::BodySegment& seg, Eigen::Matrix<double, 3, 6>& g, Matrix3& kc) {
    const RigidBodyState& mid = body_mid_[static_cast<std::size_t>(seg.body)];
    g = connection_jacobian(
        mid.rotation(),
        bodies[static_cast<std::size_t>(seg.body)].connections()[static_cast<std::size_t>(seg.connection)]);
    kc = ck * seg.stiffness + cc * seg.damping;
  };
  Eigen::Matrix<double, 3, 6> g;
  Matrix3 kc;
  for (const auto& seg : loads.body_segments) {
    if (!bodies[static_cast<std::size_t>(seg.body)].is_free()) continue;
    border(seg, g, kc);
    const auto k = static_cast<Eigen::Index>(6 * seg.body);
    schur_.block<6, 6>(k, k) += g.transpose() * kc * g;
    if (seg.free_node < 0) continue;
    // The node's force falls as the connection moves towards it: its row of B is -kc g.
    for (int j = 0; j < 6; ++j)
      border_solutions_[static_cast<std::size_t>(6 * seg.body + j)].col(seg.free_node) -= kc * g.col(j);
  }
  // B^T A^-1 r and B^T A^-1 B, from the border's columns before they are solved for.
  for (const auto& seg : loads.body_segments) {
    if (seg.free_node < 0 || !bodies[static_cast<std::size_t>(seg.body)].is_free()) continue;
    border(seg, g, kc);
    const auto k = static_cast<Eigen::Index>(6 * seg.body);
    schur_rhs_.segment<6>(k) += g.transpose() * kc * residual_.col(seg.free_node);  // -B^T (A^-1 r) below
  }
  // residual_ holds A^-1 r (solved by the caller); rhs so far is r_b + g^T kc (A^-1 r) = r_b - B^T A^-1 r.
  std::vector<Eigen::Matrix3Xd>& y = border_solutions_;
  std::vector<Eigen::Matrix3Xd>& b_columns = border_columns_;  // B itself, kept for B^T Y
  for (std::size_t j = 0; j < y.size(); ++j) {
    b_columns[j] = y[j];  // same sizes: no allocation
    solver_.solve(y[j]);  // A^-1 B
  }
  for (std::size_t i = 0; i < y.size(); ++i)
    for (std::size_t j = 0; j < y.size(); ++j)
      schur_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) -=
          (b_columns[i].cwiseProduct(y[j])).sum();
  const Eigen::VectorXd correction = schur_.partialPivLu().solve(schur_rhs_);
  for (std::size_t j = 0; j < y.size(); ++j)
    residual_ -= correction[static_cast<Eigen::Index>(j)] * y[j];
  for (std::size_t b = 0; b < bodies.size(); ++b)
    body_correction_[b] = bodies[b].is_free()
                              ? Vector6(correction.segment<6>(static_cast<Eigen::Index>(6 * b)))
                              : Vector6::Zero();
}

void GeneralisedAlpha::step(CableSystem& system, MotionState& s, double dt, Loads& loads) {
  const int n = system.free_count();
  const double t_mid = s.t + (1.0 - alpha_f_) * dt;
  const bool with_bodies = system.has_free_bodies();
  const auto& bodies = system.bodies();
  a_next_ = s.a;  // predictor: constant acceleration
  for (std::size_t b = 0; b < bodies.size(); ++b)
    body_acceleration_[b] = s.bodies.empty() ? Vector6::Zero() : s.bodies[b].acceleration;
  double correction = 0.0;
  for (int it = 1; it <= max_iterations_; ++it) {
    x_next_ = s.x + dt * s.v + dt * dt * ((0.5 - beta_) * s.a + beta_ * a_next_);
    v_next_ = s.v + dt * ((1.0 - gamma_) * s.a + gamma_ * a_next_);
    x_mid_ = (1.0 - alpha_f_) * x_next_ + alpha_f_ * s.x;
    v_mid_ = (1.0 - alpha_f_) * v_next_ + alpha_f_ * s.v;
    if (with_bodies) {
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (!bodies[b].is_free()) continue;
        const RigidBodyState& start = s.bodies[b];
        body_increment_[b] = dt * start.velocity +
                             dt * dt * ((0.5 - beta_) * start.acceleration + beta_ * body_acceleration_[b]);
        const Vector6 v_next =
            start.velocity + dt * ((1.0 - gamma_) * start.acceleration + gamma_ * body_acceleration_[b]);
        body_mid_[b] = moved_in_body_axes(start, (1.0 - alpha_f_) * body_increment_[b]);
        body_mid_[b].velocity = (1.0 - alpha_f_) * v_next + alpha_f_ * start.velocity;
      }
      system.set_bodies(body_mid_);
    }
    system.evaluate(t_mid, x_mid_, v_mid_, true, loads);
    // Residual of (1 - am) M a_{n+1} + am M a_n = F(t_mid, x_mid, v_mid), and its Jacobian in a_{n+1}.
    const double ck = (1.0 - alpha_f_) * beta_ * dt * dt, cc = (1.0 - alpha_f_) * gamma_ * dt;
    for (int f = 0; f < n; ++f) {
      const auto& m = loads.mass[static_cast<std::size_t>(f)];
      residual_.col(f) = loads.force.col(f) - m * ((1.0 - alpha_m_) * a_next_.col(f) + alpha_m_ * s.a.col(f));
      jacobian_.diagonal[static_cast<std::size_t>(f)] =
          (1.0 - alpha_m_) * m + cc * loads.damping.diagonal[static_cast<std::size_t>(f)] +
          ck * loads.stiffness.diagonal[static_cast<std::size_t>(f)];
    }
    for (std::size_t e = 0; e < jacobian_.coupling.size(); ++e)
      jacobian_.coupling[e] = cc * loads.damping.coupling[e] + ck * loads.stiffness.coupling[e];
    // The Newton matrix need not be positive definite (a compressed beam's geometric stiffness can outweigh
    // its mass term), only nonsingular; a singular one fails the step, which the run loop then splits.
    if (solver_.factorize(jacobian_).singular)
      throw DivergenceError("implicit step: singular Newton matrix", s.t, correction);
    solver_.solve(residual_);  // residual_ now holds the correction of a_{n+1}
    double body_step = 0.0;
    if (with_bodies) {
      solve_with_bodies(system, loads, s, ck, cc);
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        body_acceleration_[b] += body_correction_[b];
        body_step = std::max(body_step, body_correction_[b].cwiseAbs().maxCoeff());
      }
    }
    a_next_ += residual_;
    // Converged when the position correction it implies is below tolerance (metres; radians for bodies).
    correction = beta_ * dt * dt * std::max(residual_.cwiseAbs().maxCoeff(), body_step);
    if (!std::isfinite(correction)) break;
    if (correction < tolerance_) {
      last_iterations_ = it;
      s.x = s.x + dt * s.v + dt * dt * ((0.5 - beta_) * s.a + beta_ * a_next_);
      s.v = s.v + dt * ((1.0 - gamma_) * s.a + gamma_ * a_next_);
      s.a = a_next_;
      for (std::size_t b = 0; with_bodies && b < bodies.size(); ++b) {
        if (!bodies[b].is_free()) continue;
        RigidBodyState& body = s.bodies[b];
        const Vector6 increment =
            dt * body.velocity +
            dt * dt * ((0.5 - beta_) * body.acceleration + beta_ * body_acceleration_[b]);
        const Vector6 velocity =
            body.velocity + dt * ((1.0 - gamma_) * body.acceleration + gamma_ * body_acceleration_[b]);
        body = moved_in_body_axes(body, increment);
        body.velocity = velocity;
        body.acceleration = body_acceleration_[b];
      }
      s.t += dt;
      if (with_bodies) system.set_bodies(s.bodies);
      system.tensions(s.t, s.x, s.v, loads.tension);  // report the end of the step, not its alpha point
      return;
    }
  }
  throw DivergenceError("implicit step did not converge", s.t, correction);
}

}  // namespace seacable::cable

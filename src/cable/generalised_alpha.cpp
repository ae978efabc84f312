// SPDX-License-Identifier: MIT
// The implicit scheme: generalised-alpha with Newton iterations.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>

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

/// The free nodes next to a free body's connections: where the bodies' unknowns border the node blocks.
std::vector<int> border_nodes(const CableSystem& system) {
  std::vector<int> out;
  const Discretisation& d = system.discretisation();
  const auto& bodies = system.bodies();
  for (const Segment& seg : d.segments)
    for (const auto& [end, other] : {std::pair{seg.a, seg.b}, std::pair{seg.b, seg.a}}) {
      const Node& e = d.nodes[static_cast<std::size_t>(end)];
      const int f = d.nodes[static_cast<std::size_t>(other)].free_index;
      if (e.kind == NodeKind::body && bodies[static_cast<std::size_t>(e.body)].is_free() && f >= 0 &&
          std::find(out.begin(), out.end(), f) == out.end())
        out.push_back(f);
    }
  return out;
}

/// A lone border node, eliminated last by the chain's factorisation (BlockSolver::eliminates_last), or -1.
int lone_border_node(const CableSystem& system) {
  const auto nodes = border_nodes(system);
  return nodes.size() == 1 ? nodes.front() : -1;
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
      solver_(system.free_count(), system.edges(), lone_border_node(system)) {
  jacobian_.resize(system.free_count(), system.edges());
  const int n = system.free_count();
  for (auto* m : {&a_next_, &x_next_, &v_next_, &x_mid_, &v_mid_, &residual_})
    m->resize(3, n);
  const auto& bodies = system.bodies();
  body_acceleration_.assign(bodies.size(), Vector6::Zero());
  body_increment_.assign(bodies.size(), Vector6::Zero());
  body_correction_.assign(bodies.size(), Vector6::Zero());
  body_mid_.resize(bodies.size());
  rotations_.assign(bodies.size(), Eigen::Matrix3d::Identity());
  if (!system.has_free_bodies()) return;
  border_nodes_ = border_nodes(system);
  // B = E W: either E the unit vectors at those nodes (3 columns each) and W their 3 x 6 blocks of
  // -kc G, or E = B itself and W = I (6 columns per body); fewer columns, fewer solves with the chain's
  // factors. A body on one line takes 3, seed 004's platform on four 6.
  const auto dofs = static_cast<Eigen::Index>(6 * bodies.size());
  node_border_ = 3 * border_nodes_.size() < 6 * bodies.size();
  // One border node, eliminated last: E^T A^-1 E is its inverse pivot and A^-1 E is never formed.
  last_border_ = node_border_ && border_nodes_.size() == 1 && solver_.eliminates_last(border_nodes_[0]);
  const Eigen::Index columns = node_border_ ? static_cast<Eigen::Index>(3 * border_nodes_.size()) : dofs;
  border_basis_.assign(static_cast<std::size_t>(columns), Eigen::Matrix3Xd::Zero(3, n));
  border_solutions_ = border_basis_;
  if (last_border_) border_basis_.clear(), border_solutions_.clear();
  if (node_border_ && !last_border_)
    for (std::size_t k = 0; k < border_nodes_.size(); ++k)
      for (int c = 0; c < 3; ++c)
        border_basis_[3 * k + static_cast<std::size_t>(c)](c, border_nodes_[k]) = 1.0;
  border_weights_ = Eigen::MatrixXd::Identity(columns, dofs);
  basis_products_.resize(columns, columns);
  basis_residual_.resize(columns);
  weighted_products_.resize(columns, dofs);
  border_step_.resize(columns);
  schur_.resize(dofs, dofs);
  schur_rhs_.resize(dofs);
  schur_correction_.resize(dofs);
  schur_lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(dofs);
}

void GeneralisedAlpha::solve_with_bodies(const CableSystem& system, const Loads& loads, const MotionState& s,
                                         double ck, double cc) {
  // [A B; B^T C] [da; dnu'] = [r; r_b]: A the node blocks (factorised), B the connection segments'
  // border, C the bodies' blocks. With B = E W (see the constructor),
  //   dnu' = (C - W^T (E^T A^-1 E) W)^-1 (r_b - W^T E^T A^-1 r),   da = A^-1 r - (A^-1 E) W dnu'.
  const auto& bodies = system.bodies();
  schur_.setZero();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const auto k = static_cast<Eigen::Index>(6 * b);
    if (!bodies[b].is_free()) {  // no unknowns: an identity block keeps the complement nonsingular
      schur_.block<6, 6>(k, k).setIdentity();
      schur_rhs_.segment<6>(k).setZero();
      continue;
    }
    const RigidBodyState& mid = body_mid_[b];
    const Matrix6& m = bodies[b].mass_matrix(bodies[b].submerged(mid));
    // The mass, and the velocity's share through nu_mid = ... + (1 - alpha_f) gamma dt nu': damping,
    // drag and the gyroscopic terms (without them Newton still converges, in more iterations).
    schur_.block<6, 6>(k, k) = (1.0 - alpha_m_) * m + cc * bodies[b].coriolis_tangent(mid);
    schur_.block<6, 6>(k, k).diagonal() += cc * loads.body_damping[b];
    schur_rhs_.segment<6>(k) =
        loads.body_load[b] - bodies[b].coriolis(mid) -
        m * ((1.0 - alpha_m_) * body_acceleration_[b] + alpha_m_ * s.bodies[b].acceleration);
  }
  if (node_border_) {
    border_weights_.setZero();
  } else {
    for (auto& e : border_basis_)
      e.setZero();
  }
  for (std::size_t b = 0; b < bodies.size(); ++b)
    rotations_[b] = body_mid_[b].rotation();  // once per body, not per segment
  for (const auto& seg : loads.body_segments) {
    const auto body = static_cast<std::size_t>(seg.body);
    if (!bodies[body].is_free()) continue;
    const Eigen::Matrix<double, 3, 6> g = connection_jacobian(
        rotations_[body], bodies[body].connections()[static_cast<std::size_t>(seg.connection)]);
    const Matrix3 kc = ck * seg.stiffness + cc * seg.damping;
    const Eigen::Matrix<double, 3, 6> kcg = kc * g;
    const auto k = static_cast<Eigen::Index>(6 * body);
    schur_.block<6, 6>(k, k).noalias() += g.transpose() * kcg;
    if (seg.free_node < 0) continue;
    // The node's force falls as the connection moves towards it: its rows of B are -kc G.
    if (node_border_) {
      const auto at =
          std::find(border_nodes_.begin(), border_nodes_.end(), seg.free_node) - border_nodes_.begin();
      border_weights_.block<3, 6>(3 * at, k) -= kcg;
    } else {
      for (int j = 0; j < 6; ++j)
        border_basis_[6 * body + static_cast<std::size_t>(j)].col(seg.free_node) -= kcg.col(j);
    }
  }
  if (last_border_) {
    // L^-1 E = E: E^T A^-1 E = D_last^-1, E^T A^-1 r = D_last^-1 (L^-1 r)_last, and
    // da = L^-T D^-1 (L^-1 r - E W dnu').
    const int node = border_nodes_.front();
    solver_.forward(residual_);
    const Matrix3& inverse = solver_.last_inverse_pivot();
    basis_products_ = inverse;
    basis_residual_ = inverse * residual_.col(node);
    solve_schur(bodies);
    residual_.col(node) -= border_step_;
    solver_.backward(residual_);
    return;
  }
  // Y = A^-1 E, E^T Y and E^T (A^-1 r).
  solver_.solve(residual_);
  const auto columns = static_cast<Eigen::Index>(border_basis_.size());
  for (Eigen::Index i = 0; i < columns; ++i) {
    auto& y = border_solutions_[static_cast<std::size_t>(i)];
    y = border_basis_[static_cast<std::size_t>(i)];  // same sizes: no allocation
    if (node_border_ || bodies[static_cast<std::size_t>(i / 6)].is_free()) solver_.solve(y);
  }
  for (Eigen::Index i = 0; i < columns; ++i) {
    const auto& e = border_basis_[static_cast<std::size_t>(i)];
    if (node_border_) {  // a unit vector: its products are a read
      const int node = border_nodes_[static_cast<std::size_t>(i / 3)];
      const int c = static_cast<int>(i % 3);
      basis_residual_[i] = residual_(c, node);
      for (Eigen::Index j = 0; j < columns; ++j)
        basis_products_(i, j) = border_solutions_[static_cast<std::size_t>(j)](c, node);
    } else {
      basis_residual_[i] = e.cwiseProduct(residual_).sum();
      for (Eigen::Index j = 0; j < columns; ++j)
        basis_products_(i, j) = e.cwiseProduct(border_solutions_[static_cast<std::size_t>(j)]).sum();
    }
  }
  solve_schur(bodies);
  for (Eigen::Index j = 0; j < columns; ++j)
    residual_ -= border_step_[j] * border_solutions_[static_cast<std::size_t>(j)];
}

void GeneralisedAlpha::solve_schur(const std::vector<RigidBody>& bodies) {
  weighted_products_.noalias() = basis_products_ * border_weights_;
  schur_.noalias() -= border_weights_.transpose() * weighted_products_;
  schur_rhs_.noalias() -= border_weights_.transpose() * basis_residual_;
  schur_lu_.compute(schur_);
  schur_correction_ = schur_lu_.solve(schur_rhs_);
  border_step_.noalias() = border_weights_ * schur_correction_;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    body_correction_[b] = bodies[b].is_free()
                              ? Vector6(schur_correction_.segment<6>(static_cast<Eigen::Index>(6 * b)))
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
    ++evaluations_;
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
    double body_step = 0.0;
    if (!with_bodies) {
      solver_.solve(residual_);  // residual_ now holds the correction of a_{n+1}
    } else {
      solve_with_bodies(system, loads, s, ck, cc);  // and so with the bodies eliminated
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

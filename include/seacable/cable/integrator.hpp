// SPDX-License-Identifier: MIT
// Time integrators of the second-order system M a = F(t, x, v): each knows the state and the CableSystem
// interface, never lines, bodies or waves.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "seacable/cable/cable_system.hpp"

namespace seacable::cable {

/// The state of the free nodes at time t.
struct MotionState {
  double t = 0.0;
  Eigen::Matrix3Xd x, v, a;              ///< m, m/s, m/s^2; a column per free node
  std::vector<RigidBodyState> bodies{};  ///< one per body of the discretisation (only free ones evolve)
};

/// A step that could not be completed (Newton did not converge, the state is no longer finite); carries
/// the time and the size of the last correction, so that a run records why it stopped.
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(const std::string& what, double time, double residual)
      : std::runtime_error(what), time_(time), residual_(residual) {}
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] double residual() const noexcept { return residual_; }

 private:
  double time_, residual_;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Advances `state` by dt. The Loads of the end of the step (tensions) are left in `loads`.
  virtual void step(CableSystem& system, MotionState& state, double dt, Loads& loads) = 0;
  [[nodiscard]] virtual const char* name() const noexcept = 0;
  /// Force evaluations of the steps taken so far (an implicit step's Newton iterations): the cost model of
  /// a run, for the benches.
  [[nodiscard]] std::int64_t evaluations() const noexcept { return evaluations_; }

 protected:
  std::int64_t evaluations_ = 0;
};

/// Semi-implicit (symplectic) Euler: v += dt M^-1 F(x, v); x += dt v, the damping at the old velocity; free
/// rigid bodies alike from the same evaluation (advance_body: Newton-Euler, then the pose). One
/// force evaluation per step, stable below 2 (sqrt(1 + zeta^2) - zeta) / omega_max with zeta the damping
/// ratio at the chain's highest frequency omega_max (2 / omega_max undamped); energy bounded (no drift)
/// in conservative systems.
class SymplecticEuler final : public Integrator {
 public:
  void step(CableSystem& system, MotionState& state, double dt, Loads& loads) override;
  [[nodiscard]] const char* name() const noexcept override { return "explicit"; }
};

/// Generalised-alpha (Chung & Hulbert 1993, J. Appl. Mech. 60:371) with Newton iterations on the
/// end-of-step acceleration; second order, unconditionally stable for linear systems, with numerical
/// dissipation of high frequencies set by the spectral radius at infinity rho_inf in [0, 1] (1: none, the
/// trapezoidal rule). Each iteration solves the block system in O(N) on a chain. A free rigid body's 6 x 6
/// block is bordered onto the node blocks of its connection segments and eliminated by a Schur complement
/// (6 extra solves per body with the chain's factors), so that a line stays O(N); its pose follows the
/// Newmark increment in body axes (a Lie-group update, Bruls & Cardona 2010, J. Comput. Nonlinear Dyn.
/// 5:031002), its Jacobian keeps the mass and the connection segments' stiffness and damping.
class GeneralisedAlpha final : public Integrator {
 public:
  explicit GeneralisedAlpha(const CableSystem& system, double rho_infinity = 0.8, double tolerance = 1e-9,
                            int max_iterations = 25);
  void step(CableSystem& system, MotionState& state, double dt, Loads& loads) override;
  [[nodiscard]] const char* name() const noexcept override { return "implicit"; }
  [[nodiscard]] int last_iterations() const noexcept { return last_iterations_; }

 private:
  /// A Newton iteration's solve with the body unknowns: the Schur complement of the node blocks. Overwrites
  /// residual_ (the nodes' residual) with the nodes' correction, and sets body_correction_.
  void solve_with_bodies(const CableSystem& system, const Loads& loads, const MotionState& s, double ck,
                         double cc);
  /// The complement's dense solve, from schur_, schur_rhs_ (the bodies' blocks), basis_products_ and
  /// basis_residual_: body_correction_ and border_step_ = W dnu'.
  void solve_schur(const std::vector<RigidBody>& bodies);

  double alpha_m_, alpha_f_, gamma_, beta_, tolerance_;
  int max_iterations_, last_iterations_ = 0;
  BlockSolver solver_;
  BlockSystem jacobian_;
  Eigen::Matrix3Xd a_next_, x_next_, v_next_, x_mid_, v_mid_, residual_;
  // Free rigid bodies (one slot per body of the system; only free ones are used): the end-of-step
  // acceleration nu' being solved for, the pose increment in body axes, the alpha-point state and its
  // rotation matrix, and the Newton correction of nu'.
  std::vector<Vector6> body_acceleration_, body_increment_, body_correction_;
  std::vector<RigidBodyState> body_mid_;
  std::vector<Eigen::Matrix3d> rotations_;
  // The border B = E W of the bodies' unknowns on the node blocks: the free nodes next to connections;
  // whether E is their unit vectors (else B itself, W = I); E's columns and A^-1 E; W; E^T A^-1 E,
  // E^T A^-1 r, (E^T A^-1 E) W and W dnu'. All sized once: an iteration allocates nothing.
  std::vector<int> border_nodes_;
  bool node_border_ = false;
  bool last_border_ =
      false;  ///< one border node, eliminated last by the chain (BlockSolver::eliminates_last)
  std::vector<Eigen::Matrix3Xd> border_basis_, border_solutions_;
  Eigen::MatrixXd border_weights_, basis_products_, weighted_products_;
  Eigen::VectorXd basis_residual_, border_step_;
  Eigen::MatrixXd schur_;
  Eigen::VectorXd schur_rhs_, schur_correction_;
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_lu_;
};

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// Time integrators of the second-order system M a = F(t, x, v): each knows the state and the CableSystem
// interface, never lines, bodies or waves.
#pragma once

#include <Eigen/Core>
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
  /// The body unknowns' share of a Newton iteration: the Schur complement of the node blocks.
  void solve_with_bodies(const CableSystem& system, const Loads& loads, const MotionState& s, double ck,
                         double cc);

  double alpha_m_, alpha_f_, gamma_, beta_, tolerance_;
  int max_iterations_, last_iterations_ = 0;
  BlockSolver solver_;
  BlockSystem jacobian_;
  Eigen::Matrix3Xd a_next_, x_next_, v_next_, x_mid_, v_mid_, residual_;
  // Free rigid bodies (one slot per body of the system; only free ones are used): the end-of-step
  // acceleration nu' being solved for, the pose increment in body axes, the alpha-point state, and the
  // Newton correction of nu'; the node blocks' solutions A^-1 B of the border, 6 per body.
  std::vector<Vector6> body_acceleration_, body_increment_, body_correction_;
  std::vector<RigidBodyState> body_mid_;
  std::vector<Eigen::Matrix3Xd> border_solutions_, border_columns_;
  Eigen::MatrixXd schur_;
  Eigen::VectorXd schur_rhs_;
};

}  // namespace seacable::cable

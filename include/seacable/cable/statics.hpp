// SPDX-License-Identifier: MIT
// Static equilibrium of the whole system (gravity, buoyancy, current drag, seabed, buoys), the initial state
// of every dynamic run.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "seacable/cable/cable_system.hpp"

namespace seacable::cable {

struct StaticsOptions {
  double force_tolerance = 1e-6;  ///< -: converged when every nodal residual < this x the largest node weight
  double position_tolerance = 1e-7;  ///< m: ... and the last correction is below this
  int max_iterations = 2000;
};

struct StaticsResult {
  Eigen::Matrix3Xd x;       ///< equilibrium positions of the free nodes
  Eigen::VectorXd tension;  ///< N: effective tension per segment
  int iterations = 0;
  double residual = 0.0;                 ///< N: largest nodal residual force at the end
  std::vector<RigidBodyState> bodies{};  ///< equilibrium pose of every body (fixed ones as given)
  int body_iterations = 0;               ///< Newton iterations on the body poses
};

/// Newton iterations on F(x) = 0 regularised by a pseudo-mass term M / h^2 (pseudo-transient continuation,
/// Kelley & Keyes 1998), with h grown as the residual falls (switched evolution relaxation). Far from
/// equilibrium the steps are those of heavily damped dynamics, which cannot be lost on slack or grounded
/// lines whose stiffness matrix is singular; near it they become Newton steps and converge quadratically.
/// Where the tangent is indefinite (a compressed beam, snap-through) h is reduced until the shifted matrix
/// is positive definite, so that every step descends. When the straight initial guess compresses a line
/// with bending stiffness beyond its Euler load (a slack jumper), the system is first solved without EI
/// (tension-only) and then, from there, with it (continuation in EI). Throws DivergenceError when it does
/// not converge.
///
/// With free rigid bodies, Newton iterations on their poses (6 per body, the Jacobian by finite
/// differences) around the lines' statics with the bodies held (solve_line_statics), until each body's
/// load balances; the system is left with the bodies at their equilibrium (set_bodies).
[[nodiscard]] StaticsResult solve_statics(CableSystem& system, const StaticsOptions& options = {});

/// The lines' equilibrium from `start` with every body held at its current pose (set_bodies): the inner
/// problem of the statics with bodies.
[[nodiscard]] StaticsResult solve_line_statics(CableSystem& system, const Eigen::Matrix3Xd& start,
                                               const StaticsOptions& options = {});

}  // namespace seacable::cable

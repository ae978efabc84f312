// SPDX-License-Identifier: MIT
// Static equilibrium of the whole system (gravity, buoyancy, current drag, seabed, buoys), the initial state
// of every dynamic run.
#pragma once

#include <Eigen/Core>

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
  double residual = 0.0;  ///< N: largest nodal residual force at the end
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
[[nodiscard]] StaticsResult solve_statics(CableSystem& system, const StaticsOptions& options = {});

}  // namespace seacable::cable

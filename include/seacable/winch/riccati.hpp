// SPDX-License-Identifier: MIT
// The continuous algebraic Riccati equation of a linear-quadratic regulator.
#pragma once

#include <Eigen/Core>

namespace seacable::winch {

/// The stabilising solution M of A^T M + M A - M B R^-1 B^T M + Q = 0 (Q symmetric positive
/// semi-definite, R positive definite, (A, B) stabilisable), from the stable invariant subspace of the
/// Hamiltonian [A, -B R^-1 B^T; -Q, -A^T] (MacFarlane 1963, Potter 1966): M = U2 U1^-1 over the eigenvectors
/// of its n eigenvalues with negative real part. Eigen has no Riccati solver; for the few states of a winch
/// model the eigenvector method is accurate (the tests check the residual). Throws std::runtime_error when
/// the Hamiltonian has eigenvalues on the imaginary axis (no stabilising solution).
[[nodiscard]] Eigen::MatrixXd solve_riccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            const Eigen::MatrixXd& q, const Eigen::MatrixXd& r);

/// The regulator gain G = R^-1 B^T M of u = -G x.
[[nodiscard]] Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                       const Eigen::MatrixXd& q, const Eigen::MatrixXd& r);

}  // namespace seacable::winch

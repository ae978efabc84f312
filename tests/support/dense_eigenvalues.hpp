// SPDX-License-Identifier: MIT
// Eigenvalues of small dense matrices for the tests' reference spectra, compiled once for every test
// executable: each test file that instantiated Eigen's eigensolvers itself took 8-36 s to compile (more
// under the sanitizers), most of a clean build's test time.
#pragma once

#include <Eigen/Core>

namespace seacable::testing {

/// The eigenvalues of the symmetric matrix a, ascending (Eigen's SelfAdjointEigenSolver: Householder
/// tridiagonalisation, then implicit symmetric QR; eigenvalues only).
[[nodiscard]] Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& a);

/// The eigenvalues of the real square matrix a, in no particular order (Eigen's EigenSolver: real Schur
/// form).
[[nodiscard]] Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a);

}  // namespace seacable::testing

// SPDX-License-Identifier: MIT
// Riccati solution by the Hamiltonian's stable eigenvectors.
#include "seacable/winch/riccati.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace seacable::winch {

Eigen::MatrixXd solve_riccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                              const Eigen::MatrixXd& r) {
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd h(2 * n, 2 * n);
  h << a, -b * r.ldlt().solve(b.transpose()), -q, -a.transpose();
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(h);
  if (eigen.info() != Eigen::Success) throw std::runtime_error("Riccati: eigen decomposition failed");
  Eigen::MatrixXcd stable(2 * n, n);
  Eigen::Index k = 0;
  const double scale = h.norm();
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const double re = eigen.eigenvalues()[i].real();
    if (std::abs(re) <= 1e-12 * scale)
      throw std::runtime_error(
          "Riccati: Hamiltonian eigenvalue on the imaginary axis (no stabilising solution)");
    if (re < 0.0 && k < n) stable.col(k++) = eigen.eigenvectors().col(i);
  }
  if (k != n) throw std::runtime_error("Riccati: the stable subspace is not of the state's dimension");
  const Eigen::MatrixXcd u1 = stable.topRows(n), u2 = stable.bottomRows(n);
  const Eigen::MatrixXd m = (u1.transpose().partialPivLu().solve(u2.transpose())).transpose().real();
  return 0.5 * (m + m.transpose());  // symmetric up to rounding
}

Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
                         const Eigen::MatrixXd& r) {
  return r.ldlt().solve(b.transpose() * solve_riccati(a, b, q, r));
}

}  // namespace seacable::winch

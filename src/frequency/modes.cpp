// SPDX-License-Identifier: MIT
// Dense generalised eigenproblem of the linearised model.
#include "seacable/frequency/modes.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace seacable::frequency {
namespace {

/// The block matrix as a dense symmetric matrix (3 n x 3 n).
Eigen::MatrixXd dense(const cable::BlockSystem& a) {
  const auto n = static_cast<Eigen::Index>(a.diagonal.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (Eigen::Index i = 0; i < n; ++i)
    m.block<3, 3>(3 * i, 3 * i) = a.diagonal[static_cast<std::size_t>(i)];
  for (std::size_t e = 0; e < a.edges.size(); ++e) {
    const auto [i, j] = a.edges[e];
    m.block<3, 3>(3 * i, 3 * j) += a.coupling[e];
    m.block<3, 3>(3 * j, 3 * i) += a.coupling[e].transpose();
  }
  return 0.5 * (m + m.transpose());
}

}  // namespace

std::vector<Mode> natural_modes(const LinearModel& model, const ModeSelection& selection) {
  const int n = model.free_count();
  if (n == 0) return {};
  const Eigen::MatrixXd k = dense(model.stiffness);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i)
    m.block<3, 3>(3 * i, 3 * i) =
        0.5 * (model.mass[static_cast<std::size_t>(i)] + model.mass[static_cast<std::size_t>(i)].transpose());
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m);
  if (solver.info() != Eigen::Success) throw std::runtime_error("modes: the eigenproblem did not converge");
  std::vector<Mode> out;
  for (Eigen::Index j = 0; j < 3 * n; ++j) {  // eigenvalues ascending
    const double lambda = solver.eigenvalues()(j);
    const double omega = lambda >= 0.0 ? std::sqrt(lambda) : -std::sqrt(-lambda);
    const double hz = omega / (2.0 * std::numbers::pi);
    if (selection.band) {
      if (hz < selection.band->first) continue;
      if (hz > selection.band->second) break;
    } else if (static_cast<int>(out.size()) >= selection.count) {
      break;
    }
    Mode mode;
    mode.number = static_cast<int>(j) + 1;
    mode.omega = omega;
    const Eigen::VectorXd phi = solver.eigenvectors().col(j);  // phi^T M phi = 1
    mode.shape = Eigen::Map<const Eigen::Matrix3Xd>(phi.data(), 3, n);
    double axial = 0.0, total = 0.0;
    for (int f = 0; f < n; ++f) {
      const Eigen::Vector3d u = mode.shape.col(f);
      const Matrix3& mf = model.mass[static_cast<std::size_t>(f)];
      const Eigen::Vector3d q =
          model.node_tangent.col(model.discretisation.free_nodes[static_cast<std::size_t>(f)]);
      const Eigen::Vector3d ua = q.dot(u) * q;
      axial += ua.dot(mf * ua);
      total += u.dot(mf * u);
    }
    mode.axial_share = total > 0.0 ? axial / total : 0.0;
    out.push_back(std::move(mode));
  }
  return out;
}

}  // namespace seacable::frequency

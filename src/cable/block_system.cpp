// SPDX-License-Identifier: MIT
// Block-tridiagonal and sparse solution of node-block systems.
#include "seacable/cable/block_system.hpp"

#include <Eigen/LU>
#include <stdexcept>

namespace seacable::cable {

void BlockSystem::resize(int nodes, std::vector<std::pair<int, int>> edge_list) {
  diagonal.assign(static_cast<std::size_t>(nodes), Matrix3::Zero());
  coupling.assign(edge_list.size(), Matrix3::Zero());
  edges = std::move(edge_list);
}

void BlockSystem::set_zero() {
  for (auto& d : diagonal)
    d.setZero();
  for (auto& c : coupling)
    c.setZero();
}

BlockSolver::BlockSolver(int nodes, const std::vector<std::pair<int, int>>& edges)
    : n_(nodes), chain_(true), edge_of_row_(static_cast<std::size_t>(nodes), -1) {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [i, j] = edges[e];
    if (j != i + 1 || edge_of_row_[static_cast<std::size_t>(i)] != -1) {
      chain_ = false;
      break;
    }
    edge_of_row_[static_cast<std::size_t>(i)] = static_cast<int>(e);
  }
  if (chain_) {
    inverse_pivot_.resize(static_cast<std::size_t>(nodes));
    forward_.resize(3, nodes);
    return;
  }
  // Sparse pattern: full symmetric storage of every block, analysed once.
  std::vector<Eigen::Triplet<double>> pattern;
  auto block = [&](int r, int c) {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        pattern.emplace_back(3 * r + a, 3 * c + b, 1.0);
  };
  for (int i = 0; i < nodes; ++i)
    block(i, i);
  for (const auto& [i, j] : edges) {
    block(i, j);
    block(j, i);
  }
  sparse_.resize(3 * nodes, 3 * nodes);
  sparse_.setFromTriplets(pattern.begin(), pattern.end());
  ldlt_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
  ldlt_->analyzePattern(sparse_);
}

void BlockSolver::solve(const BlockSystem& a, Eigen::Matrix3Xd& rhs) {
  if (chain_)
    solve_chain(a, rhs);
  else
    solve_sparse(a, rhs);
}

void BlockSolver::solve_chain(const BlockSystem& a, Eigen::Matrix3Xd& rhs) {
  // Block LDL^T elimination down the chain: S_0 = D_0, S_i = D_i - B^T S_{i-1}^{-1} B, with B the coupling
  // of nodes i-1 and i; then back substitution. 3x3 inverses are explicit (cofactors): cheap and exact
  // enough for the well-conditioned, diagonally dominant pivots of mass-dominated Newton matrices.
  for (int i = 0; i < n_; ++i) {
    Matrix3 s = a.diagonal[static_cast<std::size_t>(i)];
    Eigen::Vector3d y = rhs.col(i);
    if (i > 0) {
      const int e = edge_of_row_[static_cast<std::size_t>(i - 1)];
      if (e >= 0) {
        const Matrix3& b = a.coupling[static_cast<std::size_t>(e)];
        const Matrix3 w = b.transpose() * inverse_pivot_[static_cast<std::size_t>(i - 1)];
        s.noalias() -= w * b;
        y.noalias() -= w * forward_.col(i - 1);
      }
    }
    bool invertible = false;
    double det = 0.0;
    s.computeInverseAndDetWithCheck(inverse_pivot_[static_cast<std::size_t>(i)], det, invertible);
    if (!invertible || !(det > 0.0)) throw std::runtime_error("Newton matrix is not positive definite");
    forward_.col(i) = y;
  }
  for (int i = n_ - 1; i >= 0; --i) {
    Eigen::Vector3d y = forward_.col(i);
    if (i + 1 < n_) {
      const int e = edge_of_row_[static_cast<std::size_t>(i)];
      if (e >= 0) y.noalias() -= a.coupling[static_cast<std::size_t>(e)] * rhs.col(i + 1);
    }
    rhs.col(i) = inverse_pivot_[static_cast<std::size_t>(i)] * y;
  }
}

void BlockSolver::solve_sparse(const BlockSystem& a, Eigen::Matrix3Xd& rhs) {
  // Refill the values in place: the pattern (and its ordering) is fixed.
  sparse_.coeffs().setZero();
  auto add = [&](int r, int c, const Matrix3& m) {
    for (int bc = 0; bc < 3; ++bc)
      for (int br = 0; br < 3; ++br)
        sparse_.coeffRef(3 * r + br, 3 * c + bc) += m(br, bc);
  };
  for (int i = 0; i < n_; ++i)
    add(i, i, a.diagonal[static_cast<std::size_t>(i)]);
  for (std::size_t e = 0; e < a.edges.size(); ++e) {
    add(a.edges[e].first, a.edges[e].second, a.coupling[e]);
    add(a.edges[e].second, a.edges[e].first, a.coupling[e].transpose());
  }
  ldlt_->factorize(sparse_);
  if (ldlt_->info() != Eigen::Success) throw std::runtime_error("Newton matrix factorisation failed");
  Eigen::Map<Eigen::VectorXd> b(rhs.data(), 3 * n_);
  const Eigen::VectorXd x = ldlt_->solve(b);
  b = x;
}

}  // namespace seacable::cable

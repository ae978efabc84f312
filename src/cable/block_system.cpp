// SPDX-License-Identifier: MIT
// Banded block LDL^T on chains and sparse LDL^T elsewhere, for node-block systems.
#include "seacable/cable/block_system.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace seacable::cable {
namespace {

/// A pivot is singular when its condition number (in the max norm) exceeds 1 / (64 eps): its smallest
/// eigenvalue is then within round-off of its largest, and nothing of the solution along it is left.
constexpr double singular_pivot = 64.0 * std::numeric_limits<double>::epsilon();

/// The number of negative eigenvalues of a symmetric 3x3 pivot, or -1 if it is singular; its inverse.
int pivot_inertia(Matrix3& pivot, Matrix3& inverse) {
  pivot = 0.5 * (pivot + pivot.transpose());  // symmetric in exact arithmetic; keep it so
  const double det = pivot.determinant();
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return -1;
  inverse = pivot.inverse();
  const double norm = pivot.cwiseAbs().rowwise().sum().maxCoeff();
  const double inverse_norm = inverse.cwiseAbs().rowwise().sum().maxCoeff();
  if (!std::isfinite(inverse_norm) || !(norm * inverse_norm * singular_pivot < 1.0)) return -1;
  // Sylvester's criterion decides the common case, positive definite, from the leading minors.
  const double m1 = pivot(0, 0), m2 = pivot(0, 0) * pivot(1, 1) - pivot(0, 1) * pivot(0, 1);
  if (m1 > 0.0 && m2 > 0.0 && det > 0.0) return 0;
  const Eigen::Vector3d lambda = Eigen::SelfAdjointEigenSolver<Matrix3>().computeDirect(pivot).eigenvalues();
  return static_cast<int>((lambda.array() < 0.0).count());
}

}  // namespace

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

BlockSolver::BlockSolver(int nodes, const std::vector<std::pair<int, int>>& edges, int last)
    : n_(nodes),
      chain_(true),
      edge_next_(static_cast<std::size_t>(nodes), -1),
      edge_skip_(static_cast<std::size_t>(nodes), -1) {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [i, j] = edges[e];
    auto& slot = j == i + 1 ? edge_next_ : edge_skip_;
    if ((j != i + 1 && j != i + 2) || slot[static_cast<std::size_t>(i)] != -1) {
      chain_ = false;
      break;
    }
    slot[static_cast<std::size_t>(i)] = static_cast<int>(e);
    banded_ = banded_ || j == i + 2;
  }
  if (chain_) {
    reversed_ = nodes > 1 && last == 0;
    for (auto* m : {&lower_1_, &lower_2_, &inverse_pivot_})
      m->assign(static_cast<std::size_t>(nodes), Matrix3::Zero());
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
  solution_.resize(3 * nodes);
}

Inertia BlockSolver::factorize(const BlockSystem& a) {
  return chain_ ? factorize_chain(a) : factorize_sparse(a);
}

void BlockSolver::solve(const BlockSystem& a, Eigen::Matrix3Xd& rhs) {
  if (factorize(a).singular) throw std::runtime_error("Newton matrix is singular");
  solve(rhs);
}

int BlockSolver::edge_to_previous(int p, int d) const noexcept {
  if (p < d) return -1;
  const auto& slot = d == 1 ? edge_next_ : edge_skip_;
  // Forward, the previous node is i - d and the edge (i - d, i) is stored at i - d; reversed it is i + d,
  // the edge (i, i + d) stored at i.
  const int i = node_at(p);
  return slot[static_cast<std::size_t>(reversed_ ? i : i - d)];
}

Inertia BlockSolver::factorize_chain(const BlockSystem& a) {
  // A = L D L^T with unit lower block-banded L, rows and columns in the order of elimination (p, the
  // nodes from one end of the chain). Row p of A = L D L^T gives, with A_{p,q} the block between the nodes
  // at positions p and q < p:
  //   L_{p,p-2} = A_{p,p-2} D_{p-2}^-1,
  //   L_{p,p-1} = (A_{p,p-1} - A_{p,p-2} L_{p-1,p-2}^T) D_{p-1}^-1,
  //   D_p = A_pp - L_{p,p-1} D_{p-1} L_{p,p-1}^T - L_{p,p-2} A_{p,p-2}^T.
  // The pivots D_p need only be nonsingular; the count of their negative eigenvalues is A's (Sylvester).
  // The coupling stored for edge (i, j), i < j, is A_ij: the block to a previous node is its transpose
  // forward (the previous node is i - d), itself reversed (i + d).
  const auto previous_block = [&](int e) {
    const Matrix3& c = a.coupling[static_cast<std::size_t>(e)];
    return reversed_ ? c : Matrix3(c.transpose());
  };
  Inertia inertia;
  for (int p = 0; p < n_; ++p) {
    const auto u = static_cast<std::size_t>(p);
    Matrix3 pivot = a.diagonal[static_cast<std::size_t>(node_at(p))];
    const int e2 = edge_to_previous(p, 2);
    const int e1 = edge_to_previous(p, 1);
    if (e2 >= 0) {
      const Matrix3 c2 = previous_block(e2);  // A_{p,p-2}
      lower_2_[u].noalias() = c2 * inverse_pivot_[u - 2];
      pivot.noalias() -= lower_2_[u] * c2.transpose();
      Matrix3 g1 = e1 >= 0 ? previous_block(e1) : Matrix3::Zero();
      g1.noalias() -= c2 * lower_1_[u - 1].transpose();  // A_{p,p-2} L_{p-1,p-2}^T
      lower_1_[u].noalias() = g1 * inverse_pivot_[u - 1];
      pivot.noalias() -= lower_1_[u] * g1.transpose();
    } else {
      lower_2_[u].setZero();
      if (e1 >= 0) {
        const Matrix3 g1 = previous_block(e1);  // A_{p,p-1}
        lower_1_[u].noalias() = g1 * inverse_pivot_[u - 1];
        pivot.noalias() -= lower_1_[u] * g1.transpose();
      } else {
        lower_1_[u].setZero();
      }
    }
    const int negative = pivot_inertia(pivot, inverse_pivot_[u]);
    if (negative < 0) return {true, 0};
    inertia.negative += negative;
  }
  return inertia;
}

Inertia BlockSolver::factorize_sparse(const BlockSystem& a) {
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
  if (ldlt_->info() != Eigen::Success) return {true, 0};
  // SimplicialLDLT does not pivot: D holds the pivots, which are A's inertia; a vanishing one is singular.
  const Eigen::VectorXd& d = ldlt_->vectorD();
  const double scale = d.cwiseAbs().maxCoeff();
  if (!d.allFinite() || !((d.cwiseAbs().array() > singular_pivot * scale).all())) return {true, 0};
  return {false, static_cast<int>((d.array() < 0.0).count())};
}

void BlockSolver::solve(Eigen::Matrix3Xd& rhs) {
  if (!chain_) {
    Eigen::Map<Eigen::VectorXd> b(rhs.data(), 3 * n_);
    solution_ = ldlt_->solve(b);
    b = solution_;
    return;
  }
  // L w = b, D z = w, L^T x = z, in place.
  forward(rhs);
  backward(rhs);
}

void BlockSolver::forward(Eigen::Matrix3Xd& rhs) const {
  const int step = reversed_ ? -1 : 1;
  for (int p = 1; p < n_; ++p) {
    const auto u = static_cast<std::size_t>(p);
    const int i = node_at(p);
    rhs.col(i).noalias() -= lower_1_[u] * rhs.col(i - step);
    if (banded_ && p >= 2) rhs.col(i).noalias() -= lower_2_[u] * rhs.col(i - 2 * step);
  }
}

void BlockSolver::backward(Eigen::Matrix3Xd& rhs) const {
  const int step = reversed_ ? -1 : 1;
  for (int p = n_ - 1; p >= 0; --p) {
    const auto u = static_cast<std::size_t>(p);
    const int i = node_at(p);
    Eigen::Vector3d z = inverse_pivot_[u] * rhs.col(i);
    if (p + 1 < n_) z.noalias() -= lower_1_[u + 1].transpose() * rhs.col(i + step);
    if (banded_ && p + 2 < n_) z.noalias() -= lower_2_[u + 2].transpose() * rhs.col(i + 2 * step);
    rhs.col(i) = z;
  }
}

}  // namespace seacable::cable

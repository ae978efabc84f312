// SPDX-License-Identifier: MIT
// Symmetric block-sparse matrices of 3x3 node blocks, and their direct solution: O(N) block-tridiagonal
// elimination when the free nodes form a chain (a single line, or lines joined end to end through bodies
// and buoys), a sparse LDL^T where lines branch.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <memory>
#include <utility>
#include <vector>

namespace seacable::cable {

using Matrix3 = Eigen::Matrix3d;

/// A symmetric matrix on n free nodes: diagonal blocks and one coupling block per edge (i < j), the block
/// at row i, column j; the (j, i) block is its transpose.
struct BlockSystem {
  std::vector<Matrix3> diagonal;
  std::vector<Matrix3> coupling;
  std::vector<std::pair<int, int>> edges;

  void resize(int nodes, std::vector<std::pair<int, int>> edge_list);
  void set_zero();
};

/// Solves A x = b for a BlockSystem of fixed pattern; the pattern is analysed once at construction.
class BlockSolver {
 public:
  BlockSolver(int nodes, const std::vector<std::pair<int, int>>& edges);
  /// Overwrites `rhs` (3 x n, a column per node) with the solution. Throws std::runtime_error if the
  /// matrix is not positive definite (it always is for the Newton matrices of a physical system).
  void solve(const BlockSystem& a, Eigen::Matrix3Xd& rhs);
  [[nodiscard]] bool is_chain() const noexcept { return chain_; }

 private:
  void solve_chain(const BlockSystem& a, Eigen::Matrix3Xd& rhs);
  void solve_sparse(const BlockSystem& a, Eigen::Matrix3Xd& rhs);

  int n_;
  bool chain_;
  std::vector<int> edge_of_row_;  ///< chain: index of the edge (i, i+1), or -1 where the chain is broken
  std::vector<Matrix3> inverse_pivot_;
  Eigen::Matrix3Xd forward_;
  // Sparse fallback
  Eigen::SparseMatrix<double> sparse_;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> ldlt_;
};

}  // namespace seacable::cable

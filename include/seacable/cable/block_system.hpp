// SPDX-License-Identifier: MIT
// Symmetric block-sparse matrices of 3x3 node blocks, and their direct solution: O(N) block LDL^T
// elimination when the free nodes form a chain (a single line, or lines joined end to end through bodies
// and buoys; neighbours and, for bending, second neighbours), a sparse LDL^T where lines branch. Both
// factorise indefinite matrices and report their inertia.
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

/// What a factorisation A = L D L^T found about A: singular (a pivot vanished to round-off), or the number
/// of its negative eigenvalues, which by Sylvester's law of inertia is that of D.
struct Inertia {
  bool singular = false;
  int negative = 0;
  [[nodiscard]] bool positive_definite() const noexcept { return !singular && negative == 0; }
};

/// Solves A x = b for a BlockSystem of fixed pattern; the pattern is analysed once at construction.
///
/// On a chain (every edge (i, i+1) or (i, i+2) of the free-node numbering) the elimination is block LDL^T
/// with 3x3 pivots in O(N), a block-pentadiagonal band where bending couples second neighbours and
/// block-tridiagonal where it does not. Elsewhere Eigen's SimplicialLDLT on a once-analysed pattern. Neither
/// pivots between nodes: both need only nonsingular (not positive) pivots, which the mass term of the
/// implicit Newton matrix and the pseudo-mass shift of statics provide; an indefinite matrix (a compressed
/// beam, snap-through) is factorised and reported, not refused.
class BlockSolver {
 public:
  /// `last`: on a chain whose first node it is, the elimination runs from the other end so that its pivot
  /// comes last (see eliminates_last); -1 or any other node: from node 0.
  BlockSolver(int nodes, const std::vector<std::pair<int, int>>& edges, int last = -1);
  /// Factorises `a` (which must have the constructor's pattern) for solve(rhs); allocates nothing.
  Inertia factorize(const BlockSystem& a);
  /// Overwrites `rhs` (3 x n, a column per node) with the solution, by the last factorize(), which must not
  /// have been singular.
  void solve(Eigen::Matrix3Xd& rhs);
  /// factorize(a) then solve(rhs); throws std::runtime_error if `a` is singular.
  void solve(const BlockSystem& a, Eigen::Matrix3Xd& rhs);
  [[nodiscard]] bool is_chain() const noexcept { return chain_; }

  // The halves of solve() on a chain, A^-1 = L^-T D^-1 L^-1: with L unit lower triangular in the order of
  // elimination, the last eliminated node's block of A^-1 is its inverse pivot, and a right-hand side that
  // lives at that node alone passes L^-1 unchanged. A rigid body bordered onto that node is then eliminated
  // from the forward sweep's result at the cost of a 3 x 3 block (GeneralisedAlpha).
  /// True on a chain whose elimination ends at `node`.
  [[nodiscard]] bool eliminates_last(int node) const noexcept {
    return chain_ && n_ > 0 && node == (reversed_ ? 0 : n_ - 1);
  }
  /// rhs <- L^-1 rhs (chain only).
  void forward(Eigen::Matrix3Xd& rhs) const;
  /// rhs <- L^-T D^-1 rhs (chain only): forward() then backward() is solve().
  void backward(Eigen::Matrix3Xd& rhs) const;
  /// D^-1 of the last eliminated node (chain only): its block of A^-1.
  [[nodiscard]] const Matrix3& last_inverse_pivot() const { return inverse_pivot_.back(); }

 private:
  Inertia factorize_chain(const BlockSystem& a);
  Inertia factorize_sparse(const BlockSystem& a);

  /// The node at elimination position p.
  [[nodiscard]] int node_at(int p) const noexcept { return reversed_ ? n_ - 1 - p : p; }
  /// The edge from the node at position p to the one d = 1 or 2 positions before it (-1: none).
  [[nodiscard]] int edge_to_previous(int p, int d) const noexcept;

  int n_;
  bool chain_;
  bool banded_ = false;    ///< chain with second-neighbour edges
  bool reversed_ = false;  ///< chain eliminated from node n - 1 to node 0
  // Chain: the edges (i, i+1) and (i, i+2) of node i (-1: none), and per elimination position p the
  // factors L_{p,p-1}, L_{p,p-2}, D_p^-1.
  std::vector<int> edge_next_, edge_skip_;
  std::vector<Matrix3> lower_1_, lower_2_, inverse_pivot_;
  // Sparse fallback
  Eigen::SparseMatrix<double> sparse_;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> ldlt_;
  Eigen::VectorXd solution_;
};

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// Complex symmetric node-block systems A = K - omega^2 M + i omega C and their direct solution, one
// factorisation per frequency: O(N) block LDL^T (no conjugation: A is symmetric, not Hermitian) where the
// free nodes form a chain, Eigen's SparseLU where lines branch.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseLU>
#include <complex>
#include <memory>
#include <vector>

namespace seacable::frequency {

using Complex = std::complex<double>;
using Matrix3c = Eigen::Matrix3cd;
using Matrix3Xc = Eigen::Matrix3Xcd;

/// Diagonal blocks and one coupling block per edge (i < j) at row i, column j; the (j, i) block is its
/// transpose (not its adjoint).
struct ComplexBlockSystem {
  std::vector<Matrix3c> diagonal;
  std::vector<Matrix3c> coupling;
  std::vector<std::pair<int, int>> edges;
};

/// A ComplexBlockSystem whose blocks are all diagonal (no entry couples two axes), by those diagonals:
/// per node and per edge the x, y and z entries.
struct ComplexAxisSystem {
  std::vector<Eigen::Vector3cd> diagonal;
  std::vector<Eigen::Vector3cd> coupling;
};

/// Two complex numbers side by side, real and imaginary parts apart: lane k belongs to the k-th of two
/// systems solved together (two frequencies). Each real operation of the recurrence is then one SSE2
/// instruction for both, where std::complex spends as many on one (bench_frequency: a pair of solves in
/// the time of one). The lanes never mix, so each lane's result is bit for bit a lone solve's.
struct ComplexLanes {
  Eigen::Array2d re = Eigen::Array2d::Zero(), im = Eigen::Array2d::Zero();
};

/// Two ComplexAxisSystem of one chain side by side, by entry: [3 i + axis] per node i and per edge.
struct ComplexAxisLanes {
  std::vector<ComplexLanes> diagonal;
  std::vector<ComplexLanes> coupling;
};

class ComplexBlockSolver {
 public:
  ComplexBlockSolver(int nodes, const std::vector<std::pair<int, int>>& edges);
  /// Factorises and solves A x = rhs in place (3 x n, a column per node); throws std::runtime_error when
  /// A is singular (undamped resonance at exactly omega).
  void solve(const ComplexBlockSystem& a, Matrix3Xc& rhs);
  /// The same for a system whose blocks are all diagonal, on a chain (is_chain()): three scalar chains, a
  /// ninth of the block elimination's work. Throws std::logic_error where the nodes are not a chain.
  void solve_axes(const ComplexAxisSystem& a, Matrix3Xc& rhs);
  /// Two tridiagonal axis systems at once, lane by lane (is_tridiagonal()); rhs [3 i + axis]. Throws
  /// std::logic_error where the nodes are not a chain without hinge edges.
  void solve_axes(const ComplexAxisLanes& a, std::vector<ComplexLanes>& rhs);
  [[nodiscard]] bool is_chain() const noexcept { return chain_; }
  /// A chain with no edge but to the next node (no bending hinges): scalar chains are tridiagonal.
  [[nodiscard]] bool is_tridiagonal() const noexcept { return chain_ && !banded_; }

 private:
  void factorize_chain(const ComplexBlockSystem& a);
  void solve_chain(Matrix3Xc& rhs) const;

  int n_;
  bool chain_ = true;
  bool banded_ = false;
  std::vector<int> edge_next_, edge_skip_;
  std::vector<Matrix3c> lower_1_, lower_2_, inverse_pivot_;
  std::vector<Eigen::Vector3cd> axis_lower_1_, axis_lower_2_, axis_inverse_pivot_;  // per node, per axis
  std::vector<ComplexLanes> lanes_lower_, lanes_inverse_pivot_;                     // [3 i + axis]
  std::unique_ptr<Eigen::SparseLU<Eigen::SparseMatrix<Complex>>> lu_;
  Eigen::SparseMatrix<Complex> sparse_;
};

}  // namespace seacable::frequency

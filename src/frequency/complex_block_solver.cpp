// SPDX-License-Identifier: MIT
// Complex banded block LDL^T on chains (the real BlockSolver's elimination, cable/block_system.cpp, with
// complex blocks), sparse LU elsewhere.
#include "seacable/frequency/complex_block_solver.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace seacable::frequency {

ComplexBlockSolver::ComplexBlockSolver(int nodes, const std::vector<std::pair<int, int>>& edges)
    : n_(nodes),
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
    for (auto* m : {&lower_1_, &lower_2_, &inverse_pivot_})
      m->assign(static_cast<std::size_t>(nodes), Matrix3c::Zero());
    for (auto* v : {&axis_lower_1_, &axis_lower_2_, &axis_inverse_pivot_})
      v->assign(static_cast<std::size_t>(nodes), Eigen::Vector3cd::Zero());
    for (auto* v : {&lanes_lower_, &lanes_inverse_pivot_})
      v->assign(3 * static_cast<std::size_t>(nodes), ComplexLanes{});
    return;
  }
  std::vector<Eigen::Triplet<Complex>> pattern;
  const auto block = [&](int r, int c) {
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        pattern.emplace_back(3 * r + p, 3 * c + q, Complex(1.0));
  };
  for (int i = 0; i < nodes; ++i)
    block(i, i);
  for (const auto& [i, j] : edges) {
    block(i, j);
    block(j, i);
  }
  sparse_.resize(3 * nodes, 3 * nodes);
  sparse_.setFromTriplets(pattern.begin(), pattern.end());
  lu_ = std::make_unique<Eigen::SparseLU<Eigen::SparseMatrix<Complex>>>();
  lu_->analyzePattern(sparse_);
}

void ComplexBlockSolver::factorize_chain(const ComplexBlockSystem& a) {
  // The recurrences of BlockSolver::factorize_chain with transposes (A symmetric): L_{i,i-2}, L_{i,i-1}, D_i.
  for (int i = 0; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    Matrix3c pivot = a.diagonal[u];
    const int e2 = i >= 2 ? edge_skip_[u - 2] : -1;
    const int e1 = i >= 1 ? edge_next_[u - 1] : -1;
    Matrix3c g1 = e1 >= 0 ? Matrix3c(a.coupling[static_cast<std::size_t>(e1)].transpose()) : Matrix3c::Zero();
    if (e2 >= 0) {
      const Matrix3c c2 = a.coupling[static_cast<std::size_t>(e2)].transpose();
      lower_2_[u].noalias() = c2 * inverse_pivot_[u - 2];
      pivot.noalias() -= lower_2_[u] * c2.transpose();
      g1.noalias() -= c2 * lower_1_[u - 1].transpose();
    } else {
      lower_2_[u].setZero();
    }
    if (i >= 1) {
      lower_1_[u].noalias() = g1 * inverse_pivot_[u - 1];
      pivot.noalias() -= lower_1_[u] * g1.transpose();
    } else {
      lower_1_[u].setZero();
    }
    // The cofactor inverse of a 3x3 block (Eigen's fixed-size path): a pivoting LU costs several times more
    // here, and the pivots of K - w^2 M + i w C are far from singular unless undamped at resonance.
    const Complex det = pivot.determinant();
    // |re| + |im| is within sqrt 2 of |det|, without the hypot of std::abs (its care for overflow cost more
    // than the rest of the check).
    const double size = std::abs(det.real()) + std::abs(det.imag());
    if (!(size > 1e-300) || !std::isfinite(size))
      throw std::runtime_error("frequency domain: the dynamic stiffness is singular");
    inverse_pivot_[u] = pivot.inverse();
  }
}

void ComplexBlockSolver::solve_chain(Matrix3Xc& rhs) const {
  for (int i = 1; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    rhs.col(i).noalias() -= lower_1_[u] * rhs.col(i - 1);
    if (banded_ && i >= 2) rhs.col(i).noalias() -= lower_2_[u] * rhs.col(i - 2);
  }
  for (int i = n_ - 1; i >= 0; --i) {
    const auto u = static_cast<std::size_t>(i);
    Eigen::Vector3cd z = inverse_pivot_[u] * rhs.col(i);
    if (i + 1 < n_) z.noalias() -= lower_1_[u + 1].transpose() * rhs.col(i + 1);
    if (banded_ && i + 2 < n_) z.noalias() -= lower_2_[u + 2].transpose() * rhs.col(i + 2);
    rhs.col(i) = z;
  }
}

void ComplexBlockSolver::solve_axes(const ComplexAxisLanes& a, std::vector<ComplexLanes>& rhs) {
  if (!is_tridiagonal())
    throw std::logic_error("ComplexBlockSolver::solve_axes: the nodes are not a chain of next neighbours");
  // The recurrence's dependent path per node is pivot_i = a_i - c^2 / pivot_(i-1): c^2 is formed off that
  // path, and the forward substitution rides along (the right-hand side is known), so each node is visited
  // twice instead of three times. Raw pointers, hoisted: through the vectors every store to the right-hand
  // side made the compiler reload each vector's data pointer.
  const ComplexLanes* diagonal = a.diagonal.data();
  const ComplexLanes* coupling = a.coupling.data();
  ComplexLanes* b = rhs.data();
  ComplexLanes* lower = lanes_lower_.data();
  ComplexLanes* inverse = lanes_inverse_pivot_.data();
  const int* next = edge_next_.data();
  const auto at = [](int i, int d) { return static_cast<std::size_t>(3 * i + d); };
  const auto times = [](const ComplexLanes& x, const ComplexLanes& y) {
    return ComplexLanes{x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re};
  };
  bool singular = false;
  for (int i = 0; i < n_; ++i) {
    const int e1 = i >= 1 ? next[i - 1] : -1;
    for (int d = 0; d < 3; ++d) {
      ComplexLanes pivot = diagonal[at(i, d)];
      if (e1 >= 0) {
        const ComplexLanes& c = coupling[at(e1, d)];
        const ComplexLanes& q = inverse[at(i - 1, d)];
        const ComplexLanes l = times(c, q), ccq = times(times(c, c), q), lb = times(l, b[at(i - 1, d)]);
        pivot.re -= ccq.re;
        pivot.im -= ccq.im;
        lower[at(i, d)] = l;
        b[at(i, d)].re -= lb.re;
        b[at(i, d)].im -= lb.im;
      } else {
        lower[at(i, d)] = ComplexLanes{};
      }
      // conj(p) / |p|^2 without the overflow care of std::complex division (libgcc's __divdc3).
      const Eigen::Array2d size = pivot.re * pivot.re + pivot.im * pivot.im;
      singular = singular || !(size > 1e-300).all() || !size.allFinite();
      const Eigen::Array2d inverse_size = size.inverse();
      inverse[at(i, d)] = ComplexLanes{pivot.re * inverse_size, -pivot.im * inverse_size};
    }
  }
  // Tested once at the end: what follows a singular pivot is only infinities or NaN, never returned.
  if (singular) throw std::runtime_error("frequency domain: the dynamic stiffness is singular");
  for (int d = 0; d < 3; ++d)
    b[at(n_ - 1, d)] = times(inverse[at(n_ - 1, d)], b[at(n_ - 1, d)]);
  for (int i = n_ - 2; i >= 0; --i)
    for (int d = 0; d < 3; ++d) {
      const ComplexLanes y = times(inverse[at(i, d)], b[at(i, d)]),
                         z = times(lower[at(i + 1, d)], b[at(i + 1, d)]);
      b[at(i, d)] = ComplexLanes{y.re - z.re, y.im - z.im};
    }
}

void ComplexBlockSolver::solve_axes(const ComplexAxisSystem& a, Matrix3Xc& rhs) {
  if (!chain_) throw std::logic_error("ComplexBlockSolver::solve_axes: the nodes are not a chain");
  // factorize_chain's recurrences with 1 x 1 blocks, the (d, d) entries. The axes are the inner loop: each
  // axis's recurrence is a chain of dependent divisions and products, and three side by side overlap.
  for (int i = 0; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const int e2 = i >= 2 ? edge_skip_[u - 2] : -1;
    const int e1 = i >= 1 ? edge_next_[u - 1] : -1;
    for (int d = 0; d < 3; ++d) {
      Complex pivot = a.diagonal[u][d];
      Complex g1 = e1 >= 0 ? a.coupling[static_cast<std::size_t>(e1)][d] : Complex(0.0);
      if (e2 >= 0) {
        const Complex c2 = a.coupling[static_cast<std::size_t>(e2)][d];
        axis_lower_2_[u][d] = c2 * axis_inverse_pivot_[u - 2][d];
        pivot -= axis_lower_2_[u][d] * c2;
        g1 -= c2 * axis_lower_1_[u - 1][d];
      } else {
        axis_lower_2_[u][d] = 0.0;
      }
      if (i >= 1) {
        axis_lower_1_[u][d] = g1 * axis_inverse_pivot_[u - 1][d];
        pivot -= axis_lower_1_[u][d] * g1;
      } else {
        axis_lower_1_[u][d] = 0.0;
      }
      // conj(p) / |p|^2 without the overflow care of std::complex division (libgcc's __divdc3).
      const double size = pivot.real() * pivot.real() + pivot.imag() * pivot.imag();
      if (!(size > 1e-300) || !std::isfinite(size))
        throw std::runtime_error("frequency domain: the dynamic stiffness is singular");
      const double inverse_size = 1.0 / size;
      axis_inverse_pivot_[u][d] = Complex(pivot.real() * inverse_size, -pivot.imag() * inverse_size);
    }
  }
  for (int i = 1; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    for (int d = 0; d < 3; ++d) {
      rhs(d, i) -= axis_lower_1_[u][d] * rhs(d, i - 1);
      if (banded_ && i >= 2) rhs(d, i) -= axis_lower_2_[u][d] * rhs(d, i - 2);
    }
  }
  for (int i = n_ - 1; i >= 0; --i) {
    const auto u = static_cast<std::size_t>(i);
    for (int d = 0; d < 3; ++d) {
      Complex z = axis_inverse_pivot_[u][d] * rhs(d, i);
      if (i + 1 < n_) z -= axis_lower_1_[u + 1][d] * rhs(d, i + 1);
      if (banded_ && i + 2 < n_) z -= axis_lower_2_[u + 2][d] * rhs(d, i + 2);
      rhs(d, i) = z;
    }
  }
}

void ComplexBlockSolver::solve(const ComplexBlockSystem& a, Matrix3Xc& rhs) {
  if (chain_) {
    factorize_chain(a);
    solve_chain(rhs);
    return;
  }
  sparse_.coeffs().setZero();
  const auto add = [&](int r, int c, const Matrix3c& m) {
    for (int q = 0; q < 3; ++q)
      for (int p = 0; p < 3; ++p)
        sparse_.coeffRef(3 * r + p, 3 * c + q) += m(p, q);
  };
  for (int i = 0; i < n_; ++i)
    add(i, i, a.diagonal[static_cast<std::size_t>(i)]);
  for (std::size_t e = 0; e < a.edges.size(); ++e) {
    add(a.edges[e].first, a.edges[e].second, a.coupling[e]);
    add(a.edges[e].second, a.edges[e].first, a.coupling[e].transpose());
  }
  lu_->factorize(sparse_);
  if (lu_->info() != Eigen::Success)
    throw std::runtime_error("frequency domain: the dynamic stiffness is singular");
  Eigen::Map<Eigen::VectorXcd> b(rhs.data(), 3 * n_);
  const Eigen::VectorXcd x = lu_->solve(b);
  b = x;
}

}  // namespace seacable::frequency

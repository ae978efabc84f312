// SPDX-License-Identifier: MIT
// The complex block chain solver (block and per-axis paths) against a dense LU of the same system.
#include <Eigen/LU>
#include <array>
#include <catch2/catch.hpp>
#include <random>

#include "seacable/frequency/complex_block_solver.hpp"

using namespace seacable::frequency;

namespace {

/// A complex symmetric, diagonally dominant chain of `n` nodes (skip edges i -> i + 2 when `banded`),
/// with blocks that couple the axes unless `diagonal`: shaped as K - w^2 M + i w C.
ComplexBlockSystem chain(int n, bool banded, bool diagonal, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto block = [&](double scale, bool symmetric) {
    Matrix3c b;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        b(p, q) = diagonal && p != q ? Complex(0.0) : scale * Complex(u(rng), u(rng));
    if (symmetric) b = (0.5 * (b + b.transpose())).eval();
    return b;
  };
  ComplexBlockSystem a;
  for (int i = 0; i + 1 < n; ++i) {
    a.edges.emplace_back(i, i + 1);
    a.coupling.push_back(block(1.0, false));
    if (banded && i + 2 < n) {
      a.edges.emplace_back(i, i + 2);
      a.coupling.push_back(block(0.3, false));
    }
  }
  for (int i = 0; i < n; ++i)
    a.diagonal.push_back(block(1.0, true) + Complex(12.0, 3.0) * Matrix3c::Identity());
  return a;
}

Eigen::MatrixXcd dense(const ComplexBlockSystem& a, int n) {
  Eigen::MatrixXcd d = Eigen::MatrixXcd::Zero(3 * n, 3 * n);
  for (int i = 0; i < n; ++i)
    d.block<3, 3>(3 * i, 3 * i) = a.diagonal[static_cast<std::size_t>(i)];
  for (std::size_t e = 0; e < a.edges.size(); ++e) {
    const auto [i, j] = a.edges[e];
    d.block<3, 3>(3 * i, 3 * j) = a.coupling[e];
    d.block<3, 3>(3 * j, 3 * i) = a.coupling[e].transpose();
  }
  return d;
}

}  // namespace

TEST_CASE("complex block chain: the block and per-axis eliminations against a dense LU", "[frequency]") {
  const bool banded = GENERATE(false, true);
  const bool diagonal = GENERATE(false, true);
  constexpr int n = 40;
  std::mt19937 rng(17);
  const ComplexBlockSystem a = chain(n, banded, diagonal, rng);
  Matrix3Xc rhs(3, n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int p = 0; p < 3; ++p)
      rhs(p, i) = Complex(u(rng), u(rng));
  const Eigen::VectorXcd b = Eigen::Map<const Eigen::VectorXcd>(rhs.data(), 3 * n);
  const Eigen::VectorXcd reference = dense(a, n).partialPivLu().solve(b);
  ComplexBlockSolver solver(n, a.edges);
  REQUIRE(solver.is_chain());
  Matrix3Xc x = rhs;
  if (diagonal) {
    ComplexAxisSystem axes;
    for (const Matrix3c& block : a.diagonal)
      axes.diagonal.push_back(block.diagonal());
    for (const Matrix3c& block : a.coupling)
      axes.coupling.push_back(block.diagonal());
    solver.solve_axes(axes, x);
  } else
    solver.solve(a, x);
  // Diagonally dominant (condition number about 10): both eliminations are backward stable, so the
  // solutions agree to a few round-offs; 1e-12 of the largest component leaves a margin of 100.
  const Eigen::VectorXcd got = Eigen::Map<const Eigen::VectorXcd>(x.data(), 3 * n);
  INFO("banded " << banded << ", diagonal blocks " << diagonal);
  CHECK((got - reference).cwiseAbs().maxCoeff() <= 1e-12 * reference.cwiseAbs().maxCoeff());
}

TEST_CASE("complex block chain: two tridiagonal axis systems in lanes, each as solved alone", "[frequency]") {
  constexpr int n = 40;
  std::mt19937 rng(23);
  // Two different systems (two frequencies' worth), solved side by side.
  const std::array<ComplexBlockSystem, 2> a = {chain(n, false, true, rng), chain(n, false, true, rng)};
  std::array<Matrix3Xc, 2> rhs;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& r : rhs) {
    r.resize(3, n);
    for (int i = 0; i < n; ++i)
      for (int p = 0; p < 3; ++p)
        r(p, i) = Complex(u(rng), u(rng));
  }
  ComplexBlockSolver solver(n, a[0].edges);
  REQUIRE(solver.is_tridiagonal());
  const auto at = [](int i, int d) { return static_cast<std::size_t>(3 * i + d); };
  // Systems `first` and `second` in lanes 0 and 1.
  const auto solve = [&](int first, int second) {
    ComplexAxisLanes lanes;
    lanes.diagonal.resize(3 * n);
    lanes.coupling.resize(3 * (n - 1));
    std::vector<ComplexLanes> x(3 * n);
    for (int k = 0; k < 2; ++k) {
      const auto s = static_cast<std::size_t>(k == 0 ? first : second);
      for (int i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) {
          lanes.diagonal[at(i, d)].re[k] = a[s].diagonal[static_cast<std::size_t>(i)](d, d).real();
          lanes.diagonal[at(i, d)].im[k] = a[s].diagonal[static_cast<std::size_t>(i)](d, d).imag();
          x[at(i, d)].re[k] = rhs[s](d, i).real();
          x[at(i, d)].im[k] = rhs[s](d, i).imag();
        }
      for (int e = 0; e + 1 < n; ++e)
        for (int d = 0; d < 3; ++d) {
          lanes.coupling[at(e, d)].re[k] = a[s].coupling[static_cast<std::size_t>(e)](d, d).real();
          lanes.coupling[at(e, d)].im[k] = a[s].coupling[static_cast<std::size_t>(e)](d, d).imag();
        }
    }
    solver.solve_axes(lanes, x);
    return x;
  };
  const std::vector<ComplexLanes> x = solve(0, 1), alone = solve(1, 1);
  // The lanes never mix: system 1 comes out the same bit for bit beside system 0 as beside itself.
  bool same = true;
  for (std::size_t j = 0; j < x.size(); ++j)
    same = same && x[j].re[1] == alone[j].re[1] && x[j].im[1] == alone[j].im[1];
  CHECK(same);
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXcd b = Eigen::Map<const Eigen::VectorXcd>(rhs[k].data(), 3 * n);
    const Eigen::VectorXcd reference = dense(a[k], n).partialPivLu().solve(b);
    double error = 0.0;
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d)
        error = std::max(error, std::abs(Complex(x[at(i, d)].re[k], x[at(i, d)].im[k]) -
                                         reference[static_cast<Eigen::Index>(3 * i + d)]));
    INFO("lane " << k);
    // As the per-axis elimination above: backward stable on a condition number of about 10.
    CHECK(error <= 1e-12 * reference.cwiseAbs().maxCoeff());
  }
}

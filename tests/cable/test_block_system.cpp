// SPDX-License-Identifier: MIT
// The node-block solvers against a dense solve: block-tridiagonal elimination on chains, sparse LDL^T
// where lines branch.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "seacable/cable/block_system.hpp"
#include "support/dense_eigenvalues.hpp"

using namespace seacable;

namespace {

/// A random symmetric block system on n nodes with the given edges, and its dense form: positive definite
/// and mass-dominated as the Newton matrices are with `shift` 12, indefinite with a smaller one.
std::pair<cable::BlockSystem, Eigen::MatrixXd> random_system(int n, std::vector<std::pair<int, int>> edges,
                                                             unsigned seed, double shift = 12.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  cable::BlockSystem a;
  a.resize(n, edges);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        a.coupling[e](r, c) = u(rng);
    dense.block<3, 3>(3 * edges[e].first, 3 * edges[e].second) = a.coupling[e];
    dense.block<3, 3>(3 * edges[e].second, 3 * edges[e].first) = a.coupling[e].transpose();
  }
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m(r, c) = u(rng);
    a.diagonal[static_cast<std::size_t>(i)] = m * m.transpose() + shift * Eigen::Matrix3d::Identity();
    dense.block<3, 3>(3 * i, 3 * i) = a.diagonal[static_cast<std::size_t>(i)];
  }
  return {a, dense};
}

}  // namespace

TEST_CASE("block solvers agree with a dense solve on chains and branched systems", "[cable][solver]") {
  const int n = 30;
  std::vector<std::pair<int, int>> chain;
  for (int i = 0; i + 1 < n; ++i)
    chain.emplace_back(i, i + 1);
  auto branched = chain;
  branched.emplace_back(3, 17);  // a second line joining a body: no longer a chain
  branched.emplace_back(0, 29);
  for (const auto& edges : {chain, branched}) {
    const auto [a, dense] = random_system(n, edges, 7);
    cable::BlockSolver solver(n, edges);
    CHECK(solver.is_chain() == (edges.size() == chain.size()));
    Eigen::Matrix3Xd rhs = Eigen::Matrix3Xd::Random(3, n);
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n);
    const Eigen::VectorXd exact = dense.ldlt().solve(b);
    solver.solve(a, rhs);
    // Both are direct solves of a well-conditioned system (cond ~ 10): agreement to round-off.
    CHECK((Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n) - exact).norm() < 1e-12 * exact.norm());
  }
}

TEST_CASE("block solvers: second neighbours (bending) and indefinite matrices, with their inertia",
          "[cable][solver]") {
  // A chain with the (i, i+2) edges that bending adds: block-pentadiagonal, still solved as a chain; the
  // same edges with a branch go to the sparse LDL^T. Shift 12 is positive definite; shift -1 leaves a
  // matrix with both signs (as a compressed beam's tangent), which both must factorise, reporting the
  // number of negative eigenvalues that a dense eigen-decomposition finds.
  const int n = 24;
  std::vector<std::pair<int, int>> band;
  for (int i = 0; i + 1 < n; ++i) {
    band.emplace_back(i, i + 1);
    if (i + 2 < n && i % 5 != 3) band.emplace_back(i, i + 2);  // some rows without one, as at a wire segment
  }
  auto branched = band;
  branched.emplace_back(2, 20);
  const double shift = GENERATE(12.0, -1.0);
  for (const auto& edges : {band, branched}) {
    const auto [a, dense] = random_system(n, edges, 11, shift);
    cable::BlockSolver solver(n, edges);
    CHECK(solver.is_chain() == (edges.size() == band.size()));
    const cable::Inertia inertia = solver.factorize(a);
    REQUIRE_FALSE(inertia.singular);
    const Eigen::VectorXd lambda = testing::symmetric_eigenvalues(dense);
    INFO("shift " << shift << ", chain " << solver.is_chain() << ", smallest |eigenvalue| "
                  << lambda.cwiseAbs().minCoeff());
    CHECK(inertia.negative == (lambda.array() < 0.0).count());
    CHECK(inertia.positive_definite() == (shift > 0.0));
    Eigen::Matrix3Xd rhs = Eigen::Matrix3Xd::Random(3, n);
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n);
    const Eigen::VectorXd exact = dense.partialPivLu().solve(b);
    solver.solve(rhs);
    // Direct solves without pivoting between nodes: round-off grows with the condition number and the
    // pivots' growth, so the tolerance is relative to cond(A) (cond ~ 10 positive, ~1e2-1e3 indefinite).
    const double cond = lambda.cwiseAbs().maxCoeff() / lambda.cwiseAbs().minCoeff();
    CHECK((Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n) - exact).norm() <
          1e-13 * cond * exact.norm());
  }
}

TEST_CASE("block solvers: a singular matrix is reported, not solved", "[cable][solver]") {
  const int n = 6;
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i + 1 < n; ++i)
    edges.emplace_back(i, i + 1);
  cable::BlockSystem a;
  a.resize(n, edges);
  for (auto& d : a.diagonal)
    d = Eigen::Matrix3d::Identity();
  a.diagonal[3](2, 2) = 0.0;  // a node with no stiffness nor mass along z
  cable::BlockSolver solver(n, edges);
  CHECK(solver.factorize(a).singular);
  Eigen::Matrix3Xd rhs = Eigen::Matrix3Xd::Ones(3, n);
  CHECK_THROWS(solver.solve(a, rhs));
}

TEST_CASE("chain solver eliminated from either end: the last node's block of the inverse is its pivot",
          "[cable][solver]") {
  // BlockSolver(n, edges, 0) eliminates from node n - 1 to node 0, so that node 0 (a body's border node)
  // comes last: the solve must not change, the last inverse pivot must be node 0's 3 x 3 block of A^-1, and
  // a right-hand side at node 0 alone must pass the forward sweep unchanged. Tridiagonal and banded,
  // definite and indefinite; references from a dense LU (cond ~ 10 to 1e3: tolerance 1e-13 cond).
  const int n = 20;
  std::vector<std::pair<int, int>> tridiagonal, band;
  for (int i = 0; i + 1 < n; ++i) {
    tridiagonal.emplace_back(i, i + 1);
    band.emplace_back(i, i + 1);
    if (i + 2 < n && i % 4 != 1) band.emplace_back(i, i + 2);
  }
  const double shift = GENERATE(12.0, -1.0);
  for (const auto& edges : {tridiagonal, band}) {
    const auto [a, dense] = random_system(n, edges, 5, shift);
    const Eigen::VectorXd lambda = testing::symmetric_eigenvalues(dense);
    const double cond = lambda.cwiseAbs().maxCoeff() / lambda.cwiseAbs().minCoeff();
    const Eigen::MatrixXd inverse = dense.partialPivLu().inverse();
    for (const int last : {0, n - 1}) {
      cable::BlockSolver solver(n, edges, last);
      REQUIRE(solver.eliminates_last(last));
      CHECK_FALSE(solver.eliminates_last(last == 0 ? n - 1 : 0));
      REQUIRE_FALSE(solver.factorize(a).singular);
      Eigen::Matrix3Xd rhs = Eigen::Matrix3Xd::Random(3, n);
      const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n);
      const Eigen::VectorXd exact = inverse * b;
      solver.solve(rhs);
      CHECK((Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n) - exact).norm() <
            1e-13 * cond * exact.norm());
      const Eigen::Matrix3d block = inverse.block<3, 3>(3 * last, 3 * last);
      CHECK((solver.last_inverse_pivot() - block).norm() < 1e-13 * cond * inverse.norm());
      Eigen::Matrix3Xd at_last = Eigen::Matrix3Xd::Zero(3, n);
      at_last.col(last) = Eigen::Vector3d(1.0, -2.0, 0.5);
      Eigen::Matrix3Xd swept = at_last;
      solver.forward(swept);
      CHECK(swept == at_last);
      solver.backward(swept);  // forward then backward: the solve
      Eigen::Matrix3Xd solved = at_last;
      solver.solve(solved);
      CHECK((swept - solved).norm() == 0.0);
    }
  }
}

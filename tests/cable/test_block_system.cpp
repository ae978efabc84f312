// SPDX-License-Identifier: MIT
// The node-block solvers against a dense solve: block-tridiagonal elimination on chains, sparse LDL^T
// where lines branch.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

#include "seacable/cable/block_system.hpp"

using namespace seacable;

namespace {

/// A random symmetric positive definite block system on n nodes with the given edges (mass-dominated, as
/// the Newton matrices are), and its dense form.
std::pair<cable::BlockSystem, Eigen::MatrixXd> random_system(int n, std::vector<std::pair<int, int>> edges,
                                                             unsigned seed) {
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
    a.diagonal[static_cast<std::size_t>(i)] = m * m.transpose() + 12.0 * Eigen::Matrix3d::Identity();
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

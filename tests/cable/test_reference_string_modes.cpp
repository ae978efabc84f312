// SPDX-License-Identifier: MIT
// Checks of the taut string's frequencies: the chain formula against the eigenvalues of the chain matrix,
// and the chain's convergence to the continuous string.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "reference/string_modes.hpp"
#include "support/dense_eigenvalues.hpp"

using Catch::Matchers::WithinRel;

TEST_CASE("string modes: the chain formula is the spectrum of the chain matrix", "[reference]") {
  const int segments = GENERATE(2, 3, 10, 64);
  const double length = 40.0, tension = 2.5e4, m = 7.2;
  const double l = length / segments, node_mass = m * l;
  // Interior nodes 1 .. N-1: m_node y'' = -(T / l) K y with K = tridiag(-1, 2, -1).
  const int n_free = segments - 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n_free, n_free);
  for (int i = 0; i < n_free; ++i) {
    A(i, i) = 2.0 * tension / (l * node_mass);
    if (i + 1 < n_free) A(i, i + 1) = A(i + 1, i) = -tension / (l * node_mass);
  }
  const Eigen::VectorXd lambda = seacable::testing::symmetric_eigenvalues(A);
  for (int n = 1; n <= n_free; ++n) {
    INFO("N " << segments << ", mode " << n);
    CHECK_THAT(seacable::reference::chain_frequency(n, segments, length, tension, m),
               WithinRel(std::sqrt(lambda(n - 1)), 1e-12));
  }
}

TEST_CASE("string modes: the chain converges to the string", "[reference]") {
  const double length = 40.0, tension = 2.5e4, m = 7.2;
  const int segments = GENERATE(50, 400);
  const double f1 = 1.0 / (2.0 * length) * std::sqrt(tension / m);  // f_1 = 1 / (2 L) sqrt(T / m)
  CHECK_THAT(seacable::reference::string_frequency(1, length, tension, m),
             WithinRel(2.0 * std::numbers::pi * f1, 1e-15));
  for (int n = 1; n <= 4; ++n) {
    const double exact = seacable::reference::string_frequency(n, length, tension, m);
    CHECK_THAT(exact, WithinRel(n * seacable::reference::string_frequency(1, length, tension, m), 1e-15));
    const double chain = seacable::reference::chain_frequency(n, segments, length, tension, m);
    const double x = n * std::numbers::pi / segments;
    INFO("mode " << n << ", N " << segments);
    // sin(x/2) / (x/2) = 1 - x^2 / 24 + x^4 / 1920 - ...
    CHECK_THAT(1.0 - chain / exact, WithinRel(x * x / 24.0 - std::pow(x, 4) / 1920.0, 1e-4));
  }
}

// SPDX-License-Identifier: MIT
// Checks of the hanging line's axial frequencies: the frequency equation, the spring-mass and Rayleigh
// limits, and the spectrum of the lumped-mass chain as it is refined.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "reference/axial_modes.hpp"
#include "support/dense_eigenvalues.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// First `count` frequencies of the lumped axial chain: N segments of stiffness EA / l, interior nodes of
/// mass m l, the top node fixed, the bottom node carrying m l / 2 + end_mass.
std::vector<double> chain_frequencies(double length, double m, double ea, double end_mass, int segments,
                                      int count) {
  const double l = length / segments, k = ea / l;
  Eigen::VectorXd mass = Eigen::VectorXd::Constant(segments, m * l);  // nodes 0 (bottom) .. N-1
  mass(0) = 0.5 * m * l + end_mass;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(segments, segments);
  for (int s = 0; s < segments; ++s) {  // segment s joins node s to node s + 1 (node N is the top)
    K(s, s) += k;
    if (s + 1 < segments) {
      K(s + 1, s + 1) += k;
      K(s, s + 1) -= k;
      K(s + 1, s) -= k;
    }
  }
  const Eigen::VectorXd d = mass.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = d.asDiagonal() * K * d.asDiagonal();
  const Eigen::VectorXd lambda = seacable::testing::symmetric_eigenvalues(A);
  std::vector<double> omega;
  for (int i = 0; i < count; ++i)
    omega.push_back(std::sqrt(lambda(i)));
  return omega;
}

}  // namespace

TEST_CASE("axial modes: the roots solve beta tan(beta) = m L / M in their intervals", "[reference]") {
  const double ratio = GENERATE(1e-8, 1e-3, 0.1, 1.0, 10.0, 1e3, 1e8);
  const auto roots = seacable::reference::axial_roots(ratio, 8);
  REQUIRE(roots.size() == 8);
  for (int i = 0; i < 8; ++i) {
    const double b = roots[i], n = i + 1;
    INFO("ratio " << ratio << ", n " << n << ", beta " << b);
    CHECK(b > (n - 1) * std::numbers::pi);
    CHECK(b < (n - 0.5) * std::numbers::pi);
    // The equation in its smooth form, to rounding of its terms.
    CHECK(std::abs(b * std::sin(b) - ratio * std::cos(b)) <= 1e-14 * (b + ratio));
  }
}

TEST_CASE("axial modes: a light line on a heavy mass is a spring-mass oscillator", "[reference]") {
  const double length = 100.0, m = 7.2, ea = 1.57e7;
  // beta^2 = alpha - alpha^2 / 3 + 4 alpha^3 / 45 + ... from the series of beta tan(beta); the spring-mass
  // frequency is sqrt(alpha) (relative error alpha / 6), Rayleigh's, with a third of the line's mass
  // added to M, sqrt(alpha / (1 + alpha / 3)) (relative error alpha^2 / 90).
  SECTION("spring-mass limit") {
    const double end_mass = 1e6 * m * length;  // alpha = 1e-6
    const double omega = seacable::reference::axial_frequencies(length, m, ea, end_mass, 1)[0];
    CHECK_THAT(omega, WithinRel(std::sqrt(ea / (length * end_mass)), 2e-7));
  }
  SECTION("Rayleigh's correction") {
    const double alpha = GENERATE(0.01, 0.001), end_mass = m * length / alpha;
    const double omega = seacable::reference::axial_frequencies(length, m, ea, end_mass, 1)[0];
    const double rayleigh = std::sqrt(ea / (length * (end_mass + m * length / 3.0)));
    CHECK_THAT((rayleigh - omega) / omega, WithinRel(alpha * alpha / 90.0, 0.01));
  }
  SECTION("Rayleigh's quotient bounds the first frequency from above") {
    const double alpha = GENERATE(0.1, 1.0, 10.0), end_mass = m * length / alpha;
    const double omega = seacable::reference::axial_frequencies(length, m, ea, end_mass, 1)[0];
    CHECK(omega < std::sqrt(ea / (length * (end_mass + m * length / 3.0))));
  }
  SECTION("no end mass: the fixed-free bar, (n - 1/2) pi c / L") {
    const auto omega = seacable::reference::axial_frequencies(length, m, ea, 0.0, 3);
    for (int n = 1; n <= 3; ++n)
      CHECK_THAT(omega[n - 1], WithinRel((n - 0.5) * std::numbers::pi * std::sqrt(ea / m) / length, 1e-15));
  }
}

TEST_CASE("axial modes: the lumped chain converges to them at second order", "[reference]") {
  // A wire rope: m 7.2 kg/m, EA 1.570e7 N, 100 m, with a 500 kg payload (and none).
  const double length = 100.0, m = 7.2, ea = 1.57e7;
  const double end_mass = GENERATE(500.0, 0.0);
  const auto exact = seacable::reference::axial_frequencies(length, m, ea, end_mass, 3);
  const auto coarse = chain_frequencies(length, m, ea, end_mass, 200, 3);
  const auto fine = chain_frequencies(length, m, ea, end_mass, 400, 3);
  for (int i = 0; i < 3; ++i) {
    INFO("end mass " << end_mass << ", mode " << i + 1 << ", exact " << exact[i] << ", chain " << fine[i]);
    const double e_coarse = coarse[i] - exact[i], e_fine = fine[i] - exact[i];
    CHECK(std::abs(e_fine) < 1e-4 * exact[i]);
    CHECK_THAT(e_coarse / e_fine, WithinAbs(4.0, 0.05));
    CHECK_THAT((4.0 * fine[i] - coarse[i]) / 3.0, WithinRel(exact[i], 1e-8));  // Richardson
  }
}

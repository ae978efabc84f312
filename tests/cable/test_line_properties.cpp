// SPDX-License-Identifier: MIT
// Discretisation properties against a published wet weight and the exact spectrum of the node chain.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>

#include "seacable/cable/line_properties.hpp"
#include "support/dense_eigenvalues.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// A single line hanging from a fixed top to a free payload, with the given line type.
model::Model hanging_line(double mass_per_length, double diameter, double ea, double length,
                          std::int64_t segments) {
  model::Model m;
  m.environment.water_depth = 2 * length;
  m.environment.water_density = 1025.0;
  m.environment.gravity = 9.81;
  m.line_types.push_back(
      {.name = "wire", .diameter = diameter, .mass_per_length = mass_per_length, .ea = ea, .mbl = 0.1 * ea});
  m.points.push_back({.name = "top", .kind = model::PointKind::fixed});
  m.points.push_back(
      {.name = "payload", .kind = model::PointKind::free, .position = {0, 0, -length}, .mass = 1e3});
  m.lines.push_back({.name = "l",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "top",
                     .length = length,
                     .segments = segments});
  return m;
}

/// Highest natural frequency of the lumped axial chain (nodes 0..N, node N fixed, node 0 free with half a
/// segment's mass), from the generalised eigenproblem K x = w^2 M x.
double chain_highest_frequency(double k, double node_mass, int segments) {
  const int n = segments;  // free nodes 0..N-1
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd m = Eigen::VectorXd::Constant(n, node_mass);
  m(0) = 0.5 * node_mass;
  for (int s = 0; s < segments; ++s) {  // segment s joins node s and s + 1
    K(s, s) += k;
    if (s + 1 < n) {
      K(s + 1, s + 1) += k;
      K(s, s + 1) -= k;
      K(s + 1, s) -= k;
    }
  }
  const Eigen::VectorXd inv_sqrt_m = m.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = inv_sqrt_m.asDiagonal() * K * inv_sqrt_m.asDiagonal();
  return std::sqrt(testing::symmetric_eigenvalues(A).maxCoeff());
}

}  // namespace

TEST_CASE("wet weight per length matches Mavrakos & Chatjigeorgiou (1997) Table 1", "[cable]") {
  // Table 1: m = 94.5 kg/m, d = 0.141 m, w = 770 N/m (rho 1025, g 9.81); the paper rounds to 3 figures.
  const auto m = hanging_line(94.5, 0.141, 1e9, 3000.0, 60);
  const auto p = cable::line_properties(m, m.lines[0]);
  CHECK_THAT(p.wet_weight_per_length, WithinRel(770.0, 5e-4));
  CHECK_THAT(p.wet_weight, WithinRel(770.0 * 3000.0, 5e-4));
  CHECK_THAT(p.segment_length, WithinRel(50.0, 1e-15));
}

TEST_CASE("the highest axial frequency bounds the chain's exact spectrum", "[cable]") {
  // Thesis Ch.3 Ex.5 wire (seed 000): m 7.2 kg/m, d 0.047 m, EA 1.570e7 N.
  const int segments = GENERATE(2, 10, 50);
  const auto m = hanging_line(7.2, 0.047, 1.570e7, 100.0, segments);
  const auto p = cable::line_properties(m, m.lines[0]);
  const double exact = chain_highest_frequency(p.segment_stiffness, 7.2 * p.segment_length, segments);
  INFO("segments " << segments << ", exact " << exact << ", bound " << p.highest_axial_frequency);
  // Gershgorin gives w^2 <= 4 k / m_node for every row of this chain, so the bound can never be low; the
  // alternating mode approaches it as cos(pi / 2N) (the fixed-free chain's top mode, 1 - O(1/N^2)).
  CHECK(exact <= p.highest_axial_frequency * (1 + 1e-12));
  CHECK(exact >= p.highest_axial_frequency * std::cos(3.14159265358979 / (2.0 * segments)) * (1 - 1e-9));
  // The explicit limit is the time the axial wave takes to cross one segment (CFL = 1).
  CHECK_THAT(p.explicit_step_limit, WithinRel(p.segment_length / p.axial_wave_speed, 1e-12));
}

TEST_CASE("the explicit step limit separates stable from unstable central differences", "[cable]") {
  const int segments = 20;
  const auto m = hanging_line(7.2, 0.047, 1.570e7, 100.0, segments);
  const auto p = cable::line_properties(m, m.lines[0]);
  const double k = p.segment_stiffness, node_mass = 7.2 * p.segment_length;
  // The alternating mode of an unbounded chain is the worst case: with x_j = (-1)^j a the spring force on
  // each node is -4 k a, so a'' = -(4 k / m) a: a single oscillator at the bound frequency. Central
  // differences (symplectic Euler) on it are stable exactly when dt < 2 / w.
  const auto grows = [&](double dt) {
    double a = 1.0, v = 0.0;
    for (int i = 0; i < 20000; ++i) {
      v += -4.0 * k / node_mass * a * dt;
      a += v * dt;
      if (std::abs(a) > 1e6) return true;
    }
    return false;
  };
  CHECK_FALSE(grows(0.99 * p.explicit_step_limit));
  CHECK(grows(1.01 * p.explicit_step_limit));
}

TEST_CASE("a tabulated line is limited by its stiffest slope", "[cable]") {
  auto m = hanging_line(7.2, 0.047, 0.0, 100.0, 10);
  m.line_types[0].tension_strain = {{0.0, 0.0}, {0.01, 1.0e5}, {0.02, 4.0e5}};
  m.line_types[0].mbl = 4.0e5;
  const auto p = cable::line_properties(m, m.lines[0]);
  CHECK_THAT(p.axial_stiffness, WithinRel(3.0e7, 1e-12));
  CHECK_THAT(p.breaking_strain, WithinRel(0.02, 1e-12));
  CHECK_THAT(cable::explicit_step_limit(m), WithinRel(p.explicit_step_limit, 1e-15));
}

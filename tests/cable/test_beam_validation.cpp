// SPDX-License-Identifier: MIT
// Bending against beam theory through the whole cable model (CableSystem loads, exact tangent, block
// solver, statics): a cantilever's tip deflection under an end load and the Euler buckling load of a
// pinned-pinned column, each converging to the closed form with the number of segments.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/cable/statics.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

// The acceptance: within 1 % of the closed form at converged segment counts.
constexpr double beam_theory_tolerance = 0.01;

/// A horizontal cantilever of length L = (N + 1/2) l, l = L / (N + 1/2), in still water at z = -10 m: its
/// first segment has both ends fixed (a line end is a pin; two fixed nodes clamp the hinge between them),
/// then N free segments to a tip body whose weight is the end load. The line is neutrally buoyant
/// (m = rho A), so the tip load is all there is.
cable::Discretisation cantilever(int segments, double length, double ei, double tip_mass) {
  const double l = length / (segments + 0.5), diameter = 0.1, rho = 1025.0;
  cable::Discretisation d;
  d.water_density = rho;
  d.gravity = 9.81;
  for (int i = 0; i <= segments + 1; ++i) {
    cable::Node n;
    n.kind = i <= 1 ? cable::NodeKind::fixed : cable::NodeKind::free;
    // The clamp (x = 0) is the middle of the fixed segment: see the deflection's derivation below.
    n.initial_position = Eigen::Vector3d((i - 0.5) * l, 0.0, -10.0);
    if (i == segments + 1) n.body_mass = tip_mass;
    d.nodes.push_back(n);
  }
  d.line_segments.resize(1);
  for (int s = 0; s <= segments; ++s) {
    cable::Segment seg;
    seg.a = s;
    seg.b = s + 1;
    seg.unstretched_length = l;
    seg.ea = 1e9;
    seg.ei = ei;
    seg.diameter = diameter;
    seg.mass_per_length = rho * (0.25 * std::numbers::pi * diameter * diameter);  // as the loads compute A
    d.line_segments[0].push_back(s);
    d.segments.push_back(seg);
  }
  d.motions.resize(d.nodes.size());
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    if (d.nodes[i].kind == cable::NodeKind::free) {
      d.nodes[i].free_index = d.free_count();
      d.free_nodes.push_back(static_cast<int>(i));
    }
  return d;
}

}  // namespace

TEST_CASE("beam validation: cantilever tip deflection under an end load, P L^3 / (3 EI)",
          "[cable][bending]") {
  // Euler-Bernoulli cantilever, small deflection: delta = P L^3 / (3 EI) (e.g. Timoshenko & Gere,
  // Mechanics of Materials, table of beam deflections). The lumped chain, exactly: the hinge at x_j carries
  // the moment EI theta_j / l = P (L - x_j) (statics of the part beyond it), the hinges sit at
  // x_j = (j - 1/2) l for j = 1..N, so with m = N + 1 - j, theta_j = P l^2 m / EI and
  //   delta_N = sum_j theta_j (L - x_j) = (P l^3 / EI) sum_m m^2 = (P l^3 / EI) N (N + 1) (2N + 1) / 6,
  //   delta_N / delta = N (N + 1) / (N + 1/2)^2 = 1 - 1 / (2N + 1)^2,
  // which is why the clamp is put at the middle of the fixed segment: that hinge stands for the beam from
  // x_1 - l/2 on. The load gives delta / L = 3.3e-3, so the elastica's geometric nonlinearity, relative
  // O((delta / L)^2) ~ 1e-5, and the axial strain, ~1e-9, are below the margin of 1e-4 on delta_N.
  constexpr double chain_tolerance = 1e-4;
  const double length = 10.0, ei = 1e4, tip_mass = 1.0 / 9.81;  // P = 1 N
  const double delta = 9.81 * tip_mass * length * length * length / (3.0 * ei);
  const waves::StillWater water;
  model::Environment environment;
  environment.water_depth = 100.0;
  double previous_error = 1.0;
  for (const int segments : {5, 10, 20, 40}) {
    cable::CableSystem system(cantilever(segments, length, ei, tip_mass), environment, water);
    const cable::StaticsResult s = cable::solve_statics(system);
    const double tip = -10.0 - s.x(2, system.free_count() - 1);
    const double chain = 1.0 - 1.0 / ((2.0 * segments + 1.0) * (2.0 * segments + 1.0));
    const double error = std::abs(tip / delta - 1.0);
    INFO("segments " << segments << ": tip deflection " << tip << " m, closed form " << delta << " m, error "
                     << 100.0 * error << " %, statics iterations " << s.iterations);
    CHECK_THAT(tip, WithinRel(delta * chain, chain_tolerance));
    CHECK(error < previous_error);  // converging with N, as 1 / (2N + 1)^2
    if (segments >= 10) CHECK(error < beam_theory_tolerance);
    previous_error = error;
  }
}

TEST_CASE("beam validation: Euler buckling load of a pinned-pinned column, pi^2 EI / L^2",
          "[cable][bending]") {
  // The column buckles where its tangent stiffness stops being positive definite: the compression P
  // whose geometric stiffness -(P / l)(I - t t^T) cancels the bending stiffness of the first mode. The
  // model's full tangent (segment and exact bending Hessian) is factorised by the block solver, whose
  // inertia says on which side of the load a compression lies; bisection on the end shortening finds it.
  // The chain's own buckling load: for the straight chain, K = (EI / (l0 l^2)) S^2 - (P / l) S with S the
  // Dirichlet second difference (eigenvalues 4 sin^2(n pi / 2N)), so
  //   P_N = EI 4 sin^2(pi / 2N) / (l0 l) = (pi^2 EI / L^2)(1 - pi^2 / (12 N^2) + ...),
  // l = l0 (1 - eps) at the buckling strain eps = P / EA ~ 1e-6 (EA large): the test checks P_N to 1e-5
  // (bisection to 1e-8 and the strain's 1e-6), and the convergence to Euler's load within 1 %.
  constexpr double chain_tolerance = 1e-5;
  const double length = 10.0, ei = 1e4, ea = 1e9;
  const double euler = std::numbers::pi * std::numbers::pi * ei / (length * length);
  const waves::StillWater water;
  double previous_error = 1.0;
  for (const int segments : {5, 10, 20, 40}) {
    const auto definite = [&](double shortening) {
      model::Model m;
      m.environment.water_depth = 100.0;
      m.environment.gravity = 0.0;
      m.line_types.push_back(
          {.name = "column", .diameter = 0.1, .mass_per_length = 10.0, .ea = ea, .ei = ei});
      m.points.push_back({.name = "a", .kind = model::PointKind::fixed, .position = {0, 0, 10}});
      m.points.push_back(
          {.name = "b", .kind = model::PointKind::fixed, .position = {length - shortening, 0, 10}});
      m.lines.push_back({.name = "column",
                         .line_type = "column",
                         .end_a = "a",
                         .end_b = "b",
                         .length = length,
                         .segments = segments});
      cable::CableSystem system(cable::discretise(m), m.environment, water);
      cable::Loads loads = system.make_loads();
      const Eigen::Matrix3Xd x = system.initial_positions();
      system.evaluate(0.0, x, Eigen::Matrix3Xd::Zero(3, x.cols()), true, loads);
      cable::BlockSolver solver(system.free_count(), system.edges());
      // At the buckling load itself the tangent is singular: on the boundary, not definite.
      return solver.factorize(loads.stiffness).positive_definite();
    };
    double lo = 0.0, hi = 2.0 * euler / ea * length;  // shortenings: straight and twice Euler's load
    REQUIRE(definite(lo));
    REQUIRE_FALSE(definite(hi));
    while (hi - lo > 1e-8 * hi) {
      const double mid = 0.5 * (lo + hi);
      (definite(mid) ? lo : hi) = mid;
    }
    const double eps = 0.5 * (lo + hi) / length, load = ea * eps;
    const double l0 = length / segments, l = l0 * (1.0 - eps);
    const double s1 = std::sin(0.5 * std::numbers::pi / segments);
    const double chain = ei * 4.0 * s1 * s1 / (l0 * l);
    const double error = std::abs(load / euler - 1.0);
    INFO("segments " << segments << ": buckling load " << load << " N, Euler " << euler << " N, error "
                     << 100.0 * error << " %");
    CHECK_THAT(load, WithinRel(chain, chain_tolerance));
    CHECK(error < previous_error);
    if (segments >= 10) CHECK(error < beam_theory_tolerance);
    previous_error = error;
  }
}

TEST_CASE("beam validation: a column pushed beyond buckling takes the post-buckled shape and load",
          "[cable][bending]") {
  // Statics from the straight guess with compression carried as a beam: a pinned-pinned column (L 10 m,
  // EI 1e6 N m^2, EA 1e9 N, 1 kg/m in air) whose ends are pushed together by Delta = 1 cm, 0.1 % of L.
  // The straight guess carries EA Delta / L = 1 MN, ten times Euler's load, so statics goes through the
  // continuation in EI. Small-amplitude post-buckling (the elastica to first order; e.g. Timoshenko &
  // Gere, Theory of Elastic Stability, 2.7): the shape is the first mode a sin(pi s / L), the shortening
  // the inextensible arc's Delta = (a pi / L)^2 L / 4, so a = (2 / pi) sqrt(Delta L), and the axial force
  // is Euler's P_E (1 + alpha^2 / 8) with alpha = pi a / L the end slope. The weight w (9.8 N/m) decides
  // the side and, as a load on the first mode, lowers the force: Galerkin on sin(pi s / L) gives
  // (P_E - P)(pi / L)^2 (L / 2) a = 2 w L / pi, so P = P_E - 4 w L^2 / (pi^3 a) (0.6 % of P_E). The arc is
  // shorter by the axial strain P / EA = 1e-4, a tenth of Delta / L, so the bending takes Delta - P L / EA
  // of the shortening. Left out: alpha^2 / 8 = 0.05 % and the chain's pi^2 / (12 N^2) = 0.05 % at 40
  // segments: within 1 % with margin.
  constexpr double post_buckling_tolerance = 0.01;
  const double length = 10.0, ei = 1e6, delta = 0.01;
  model::Model m;
  m.environment.water_depth = 100.0;
  m.line_types.push_back({.name = "column", .diameter = 0.05, .mass_per_length = 1.0, .ea = 1e9, .ei = ei});
  m.points.push_back({.name = "a", .kind = model::PointKind::fixed, .position = {0, 0, 10}});
  m.points.push_back({.name = "b", .kind = model::PointKind::fixed, .position = {length - delta, 0, 10}});
  m.lines.push_back({.name = "column",
                     .line_type = "column",
                     .end_a = "a",
                     .end_b = "b",
                     .length = length,
                     .segments = 40});
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  // The nodes weigh 2.45 N while EA / l = 4e9 N/m turns the positions' round-off (2e-15 m) into 8e-6 N of
  // residual: 1e-6 of the node weight is below that floor, 1e-4 is above it.
  const cable::StaticsResult s = cable::solve_statics(system, {.force_tolerance = 1e-4});
  const double amplitude = 10.0 - s.x.row(2).minCoeff();
  const double w = 1.0 * m.environment.gravity, pi = std::numbers::pi;
  const double euler =
      pi * pi * ei / (length * length) - 4.0 * w * length * length / (pi * pi * pi * amplitude);
  const double compression = -s.tension[20];  // the middle segment
  const double expected = 2.0 / pi * std::sqrt((delta - compression * length / 1e9) * length);
  INFO("midspan deflection " << amplitude << " m (closed form " << expected << " m), compression "
                             << compression << " N (closed form " << euler << " N), " << s.iterations
                             << " iterations");
  CHECK_THAT(amplitude, WithinRel(expected, post_buckling_tolerance));
  CHECK_THAT(compression, WithinRel(euler, post_buckling_tolerance));
}

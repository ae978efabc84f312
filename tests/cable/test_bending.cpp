// SPDX-License-Identifier: MIT
// Bending stiffness: forces against the energy, invariances, the tangent, and Euler-Bernoulli closed forms.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "seacable/cable/bending.hpp"
#include "seacable/cable/cable_system.hpp"
#include "seacable/waves/water_kinematics.hpp"
#include "support/dense_eigenvalues.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;
using cable::Discretisation;
using cable::Matrix3;

namespace {

// Central differences with step h on coordinates of O(1-10) m: truncation O(h^2) ~ 1e-12 and round-off
// ~ 2e-16 E / h ~ 1e-10 of the force scale, so 1e-6 of the largest entry leaves four orders of margin.
constexpr double fd_step = 1e-6;              // m
constexpr double fd_tolerance = 1e-6;         // of the largest force or stiffness entry
constexpr double roundoff_tolerance = 1e-10;  // exact identities, evaluated in double precision

/// A line of `segments` equal segments along x; its end nodes are fixed, or free with `ends_fixed` false.
Discretisation straight_line(int segments, double length, double ei, bool ends_fixed = true) {
  Discretisation d;
  for (int i = 0; i <= segments; ++i) {
    cable::Node n;
    if (ends_fixed && (i == 0 || i == segments)) n.kind = cable::NodeKind::fixed;
    n.initial_position = Eigen::Vector3d(length * i / segments, 0.0, 0.0);
    d.nodes.push_back(n);
  }
  d.line_segments.resize(1);
  for (int s = 0; s < segments; ++s) {
    cable::Segment seg;
    seg.a = s;
    seg.b = s + 1;
    seg.unstretched_length = length / segments;
    seg.ei = ei;
    d.line_segments[0].push_back(s);
    d.segments.push_back(seg);
  }
  return d;
}

void number_free_nodes(Discretisation& d) {
  d.free_nodes.clear();
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    d.nodes[i].free_index = d.nodes[i].kind == cable::NodeKind::free ? d.free_count() : -1;
    if (d.nodes[i].kind == cable::NodeKind::free) d.free_nodes.push_back(static_cast<int>(i));
  }
}

/// The block pattern as CableSystem builds it: one edge per segment with two free ends, then the hinges'.
struct Pattern {
  std::vector<std::pair<int, int>> edges;
  cable::BendingPattern bending;
};

Pattern pattern_of(const Discretisation& d) {
  Pattern p;
  for (const cable::Segment& s : d.segments) {
    const int fa = d.nodes[static_cast<std::size_t>(s.a)].free_index;
    const int fb = d.nodes[static_cast<std::size_t>(s.b)].free_index;
    p.bending.segment_edge.push_back(fa < 0 || fb < 0 ? -1 : static_cast<int>(p.edges.size()));
    if (fa >= 0 && fb >= 0) p.edges.emplace_back(std::min(fa, fb), std::max(fa, fb));
  }
  cable::add_hinge_edges(d, p.edges, p.bending);
  return p;
}

Eigen::Matrix3Xd initial_positions(const Discretisation& d) {
  Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(d.nodes.size()));
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    x.col(static_cast<Eigen::Index>(i)) = d.nodes[i].initial_position;
  return x;
}

cable::Loads bend(const Discretisation& d, const Eigen::Matrix3Xd& x, bool tangent) {
  const Pattern p = pattern_of(d);
  cable::Loads loads;
  loads.force = Eigen::Matrix3Xd::Zero(3, d.free_count());
  loads.stiffness.resize(d.free_count(), p.edges);
  cable::add_bending(d, x, p.bending, tangent, loads);
  return loads;
}

/// -dF/dx on the free coordinates (3 f + axis), by central differences of the bending force.
Eigen::MatrixXd fd_stiffness(const Discretisation& d, const Eigen::Matrix3Xd& x) {
  const int n = 3 * d.free_count();
  Eigen::MatrixXd k(n, n);
  for (int f = 0; f < d.free_count(); ++f)
    for (int a = 0; a < 3; ++a) {
      Eigen::Matrix3Xd xp = x, xm = x;
      xp(a, d.free_nodes[static_cast<std::size_t>(f)]) += fd_step;
      xm(a, d.free_nodes[static_cast<std::size_t>(f)]) -= fd_step;
      const Eigen::Matrix3Xd df = bend(d, xp, false).force - bend(d, xm, false).force;
      k.col(3 * f + a) = -df.reshaped() / (2.0 * fd_step);
    }
  return k;
}

Eigen::MatrixXd dense(const cable::BlockSystem& b) {
  const auto n = static_cast<Eigen::Index>(b.diagonal.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (Eigen::Index i = 0; i < n; ++i)
    m.block<3, 3>(3 * i, 3 * i) = b.diagonal[static_cast<std::size_t>(i)];
  for (std::size_t e = 0; e < b.edges.size(); ++e) {
    const auto [i, j] = b.edges[e];
    m.block<3, 3>(3 * i, 3 * j) = b.coupling[e];
    m.block<3, 3>(3 * j, 3 * i) = b.coupling[e].transpose();
  }
  return m;
}

/// Two lines in 3-D, curved and randomly perturbed: a fixed anchor, a wire-rope segment (ei = 0) inside
/// line 0, unequal segment lengths and stiffnesses, a free body joining the lines, a prescribed end.
Discretisation bent_system(Eigen::Matrix3Xd& x) {
  Discretisation d;
  const std::vector<double> ei0{1e4, 1e4, 2e4, 0.0, 1e4, 1e4}, ei1{3e4, 3e4, 3e4, 5e3};
  const int n_nodes = static_cast<int>(ei0.size() + ei1.size()) + 1;
  d.nodes.resize(static_cast<std::size_t>(n_nodes));
  d.nodes.front().kind = cable::NodeKind::fixed;
  d.nodes.back().kind = cable::NodeKind::prescribed;
  d.line_segments.resize(2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  x.resize(3, n_nodes);
  for (int i = 0; i < n_nodes; ++i)
    x.col(i) = Eigen::Vector3d(1.1 * i, 2.0 * std::sin(0.5 * i), 1.5 * std::cos(0.3 * i)) +
               Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  for (int s = 0; s + 1 < n_nodes; ++s) {
    cable::Segment seg;
    seg.a = s;
    seg.b = s + 1;
    seg.unstretched_length = 0.9 + 0.05 * s;
    const bool first = s < static_cast<int>(ei0.size());
    seg.ei = first ? ei0[static_cast<std::size_t>(s)] : ei1[static_cast<std::size_t>(s) - ei0.size()];
    d.line_segments[first ? 0 : 1].push_back(s);
    d.segments.push_back(seg);
  }
  number_free_nodes(d);
  return d;
}

}  // namespace

TEST_CASE("bending: the forces are minus the gradient of the bending energy", "[cable][bending]") {
  Eigen::Matrix3Xd x;
  const Discretisation d = bent_system(x);
  const Eigen::Matrix3Xd force = bend(d, x, false).force;
  REQUIRE(cable::bending_energy(d, x) > 0.0);
  const double scale = force.cwiseAbs().maxCoeff();
  for (int f = 0; f < d.free_count(); ++f)
    for (int a = 0; a < 3; ++a) {
      Eigen::Matrix3Xd xp = x, xm = x;
      xp(a, d.free_nodes[static_cast<std::size_t>(f)]) += fd_step;
      xm(a, d.free_nodes[static_cast<std::size_t>(f)]) -= fd_step;
      const double gradient = (cable::bending_energy(d, xp) - cable::bending_energy(d, xm)) / (2.0 * fd_step);
      INFO("free node " << f << ", axis " << a);
      CHECK_THAT(force(a, f), WithinAbs(-gradient, fd_tolerance * scale));
    }
}

TEST_CASE("bending: no force on a straight line, and invariance under rigid motions", "[cable][bending]") {
  SECTION("straight lines carry no bending force, at any spacing and direction") {
    Discretisation d = straight_line(7, 10.0, 1e4);
    number_free_nodes(d);
    Eigen::Matrix3Xd x = initial_positions(d);
    const Eigen::Vector3d dir = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      x.col(i) = Eigen::Vector3d(3, 1, -2) + (1.3 * i + 0.1 * i * i) * dir;
    // Energy scale EI / l and force scale EI / l^2, both ~ 1e4: what is left is round-off in the tangents.
    CHECK(cable::bending_energy(d, x) < roundoff_tolerance * 1e4);
    CHECK(bend(d, x, false).force.cwiseAbs().maxCoeff() < roundoff_tolerance * 1e4);
  }
  SECTION("a wire rope segment is a hinge: a kink next to it has no energy") {
    Discretisation d = straight_line(4, 4.0, 1e4);
    d.segments[2].ei = 0.0;
    number_free_nodes(d);
    Eigen::Matrix3Xd x = initial_positions(d);
    x.col(3) += Eigen::Vector3d(0.0, 0.4, 0.0);  // bends nodes 2 and 3 only, both next to segment 2
    x.col(4) += Eigen::Vector3d(0.0, 0.8, 0.0);
    CHECK(cable::bending_energy(d, x) == 0.0);
    CHECK(bend(d, x, false).force.isZero());
  }
  SECTION("rotating and translating the line rotates the forces and keeps the energy") {
    Discretisation d = straight_line(6, 6.0, 2e4, false);
    number_free_nodes(d);
    Eigen::Matrix3Xd x = initial_positions(d);
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      x.col(i) += Eigen::Vector3d(0.0, 0.3 * std::sin(1.1 * i), 0.2 * i * i / 6.0);
    const Matrix3 r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Matrix3Xd moved = (r * x).colwise() + Eigen::Vector3d(5, -3, 2);
    CHECK_THAT(cable::bending_energy(d, moved), WithinRel(cable::bending_energy(d, x), roundoff_tolerance));
    const Eigen::Matrix3Xd f = bend(d, x, false).force, f_moved = bend(d, moved, false).force;
    const double scale = f.cwiseAbs().maxCoeff();
    CHECK((f_moved - r * f).cwiseAbs().maxCoeff() < roundoff_tolerance * scale);
    // Internal forces of a free line: no net force and no net moment (the two invariances, differentiated).
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      moment += x.col(i).cross(f.col(i));
    CHECK(f.rowwise().sum().norm() < roundoff_tolerance * scale);
    CHECK(moment.norm() < roundoff_tolerance * scale * 6.0);
  }
}

TEST_CASE("bending: kappa = 2 sin(theta / 2) / l is exact on a circular arc", "[cable][bending]") {
  // Nodes on a circle of radius R spaced by chord l turn by theta with l = 2 R sin(theta / 2), so every
  // hinge has kappa = 1 / R and energy EI l / (2 R^2).
  const int segments = 12;
  const double radius = 3.0, ei = 5e3, step = 0.4;  // step: angle subtended by a segment [rad]
  Discretisation d = straight_line(segments, 1.0, ei);
  number_free_nodes(d);
  const double chord = 2.0 * radius * std::sin(0.5 * step);
  Eigen::Matrix3Xd x(3, segments + 1);
  for (int i = 0; i <= segments; ++i)
    x.col(i) = radius * Eigen::Vector3d(std::cos(step * i), std::sin(step * i), 0.0);
  for (auto& s : d.segments)
    s.unstretched_length = chord;
  CHECK_THAT(cable::bending_energy(d, x),
             WithinRel((segments - 1) * ei * chord / (2.0 * radius * radius), roundoff_tolerance));
}

TEST_CASE("bending: the tangent is the exact Hessian, second-neighbour blocks included", "[cable][bending]") {
  Eigen::Matrix3Xd x;
  const Discretisation d = bent_system(x);
  const cable::Loads loads = bend(d, x, true);
  const Eigen::MatrixXd exact = fd_stiffness(d, x);
  const double scale = exact.cwiseAbs().maxCoeff();
  const cable::BlockSystem& k = loads.stiffness;
  // Every block, on the pattern or off it (where the exact Hessian must then vanish), is the exact one.
  CHECK((dense(k) - exact).cwiseAbs().maxCoeff() < fd_tolerance * scale);
  // Hinges (node numbers): 1, 2, 5 on line 0 (3 and 4 touch its wire segment), 7, 8, 9 on line 1. Hinge 1
  // borders the anchor and hinge 9 the prescribed end, so the (i-1, i+1) edges are (1, 3), (4, 6), (6, 8),
  // (7, 9) in node numbers: four beyond the 8 edges of segments with two free ends, each with a nonzero
  // block.
  REQUIRE(k.edges.size() == 12);
  for (std::size_t e = 8; e < k.edges.size(); ++e) {
    INFO("edge " << k.edges[e].first << "-" << k.edges[e].second);
    CHECK(k.edges[e].second - k.edges[e].first == 2);
    CHECK(k.coupling[e].cwiseAbs().maxCoeff() > 1e-3 * scale);
  }
}

TEST_CASE("bending: the tangent of a straight line without tension is positive definite",
          "[cable][bending]") {
  // The exact Hessian of a straight pinned-pinned chain has the transverse stiffness (EI / l^3)
  // (2 - 2 cos k l)^2 > 0 for every mode; dropping the (i-1, i+1) blocks would leave (EI / l^3)
  // (6 - 8 cos k l) < 0 for smooth ones. The smallest is that of mode 1, k l = pi / N: hinge energies
  // (EI / (2 l)) |t2 - t1|^2 = (EI / (2 l^3)) (y_{i+1} - 2 y_i + y_{i-1})^2 make K = (EI / l^3) S^2 with S
  // the Dirichlet second difference, whose eigenvalues are 2 - 2 cos(n pi / N).
  const int segments = 40;
  const double length = 10.0, ei = 1e4, l = length / segments;
  Discretisation d = straight_line(segments, length, ei);
  number_free_nodes(d);
  const Eigen::MatrixXd k = dense(bend(d, initial_positions(d), true).stiffness);
  // Only the transverse coordinates have bending stiffness; the axial ones are zero here.
  Eigen::MatrixXd transverse(2 * (segments - 1), 2 * (segments - 1));
  for (int i = 0; i < segments - 1; ++i)
    for (int j = 0; j < segments - 1; ++j)
      transverse.block<2, 2>(2 * i, 2 * j) = k.block<2, 2>(3 * i + 1, 3 * j + 1);
  const double lowest = testing::symmetric_eigenvalues(transverse).minCoeff();
  const double s1 = 2.0 - 2.0 * std::cos(std::numbers::pi / segments);
  CHECK_THAT(lowest, WithinRel(ei / (l * l * l) * s1 * s1, roundoff_tolerance * 1e3));
}

TEST_CASE("bending: simply supported beam under a midspan load, delta = F L^3 / (48 EI)",
          "[cable][bending]") {
  // Euler-Bernoulli (e.g. Timoshenko & Gere, Mechanics of Materials, table of beam deflections), linearised
  // about the straight line. The lumped chain's second differences are exact for the piecewise-cubic
  // deflection except at the load, where y''' jumps by F / EI: there they are off by F l^3 / (6 EI), and the
  // discrete Green's function of the second difference at midspan is N / 4, so
  // delta_N = delta + F l^3 N / (24 EI) = delta (1 + 2 / N^2).
  const int segments = GENERATE(10, 40);
  const double length = 10.0, ei = 1e4, load = 10.0;
  Discretisation d = straight_line(segments, length, ei);
  number_free_nodes(d);
  const Eigen::MatrixXd k = fd_stiffness(d, initial_positions(d));
  const int n = segments - 1, mid = segments / 2 - 1;  // free index of the midspan node
  Eigen::MatrixXd kyy(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      kyy(i, j) = k(3 * i + 1, 3 * j + 1);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  f(mid) = load;
  const Eigen::VectorXd y = kyy.ldlt().solve(f);
  const double delta = load * length * length * length / (48.0 * ei);
  const double discretisation = 2.0 / (segments * segments);
  INFO("segments " << segments);
  CHECK_THAT(y(mid), WithinRel(delta * (1.0 + discretisation), fd_tolerance));
  CHECK_THAT(y(mid), WithinRel(delta, discretisation + fd_tolerance));
}

TEST_CASE("bending: pinned-pinned frequencies of a tensioned beam, omega = k sqrt(T/m + (EI/m) k^2)",
          "[cable][bending]") {
  // seed-000 digest 2.8: dispersion omega = k sqrt(T / mu + (EI / mu) k^2); pinned-pinned modes are
  // sin(n pi s / L), so k_n = n pi / L. With T = 0 this is the beam's omega_n = (n pi / L)^2 sqrt(EI / m).
  // The string part comes from CableSystem (its line has ei = 0), the bending part from add_bending.
  const double strain = GENERATE(0.0, 1e-4);
  const int segments = 40;
  const double length = 40.0, ei = 2.5e5;  // EI k_1^2 ~ T for strain 1e-4: both terms count
  const double span = length * (1.0 + strain);
  model::Model m;
  m.environment.gravity = 0.0;
  m.line_types.push_back(
      {.name = "wire", .diameter = 0.047, .mass_per_length = 7.2, .ea = 1.57e7, .ca_normal = 0});
  m.points.push_back({.name = "a", .kind = model::PointKind::fixed, .position = {0, 0, 10}});
  m.points.push_back({.name = "b", .kind = model::PointKind::fixed, .position = {span, 0, 10}});
  m.lines.push_back({.name = "beam",
                     .line_type = "wire",
                     .end_a = "a",
                     .end_b = "b",
                     .length = length,
                     .segments = segments});
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  m.line_types[0].ei = ei;
  Discretisation bending = cable::discretise(m);
  const Pattern p = pattern_of(bending);

  // Transverse (y) force of both parts at free positions x.
  const Eigen::Matrix3Xd x0 = system.initial_positions();
  cable::Loads loads = system.make_loads();
  auto lateral = [&](const Eigen::Matrix3Xd& x) {
    system.evaluate(0.0, x, Eigen::Matrix3Xd::Zero(3, x.cols()), false, loads);
    Eigen::Matrix3Xd all = initial_positions(bending);
    for (int f = 0; f < bending.free_count(); ++f)
      all.col(bending.free_nodes[static_cast<std::size_t>(f)]) = x.col(f);
    cable::Loads b;
    b.force = Eigen::Matrix3Xd::Zero(3, bending.free_count());
    cable::add_bending(bending, all, p.bending, false, b);
    return Eigen::VectorXd((loads.force + b.force).row(1).transpose());
  };
  const int n = system.free_count();
  Eigen::MatrixXd k(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::Matrix3Xd xp = x0, xm = x0;
    xp(1, j) += fd_step;
    xm(1, j) -= fd_step;
    k.col(j) = -(lateral(xp) - lateral(xm)) / (2.0 * fd_step);
  }
  lateral(x0);
  const double node_mass = loads.mass[0](1, 1);  // m l0, the same at every interior node
  const Eigen::VectorXd lambda = testing::symmetric_eigenvalues(0.5 * (k + k.transpose()) / node_mass);

  const double l0 = length / segments, ls = span / segments, mu = 7.2;
  const double tension = 1.57e7 * strain;
  for (int mode = 1; mode <= 3; ++mode) {
    const double xk = mode * std::numbers::pi / segments;  // k l
    const double s2 = std::pow(std::sin(0.5 * xk), 2);
    // The chain: string T / l_s (4 sin^2(kl/2)) and hinges EI / (l0 l_s^2) (16 sin^4(kl/2)), on m l0.
    const double chain =
        std::sqrt((tension / ls * 4.0 * s2 + ei / (l0 * ls * ls) * 16.0 * s2 * s2) / (mu * l0));
    const double wavenumber = mode * std::numbers::pi / span;
    const double continuum = wavenumber * std::sqrt(tension / mu + ei / mu * wavenumber * wavenumber);
    const double omega = std::sqrt(lambda(mode - 1));
    INFO("strain " << strain << ", mode " << mode);
    CHECK_THAT(omega, WithinRel(chain, fd_tolerance));
    // Discretisation error: 4 sin^2(x/2) / x^2 = 1 - x^2 / 12 on the string, (2 sin(x/2) / x)^4 = 1 - x^2 / 6
    // on the beam, so omega is low by at most x^2 / 12 (4.6e-3 at mode 3); the strain changes the mass per
    // stretched length and the bending lengths by 1e-4.
    CHECK_THAT(omega, WithinRel(continuum, xk * xk / 12.0 + 2.0 * strain + fd_tolerance));
  }
}

// SPDX-License-Identifier: MIT
// Natural frequencies of the linearised line against the closed forms of a taut string, a hanging chain
// and a hanging line with an end mass.
#include <boost/math/special_functions/bessel.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "../cable/cable_test_support.hpp"
#include "../cable/reference/axial_modes.hpp"
#include "seacable/frequency/modes.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

using std::numbers::pi;

/// The modes of `m` whose axial share is below (transverse) or above (axial) one half, in order.
std::vector<double> omegas(const std::vector<frequency::Mode>& modes, bool axial) {
  std::vector<double> out;
  for (const auto& md : modes)
    if ((md.axial_share > 0.5) == axial) out.push_back(md.omega);
  return out;
}

/// A line of `length` hanging in air from a fixed point, with a free end body of `end_mass` at its foot.
model::Model hanging_line(double length, double ea, double end_mass, std::int64_t segments) {
  model::Model m;
  m.environment.water_depth = 100.0;
  auto type = testing::wire();
  type.ea = ea;
  m.line_types.push_back(type);
  m.points.push_back({.name = "top", .kind = model::PointKind::fixed, .position = {0, 0, length + 20}});
  m.points.push_back(
      {.name = "foot", .kind = model::PointKind::free, .position = {0, 0, 20}, .mass = end_mass});
  m.lines.push_back({.name = "line",
                     .line_type = "wire",
                     .end_a = "foot",
                     .end_b = "top",
                     .length = length,
                     .segments = segments});
  return m;
}

}  // namespace

TEST_CASE("modes: a taut string's out-of-plane frequencies are n / (2 L) sqrt(T / m)", "[frequency]") {
  // 100 m span in air at 1 % strain: the sag under gravity is 0.56 m, which leaves the modes across the
  // plane of the sag at n pi / L sqrt(H / m) (Irvine 1981, ch. 3: shallow sag), H the tension at mid-span.
  const double span = 100.0, unstretched = span / 1.01;
  auto model = testing::taut_string(span, unstretched, 100);
  model.environment.gravity = 9.80665;
  const auto lm = frequency::linearise(model);
  const double tension = lm.statics.tension[50];
  const double mass = testing::wire().mass_per_length * unstretched / span;
  std::vector<double> across;
  for (const auto& md : frequency::natural_modes(lm, {.count = 12}))
    if (md.shape.row(1).squaredNorm() > 0.9 * md.shape.squaredNorm()) across.push_back(md.omega);
  REQUIRE(across.size() >= 3);
  for (int n = 1; n <= 3; ++n) {
    const double exact = n * pi / span * std::sqrt(tension / mass);
    // The 100-node chain's frequency is 2 sqrt(T / (m l^2)) sin(n pi / 2N), low by (n pi / N)^2 / 24 =
    // 3.7e-4 at n = 3 (measured 1.7e-5, 1.6e-4, 3.6e-4): 1e-3 holds them with a margin of 2.7.
    INFO("mode " << n << ": " << across[static_cast<std::size_t>(n - 1)] << " against " << exact);
    CHECK_THAT(across[static_cast<std::size_t>(n - 1)], WithinRel(exact, 1e-3));
  }
}

TEST_CASE("modes: a hanging chain with a free lower end, omega_n = (j_0,n / 2) sqrt(g / L)", "[frequency]") {
  // Stiff in extension (EA x 10) so that the stretch, which the inextensible theory leaves out, is 5e-5;
  // a foot body of 1 g only closes the line.
  const double length = 100.0, g = 9.80665;
  const auto lm = frequency::linearise(hanging_line(length, 1.57e8, 1e-3, 200));
  const auto transverse = omegas(frequency::natural_modes(lm, {.count = 12}), false);
  REQUIRE(transverse.size() >= 6);
  for (int n = 1; n <= 3; ++n) {
    const double exact = 0.5 * boost::math::cyl_bessel_j_zero(0.0, n) * std::sqrt(g / length);
    INFO("mode " << n << ": " << transverse[static_cast<std::size_t>(2 * (n - 1))] << " against " << exact);
    // Measured 2e-5, 1.0e-4, 3.8e-4 for n = 1..3 on 200 segments (the lumping's O(1 / N^2)): 1e-3 holds
    // them with a margin of 2.5, inside the 0.5 %.
    for (int plane = 0; plane < 2; ++plane)
      CHECK_THAT(transverse[static_cast<std::size_t>(2 * (n - 1) + plane)], WithinRel(exact, 1e-3));
  }
}

TEST_CASE("modes: the axial modes of a hanging line with an end mass solve beta tan beta = m L / M",
          "[frequency]") {
  const double length = 100.0, ea = 1.57e7, m = 7.2, end_mass = 2000.0;
  const auto lm = frequency::linearise(hanging_line(length, ea, end_mass, 100));
  const auto axial = omegas(frequency::natural_modes(lm, {.count = 300}), true);
  const auto exact = reference::axial_frequencies(length, m, ea, end_mass, 3);
  REQUIRE(axial.size() >= 3);
  for (int n = 0; n < 3; ++n) {
    INFO("mode " << n + 1 << ": " << axial[static_cast<std::size_t>(n)] << " against "
                 << exact[static_cast<std::size_t>(n)]);
    // Measured 2e-6, 4.6e-5, 1.7e-4 on 100 segments: 1e-3 with a margin of 5.
    CHECK_THAT(axial[static_cast<std::size_t>(n)], WithinRel(exact[static_cast<std::size_t>(n)], 1e-3));
  }
}

TEST_CASE("modes: Irvine's first symmetric in-plane mode of a sagging cable", "[frequency]") {
  // A 100 m span of wire in air sagging about 2.6 m (d / L = 0.026): lambda^2 near 20, between the taut
  // string (lambda^2 -> 0, omega-bar = 3 pi) and the crossover (4 pi^2) where the symmetric mode meets the
  // antisymmetric one. Irvine (1981) ch. 3: tan(w/2) = w/2 - (4 / lambda^2) (w/2)^3, w = omega L sqrt(m/H),
  // lambda^2 = (m g L / H)^2 L / (H L_e / EA), L_e = L (1 + 8 (d/L)^2).
  const double span = 100.0, g = 9.80665;
  auto model = testing::taut_string(span, 99.96, 200);
  model.environment.gravity = g;
  const auto lm = frequency::linearise(model);
  const auto& x = lm.positions;
  const Eigen::Index mid = x.cols() / 2;
  const double sag = x(2, 0) - x(2, mid);
  const Eigen::Vector3d end_dir = (x.col(1) - x.col(0)).normalized();
  const double h = lm.statics.tension[0] * end_dir.x();  // the horizontal tension, constant along the span
  const double m =
      testing::wire().mass_per_length * 99.96 / (span * (1.0 + 8.0 / 3.0 * std::pow(sag / span, 2)));
  const double le = span * (1.0 + 8.0 * std::pow(sag / span, 2));
  const double lambda2 = std::pow(m * g * span / h, 2) * span / (h * le / testing::wire().ea);
  REQUIRE(lambda2 > 5.0);
  REQUIRE(lambda2 < 4.0 * pi * pi);
  const auto f = [&](double w) { return std::tan(0.5 * w) - 0.5 * w + 4.0 / lambda2 * std::pow(0.5 * w, 3); };
  double lo = pi + 1e-9, hi = 2.0 * pi;  // f(lo) -> -inf, f(2 pi) > 0 below the crossover
  for (int it = 0; it < 200; ++it)
    (f(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double exact = 0.5 * (lo + hi) / span * std::sqrt(h / m);
  // The first in-plane mode whose mid-span node moves vertically (symmetric about mid-span).
  double found = 0.0;
  for (const auto& md : frequency::natural_modes(lm, {.count = 12})) {
    const bool in_plane = md.shape.row(1).squaredNorm() < 1e-6 * md.shape.squaredNorm();
    const int f_mid = lm.discretisation.nodes[static_cast<std::size_t>(mid)].free_index;
    if (in_plane && std::abs(md.shape(2, f_mid)) > 0.3 * md.shape.row(2).cwiseAbs().maxCoeff()) {
      found = md.omega;
      break;
    }
  }
  INFO("lambda^2 " << lambda2 << ", sag " << sag << " m, H " << h << " N: " << found << " against " << exact);
  // Measured 3.2e-4 at lambda^2 = 19.5 on 200 segments (the theory's own error is O((d/L)^2), 7e-4 here):
  // 1e-3 holds it with a margin of 3, inside the 0.5 %.
  CHECK_THAT(found, WithinRel(exact, 1e-3));
}

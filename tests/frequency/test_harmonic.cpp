// SPDX-License-Identifier: MIT
// The harmonic response of the linearised line against the time domain on the same model, and the
// equivalent linearisation of drag against its closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>
#include <tuple>

#include "../cable/cable_test_support.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/frequency/drag_linearisation.hpp"
#include "seacable/frequency/harmonic_response.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

using std::numbers::pi;

/// A payload lifted on 100 m of wire from a crane tip heaving with `amplitude` at `period`.
model::Model heaved_lift(double amplitude, double period, double drag_area) {
  model::Model m;
  m.environment.water_depth = 300.0;
  m.line_types.push_back(testing::wire(1.2, 0.008));
  m.points.push_back({.name = "tip",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, 5},
                      .motion = model::RegularMotion{.amplitude = {0, 0, amplitude}, .period = period}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -95},
                      .mass = 2000.0,
                      .volume = 0.2,
                      .added_mass = {1000, 1000, 1000},
                      .drag_area = {drag_area, drag_area, drag_area}});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "tip",
                     .length = 100.0,
                     .segments = 20});
  m.simulation = {.duration = 24.0 + 6.0 * period,
                  .integrator = model::Integrator::implicit,
                  .ramp = 12.0,
                  .output_interval = period / 100.0};
  return m;
}

/// The first harmonic amplitude of a sampled signal over its last `periods` whole periods.
double first_harmonic(const std::vector<double>& t, const std::vector<double>& y, double period,
                      int periods) {
  const double omega = 2.0 * pi / period, start = t.back() - periods * period;
  std::complex<double> sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {  // the last sample repeats the first of the window
    if (t[k] < start - 1e-9) continue;
    sum += y[k] * std::exp(std::complex<double>(0.0, -omega * t[k]));
    ++n;
  }
  return 2.0 * std::abs(sum) / n;
}

}  // namespace

TEST_CASE("drag linearisation: the harmonic and Gaussian closed forms", "[frequency]") {
  using frequency::harmonic_drag_damping, frequency::stochastic_drag_damping;
  // Without current the fundamental of |a cos| a cos is (8 / 3 pi) a^2 cos (Krolikowski & Gay 1980).
  CHECK_THAT(harmonic_drag_damping(0.0, 2.0), WithinRel(16.0 / (3.0 * pi), 1e-14));
  // The quadrature against that closed form, with a current too small to matter (1e-9 of the amplitude),
  // and against the tangent 2 U when the current dominates (|w| w = w^2 when w never changes sign: b1 =
  // 2 U a exactly).
  CHECK_THAT(harmonic_drag_damping(1e-9, 1.0), WithinRel(8.0 / (3.0 * pi), 1e-7));
  CHECK_THAT(harmonic_drag_damping(3.0, 1.0), WithinRel(6.0, 1e-12));
  // Borgman: sqrt(8 / pi) sigma without current; 2 |U| when sigma -> 0.
  CHECK_THAT(stochastic_drag_damping(0.0, 0.5), WithinRel(std::sqrt(8.0 / pi) * 0.5, 1e-14));
  CHECK_THAT(stochastic_drag_damping(-2.0, 1e-3), WithinRel(4.0, 1e-12));
}

TEST_CASE("harmonic response: top tension amplitude against the time domain", "[frequency]") {
  // Inertia-dominated (no payload drag, 5 cm heave) and drag-dominated (20 m^2 of payload drag, 0.5 m
  // heave: the drag's fundamental, 2.4 kN, is 1.3 times the inertia's 1.8 kN) at 6 s, well below the axial
  // resonance (0.9 s). Measured 5e-4 and 7.6e-3 (the drag's higher harmonics feed back on the motion);
  // the tolerances hold them with a margin of 2 to 4, inside the 2 % at low frequency.
  const auto [amplitude, drag_area, tolerance] =
      GENERATE(std::tuple{0.05, 0.0, 2e-3}, std::tuple{0.5, 20.0, 1.5e-2});
  const double period = 6.0, omega = 2.0 * pi / period;
  const auto m = heaved_lift(amplitude, period, drag_area);
  const auto lm = frequency::linearise(m);
  frequency::HarmonicSolver solver(lm);
  const auto fd = solver.solve(omega, {{0, Eigen::Vector3cd(0, 0, amplitude)}});
  REQUIRE(fd.converged);
  const auto td = cable::simulate(m, waves::StillWater{});
  REQUIRE(td.status == cable::RunStatus::ok);
  const double td_amplitude = first_harmonic(td.series.time, td.series.top_tension, period, 4);
  INFO("frequency domain " << std::abs(fd.top_tension) << " N, time domain " << td_amplitude << " N, "
                           << fd.iterations << " drag iterations");
  CHECK_THAT(std::abs(fd.top_tension), WithinRel(td_amplitude, tolerance));
}

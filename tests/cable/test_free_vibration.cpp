// SPDX-License-Identifier: MIT
// Free vibration of a taut string: transverse natural frequencies against n/(2L) sqrt(T/m), and energy
// conservation of both integrators without damping, drag or seabed (issue 3, validations 4 and 5).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <tuple>

#include "cable_test_support.hpp"
#include "seacable/cable/line_properties.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

// Issue 3 asked for 1 % with 40 segments (validation 4) and a drift under 0.1 % over 100 periods
// (validation 5): the specification. The tolerances below are what the tests measure plus a margin.
constexpr double frequency_specification = 0.01, energy_specification = 1e-3;
// Energy drift over 100 periods, measured: -9.4e-6 for the explicit scheme (a symplectic scheme's energy
// oscillates without drifting; what is left is the tenths' means not quite averaging the oscillation out)
// and -1.5e-9 for the trapezoidal rule (exact for the linear part; Newton's 1e-9 tolerance per step).
// About 3 and 7 times those.
constexpr double explicit_energy_tolerance = 3e-5, trapezoidal_energy_tolerance = 1e-8;
static_assert(explicit_energy_tolerance < energy_specification);

/// The lumped string's frequency error for mode n of N segments, derived: the chain's modes are
/// 2 N / L sqrt(T / m) sin(n pi / 2 N), below the continuum's by (n pi / 2 N)^2 / 6; the trapezoidal rule
/// at 200 steps per period lowers them by a further (2 pi / 200)^2 / 12.
double lumped_string_error(int mode, int segments) {
  const double x = mode * std::numbers::pi / (2.0 * segments), w_dt = 2.0 * std::numbers::pi / 200.0;
  return x * x / 6.0 + w_dt * w_dt / 12.0;
}

struct Vibration {
  std::vector<double> time, probe, energy;
};

/// Releases the string from rest in the shape of transverse mode n (amplitude `amplitude` m, in y) and
/// records the y of the node nearest the first antinode, and the energy.
Vibration release(const model::Model& m, int mode, double amplitude, cable::Integrator& integrator,
                  cable::CableSystem& system, double dt, double duration) {
  const double span = m.points[1].position.x();
  cable::MotionState s{0.0, system.initial_positions(), Eigen::Matrix3Xd::Zero(3, system.free_count()),
                       Eigen::Matrix3Xd::Zero(3, system.free_count())};
  for (int f = 0; f < system.free_count(); ++f)
    s.x(1, f) = amplitude * std::sin(mode * std::numbers::pi * s.x(0, f) / span);
  const int probe = (system.free_count() + 1) / (2 * mode) - 1;
  cable::Loads loads = system.make_loads();
  Vibration v;
  const auto steps = static_cast<long>(std::llround(duration / dt));
  for (long k = 0; k <= steps; ++k) {
    if (k > 0) integrator.step(system, s, dt, loads);
    v.time.push_back(s.t);
    v.probe.push_back(s.x(1, probe));
    if (k % 10 == 0) v.energy.push_back(system.energy(s.x, s.v));
  }
  return v;
}

}  // namespace

TEST_CASE("taut string: first three transverse frequencies within 1 % of n/(2L) sqrt(T/m)",
          "[cable][dynamics]") {
  const double span = 100.0, unstretched = 99.0;  // 1 % strain: T = EA * 0.0101 = 158.6 kN
  const model::Model m = testing::taut_string(span, unstretched, 40);
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const double tension = 1.57e7 * (span / unstretched - 1.0);
  const double mass_per_metre = 7.2 * unstretched / span;  // of the stretched string
  const int mode = GENERATE(1, 2, 3);
  const double exact = mode * std::numbers::pi / span * std::sqrt(tension / mass_per_metre);  // rad/s
  cable::GeneralisedAlpha integrator(system, 1.0);
  const double dt = 2.0 * std::numbers::pi / exact / 200.0;
  const auto v = release(m, mode, 0.05, integrator, system, dt, 20.0 * 2.0 * std::numbers::pi / exact);
  // Measured: -3.2e-4, -1.02e-3, -2.19e-3 for modes 1-3, against -3.4e-4, -1.11e-3, -2.39e-3 derived:
  // the chain is softer than the string, and by 0.9 to 0.95 of the derived error; 1.5 times it is allowed.
  const double expected_error = lumped_string_error(mode, 40);
  REQUIRE(1.5 * expected_error < frequency_specification);
  const double measured = testing::crossing_frequency(v.time, v.probe);
  INFO("mode " << mode << ": exact " << exact << " rad/s, measured " << measured << " rad/s, derived error "
               << expected_error);
  CHECK(measured < exact);
  CHECK_THAT(measured, WithinRel(exact, 1.5 * expected_error));
}

TEST_CASE("energy is conserved over 100 periods by both integrators", "[cable][dynamics][slow]") {
  const model::Model m = testing::taut_string(100.0, 99.0, 20);
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const double period = 2.0 * 100.0 / std::sqrt(1.57e7 * (100.0 / 99.0 - 1.0) / (7.2 * 0.99));
  const double equilibrium =
      system.energy(system.initial_positions(), Eigen::Matrix3Xd::Zero(3, system.free_count()));
  cable::SymplecticEuler explicit_scheme;
  cable::GeneralisedAlpha trapezoidal(system, 1.0);  // rho_inf = 1: the scheme without numerical damping
  const double explicit_dt = 0.8 * cable::explicit_step_limit(m);
  for (auto [integrator, dt, tolerance] : {std::tuple<cable::Integrator*, double, double>{
                                               &explicit_scheme, explicit_dt, explicit_energy_tolerance},
                                           std::tuple<cable::Integrator*, double, double>{
                                               &trapezoidal, period / 100.0, trapezoidal_energy_tolerance}}) {
    const auto v = release(m, 1, 0.5, *integrator, system, dt, 100.0 * period);
    // Drift of the vibration energy (total minus the pre-strained equilibrium): the mean over the first
    // tenth of the record against the mean over the last tenth, so that the bounded oscillation of a
    // symplectic scheme's energy is not mistaken for drift.
    const std::size_t tenth = v.energy.size() / 10;
    double first = 0, last = 0;
    for (std::size_t i = 0; i < tenth; ++i) {
      first += v.energy[i] - equilibrium;
      last += v.energy[v.energy.size() - 1 - i] - equilibrium;
    }
    INFO(integrator->name() << ": dt " << dt << ", first " << first / tenth << " J, last " << last / tenth
                            << " J");
    CHECK(std::abs(last / first - 1.0) < tolerance);
  }
}

TEST_CASE("pinned-pinned umbilical: first frequency k sqrt(T/m + EI k^2/m) in the full solver",
          "[cable][dynamics][bending][slow]") {
  // Weightless 10 m span, EI 1e4 N m^2, strain 1e-4 (T = 1570 N): a tensioned beam with pinned ends,
  // omega_1 = k sqrt(T/m + EI k^2/m), k = pi/L (seed-000 digest section 2.8, Huang 1992 Appendix). The
  // lumped chain's own error for mode 1 of 40 segments is about (pi/N)^2 / 12 = 5e-4 (test_bending.cpp).
  // Measured: -2.8e-4 explicit, -3.8e-4 trapezoidal (whose 200 steps per period add (w dt)^2 / 12 =
  // -8e-5); the tolerance, 6e-4, is 1.6 times the larger.
  const double span = 10.0, unstretched = span / (1.0 + 1e-4);
  model::Model m = testing::taut_string(span, unstretched, 40);
  m.line_types[0].ei = 1e4;
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const double k = std::numbers::pi / span, mass = 7.2 * unstretched / span, tension = 1.57e7 * 1e-4;
  const double exact = k * std::sqrt(tension / mass + 1e4 * k * k / mass);
  cable::SymplecticEuler explicit_scheme;
  cable::GeneralisedAlpha trapezoidal(system, 1.0);
  for (auto [integrator, dt] :
       {std::pair<cable::Integrator*, double>{&explicit_scheme, 0.8 * cable::explicit_step_limit(m)},
        std::pair<cable::Integrator*, double>{&trapezoidal, 2.0 * std::numbers::pi / exact / 200.0}}) {
    const auto v = release(m, 1, 0.001, *integrator, system, dt, 10.0 * 2.0 * std::numbers::pi / exact);
    INFO(integrator->name() << ": dt " << dt << " s, exact " << exact << " rad/s");
    CHECK_THAT(testing::crossing_frequency(v.time, v.probe), WithinRel(exact, 6e-4));
  }
}

// SPDX-License-Identifier: MIT
// Passive heave compensator (issue 6, part 2): linear transfer function, gas law, end stops.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "seacable/cable/simulation.hpp"
#include "seacable/model/check.hpp"
#include "seacable/waves/water_kinematics.hpp"
#include "seacable/winch/passive_compensator.hpp"
#include "winch_test_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

using seacable::testing::run_in_still_water;
namespace {

constexpr double payload_mass = 10000.0, payload_added_mass = 2000.0;
constexpr double line_length = 100.0, line_ea = 1.57e7, line_mass = 0.5;

/// A 10 t payload (1 m^3, 2 t added mass in heave, no drag) on 100 m of a light wire (0.5 kg/m, 1 % of
/// the payload's mass) from a compensator at a crane tip heaving `amplitude` at `omega`.
model::Model compensated_lift(double omega, double amplitude) {
  model::Model m;
  m.environment.water_depth = 1000.0;
  m.line_types.push_back({.name = "wire",
                          .diameter = 0.01,
                          .mass_per_length = line_mass,
                          .ea = line_ea,
                          .mbl = 1.0e6,
                          .cd_normal = 0.0,
                          .cd_tangential = 0.0,
                          .ca_normal = 0.0});
  m.points.push_back({.name = "tip",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, 10.0},
                      .motion = model::RegularMotion{.amplitude = {0, 0, amplitude},
                                                     .period = 2.0 * std::numbers::pi / omega}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, 10.0 - line_length},
                      .mass = payload_mass,
                      .volume = 1.0,
                      .added_mass = {payload_added_mass, payload_added_mass, payload_added_mass}});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "tip",
                     .length = line_length,
                     .segments = 20});
  m.compensator = model::Compensator{.line = "wire",
                                     .piston_area = 0.05,
                                     .accumulator_volume = 0.5,
                                     .precharge_pressure = 1.5e6,
                                     .polytropic_exponent = 1.3,
                                     .stroke = 3.0,
                                     .piston_mass = 200.0,
                                     .damping = 5000.0};
  m.simulation = {
      .duration = 80.0, .integrator = model::Integrator::implicit, .ramp = 20.0, .output_interval = 0.02};
  return m;
}

/// Complex amplitude Y of y ~ Re(Y e^{i w t}) + c over the last `periods` periods of the record.
std::complex<double> harmonic(const std::vector<double>& t, const Eigen::VectorXd& y, double omega,
                              int periods) {
  const double t0 = t.back() - periods * 2.0 * std::numbers::pi / omega;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0) continue;
    const Eigen::Vector3d row(std::cos(omega * t[i]), std::sin(omega * t[i]), 1.0);
    a += row * row.transpose();
    b += row * y[static_cast<Eigen::Index>(i)];
  }
  const Eigen::Vector3d c = a.ldlt().solve(b);
  return {c[0], -c[1]};
}

}  // namespace

TEST_CASE("passive compensator: payload over crane-tip heave matches the two-degree-of-freedom model",
          "[winch][compensator][slow]") {
  // Analytic reference: piston m_p between the gas spring k = n p A^2 / V (and the damper c) to the tip and
  // the cable spring EA/L to the payload M + Ma (+ a third of the line's mass, Rayleigh):
  //   [k + k_c + i w c - m_p w^2, -k_c; -k_c, k_c - M w^2] [X_p; X] = [(k + i w c) X_0; 0].
  // Small motion (1 cm) keeps the gas law linear to 1e-4.
  const double amplitude = 0.01;
  const model::Model base = compensated_lift(1.0, amplitude);
  const auto& c = *base.compensator;
  const double g = base.environment.gravity;
  const double static_tension = (payload_mass - 1025.0 * 1.0) * g +
                                (line_mass - 1025.0 * std::numbers::pi / 4.0 * 1e-4) * g * line_length;
  const winch::PassiveCompensator probe(c, static_tension, g);
  const double k = probe.linear_stiffness();
  const double kc = line_ea / line_length;
  const double mass = payload_mass + payload_added_mass + line_mass * line_length / 3.0;
  // 2 %: the tolerance on the magnitude. Phase: 0.05 rad, which near resonance (phase slope
  // 1 / zeta ~ 4.5 per unit of relative frequency) is a 1 % shift of the natural frequency, the size of
  // the Rayleigh mL/3 approximation of the line's inertia.
  constexpr double transfer_tolerance = 0.02;
  constexpr double phase_tolerance = 0.05;
  for (const double omega : {0.5, 0.9, 1.0, 1.3, 2.0}) {
    const std::complex<double> i(0.0, 1.0);
    Eigen::Matrix2cd a;
    a << k + kc + i * omega * c.damping - c.piston_mass * omega * omega, -kc, -kc, kc - mass * omega * omega;
    const Eigen::Vector2cd rhs((k + i * omega * c.damping) * amplitude, 0.0);
    const std::complex<double> expected = (a.partialPivLu().solve(rhs))[1] / amplitude;

    const auto r = run_in_still_water(compensated_lift(omega, amplitude));
    const Eigen::VectorXd z = r.series.payload_position.col(2);
    const std::complex<double> tip = std::complex<double>(0.0, -amplitude);  // A sin(w t) = Re(-i A e^{iwt})
    const std::complex<double> measured = harmonic(r.series.time, z, omega, 5) / tip;
    INFO("omega " << omega << ": |H| " << std::abs(measured) << " against " << std::abs(expected)
                  << ", phase " << std::arg(measured) << " against " << std::arg(expected));
    CHECK_THAT(std::abs(measured), WithinRel(std::abs(expected), transfer_tolerance));
    CHECK_THAT(std::arg(measured), WithinAbs(std::arg(expected), phase_tolerance));
    CHECK(r.metrics.compensator_end_stop_hits == 0);
  }
}

TEST_CASE("passive compensator: gas law and static stroke", "[winch][compensator]") {
  const model::Compensator c{.line = "wire",
                             .piston_area = 0.05,
                             .accumulator_volume = 0.5,
                             .precharge_pressure = 1.5e6,
                             .polytropic_exponent = 1.3,
                             .stroke = 3.0,
                             .piston_mass = 200.0};
  const double g = 9.80665, tension = 8.8e4;
  const winch::PassiveCompensator p(c, tension, g);
  // In statics the gas carries the line and the piston.
  CHECK_THAT(p.gas_force(p.static_stroke()), WithinRel(tension + 200.0 * g, 1e-12));
  // The linearised stiffness n p A^2 / V is the slope of the nonlinear gas force.
  const double h = 1e-5;
  const double slope = (p.gas_force(p.static_stroke() + h) - p.gas_force(p.static_stroke() - h)) / (2.0 * h);
  CHECK_THAT(p.linear_stiffness(), WithinRel(slope, 1e-8));
}

TEST_CASE("passive compensator: exceeding the stroke hits the end stops with a tension spike",
          "[winch][compensator][slow]") {
  // 0.2 m of heave at 6 s (near the compensated natural period, 5.6 s) against 3 m of stroke, then 1.6 m.
  model::Model m = compensated_lift(2.0 * std::numbers::pi / 6.0, 0.2);
  m.simulation.duration = 60.0;
  m.simulation.output_interval = 0.1;
  const auto free_run = run_in_still_water(m);
  m.compensator->stroke = 1.6;  // the static stroke is 1.34 m: 0.26 m left to the bottom stop
  const auto limited = run_in_still_water(m);
  INFO("stroke used " << free_run.metrics.compensator_stroke_used << " m, then "
                      << limited.metrics.compensator_stroke_used << " m; top tension max "
                      << free_run.metrics.top_tension_max << " N, then " << limited.metrics.top_tension_max);
  CHECK(free_run.metrics.compensator_end_stop_hits == 0);
  CHECK(free_run.metrics.compensator_stroke_used < 3.0);
  CHECK(limited.metrics.compensator_end_stop_hits > 0);
  CHECK(limited.metrics.top_tension_max > 1.1 * free_run.metrics.top_tension_max);
}

// SPDX-License-Identifier: MIT
// Active heave compensation (issue 6, part 3): Riccati solution, the thesis' regulator case (Huang 1992,
// Ch.6 §6.2.6; ../shared/reference/seed-000-digest.md sections 4 and 5), LQR and PID control, delay.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numbers>

#include "seacable/cable/simulation.hpp"
#include "seacable/model/check.hpp"
#include "seacable/vessel/point_motion.hpp"
#include "seacable/waves/water_kinematics.hpp"
#include "seacable/winch/heave_controller.hpp"
#include "seacable/winch/riccati.hpp"
#include "support/dense_eigenvalues.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// A random-looking crane-tip heave: a sum of sines with fixed incommensurate frequencies and phases
/// (deterministic), ramped in by the cable system like any prescribed motion.
class SumOfSines final : public vessel::PointMotion {
 public:
  SumOfSines(Eigen::Vector3d origin, double amplitude) : origin_(std::move(origin)) {
    for (int k = 0; k < 12; ++k) {
      omega_.push_back(0.25 + 0.07 * k + 0.013 * std::sin(3.7 * k));
      phase_.push_back(2.0 * std::numbers::pi * std::fmod(0.618034 * (k + 1), 1.0));
      amplitude_.push_back(amplitude / std::sqrt(12.0));
    }
  }
  [[nodiscard]] vessel::PointState at(double t) const override {
    vessel::PointState s;
    s.position = origin_;
    for (std::size_t k = 0; k < omega_.size(); ++k) {
      const double w = omega_[k], p = w * t + phase_[k];
      s.position.z() += amplitude_[k] * std::sin(p);
      s.velocity.z() += amplitude_[k] * w * std::cos(p);
      s.acceleration.z() -= amplitude_[k] * w * w * std::sin(p);
    }
    return s;
  }

 private:
  Eigen::Vector3d origin_;
  std::vector<double> omega_, phase_, amplitude_;
};

/// Huang's §6.2.6 case: 900 m of cable (d 0.047 m, E 9.09e9 N/m^2, 7.2 kg/m, C_T 0.025), a unit of
/// 125 000 kg effective mass weighing 50 000 N in water with 1 m^2 of projected area and C_D 1, hanging
/// from a boom tip at the surface.
model::Model thesis_case() {
  model::Model m;
  m.environment.water_depth = 2000.0;
  const double area = std::numbers::pi / 4.0 * 0.047 * 0.047;
  m.line_types.push_back({.name = "cable",
                          .diameter = 0.047,
                          .mass_per_length = 7.2,
                          .ea = 9.09e9 * area,
                          .mbl = 1.0e7,
                          .cd_normal = 1.2,
                          .cd_tangential = 0.025});
  m.points.push_back({.name = "boom_tip", .kind = model::PointKind::prescribed, .position = {0, 0, 0}});
  // Effective mass as mass (added mass 0); the volume makes the wet weight 50 000 N.
  const double mass = 125000.0;
  m.points.push_back({.name = "unit",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -900.0},
                      .mass = mass,
                      .volume = (mass - 50000.0 / m.environment.gravity) / m.environment.water_density,
                      .drag_area = {1, 1, 1}});
  m.lines.push_back({.name = "cable",
                     .line_type = "cable",
                     .end_a = "unit",
                     .end_b = "boom_tip",
                     .length = 900.0,
                     .segments = 30});
  m.simulation = {
      .duration = 400.0, .integrator = model::Integrator::implicit, .ramp = 30.0, .output_interval = 0.1};
  return m;
}

/// A winch strong and quick enough not to limit the regulator: r 1 m, 5000 kg m^2, no gear.
model::Winch compensating_winch(const model::HeaveController& c) {
  return {.drum_radius = 1.0,
          .drum_inertia = 5000.0,
          .max_torque = 1.0e7,
          .max_speed = 10.0,
          .speed_loop_bandwidth = 20.0,
          .control = model::WinchControl::active,
          .controller = c};
}

/// LQR on the thesis' identified model (a = 7.339769 s^2, b = 0.1906759 s) with winch lag K = 2 rad/s.
model::HeaveController thesis_lqr(double delay, double feed_forward, double r) {
  return {.law = model::ControlLaw::lqr,
          .feed_forward = feed_forward,
          .bandwidth = 2.0,
          .delay = delay,
          .model_a = 7.339769,
          .model_b = 0.1906759,
          .q_heave = 1.0,
          .r = r};
}

/// Boom-tip heave amplitude of the tests [m]: 0.2 m (0.14 m standard deviation) keeps the uncontrolled
/// unit's resonant response (about 1 m) clear of slack at its end of the cable; at 1 m the cable goes slack
/// and the response is no longer that of a second-order system.
constexpr double boom_tip_heave = 0.2;

cable::RunResult run(const model::Model& m, double amplitude) {
  REQUIRE(model::check(m).empty());
  const waves::StillWater water;
  cable::SimulateOptions options;
  options.point_motions.emplace_back(0, std::make_shared<SumOfSines>(m.points[0].position, amplitude));
  auto r = cable::simulate(m, water, options);
  REQUIRE(r.status == cable::RunStatus::ok);
  return r;
}

}  // namespace

TEST_CASE("Riccati solution: residual and the scalar closed form", "[winch][lqr]") {
  // Scalar: 2 a M - M^2 b^2 / r + q = 0 -> M = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
  Eigen::MatrixXd a(1, 1), b(1, 1), q(1, 1), r(1, 1);
  a << 0.3;
  b << 2.0;
  q << 5.0;
  r << 0.1;
  const double m_exact = 0.1 * (0.3 + std::sqrt(0.09 + 4.0 * 5.0 / 0.1)) / 4.0;
  CHECK_THAT(winch::solve_riccati(a, b, q, r)(0, 0), WithinRel(m_exact, 1e-12));
  // The thesis' five-state delayed winch model: residual of the Riccati equation and a stable closed loop.
  Eigen::MatrixXd a5, b5;
  winch::HeaveController::design_model(thesis_lqr(0.2, 0.0, 1e-3), a5, b5);
  Eigen::MatrixXd q5 = Eigen::MatrixXd::Zero(5, 5);
  q5(0, 0) = 1.0;
  const Eigen::MatrixXd r5 = Eigen::MatrixXd::Constant(1, 1, 1e-3);
  const Eigen::MatrixXd m = winch::solve_riccati(a5, b5, q5, r5);
  const Eigen::MatrixXd residual =
      a5.transpose() * m + m * a5 - m * b5 * r5.inverse() * b5.transpose() * m + q5;
  CHECK(residual.norm() <= 1e-9 * m.norm());
  const Eigen::MatrixXd closed = a5 - b5 * winch::lqr_gain(a5, b5, q5, r5);
  const Eigen::VectorXcd poles = testing::eigenvalues(closed);
  for (Eigen::Index i = 0; i < poles.size(); ++i)
    CHECK(poles[i].real() < 0.0);
}

TEST_CASE("thesis regulator case: the identified second-order model of the simulated response",
          "[winch][lqr][slow]") {
  // Huang identifies a x'' + b x' + x = x0 from his simulated response: a = 7.339769, b = 0.1906759
  // (omega_n 0.369 rad/s). Here the same fit is linear least squares on our response (x the unit's heave,
  // x0 the boom tip's; derivatives by central differences of the 0.1 s record).
  const model::Model m = thesis_case();
  const auto r = run(m, boom_tip_heave);
  const auto& t = r.series.time;
  const Eigen::VectorXd x = r.series.payload_position.col(2).array() - r.series.payload_position(0, 2);
  const SumOfSines tip(Eigen::Vector3d::Zero(), boom_tip_heave);
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  const double h = t[1] - t[0];
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    if (t[i] < m.simulation.ramp) continue;
    const auto k = static_cast<Eigen::Index>(i);
    const Eigen::Vector2d row((x[k + 1] - 2.0 * x[k] + x[k - 1]) / (h * h),
                              (x[k + 1] - x[k - 1]) / (2.0 * h));
    normal += row * row.transpose();
    rhs += row * (tip.at(t[i]).position.z() - x[k]);
  }
  const Eigen::Vector2d ab = normal.ldlt().solve(rhs);
  INFO("fitted a = " << ab[0] << " s^2, b = " << ab[1] << " s");
  // a: 3 %. The Rayleigh estimate (M + mL/3) / (EA/L) = 7.26 is 1.1 % below Huang's 7.34, whose own fits
  // scatter "in a narrow band" with the number of points. Measured: 7.24 (1.4 % low).
  constexpr double natural_period_tolerance = 0.03;
  CHECK_THAT(ab[0], WithinRel(7.339769, natural_period_tolerance));
  // b is not matched. Here it comes from quadratic drag (the unit's C_D A = 1 m^2, the cable's C_T), so
  // it grows with the response: b = 0.003-0.011 s for 0.05-0.2 m of boom-tip heave, zeta 0.06-0.2 %.
  // Huang's 0.19 s (zeta 3.5 %) would need a response near slack; his boom-tip record (Fig 6.10) and the
  // source of his damping are not in the seed. We check that the fitted damping is light and positive,
  // and, as a regression floor and ceiling, within a factor 2 of the measured 0.219 %: quadratic drag's
  // equivalent linear damping is proportional to the drag coefficient and to the response amplitude, so a
  // drag or a response off by 2 crosses it.
  const double zeta = ab[1] / (2.0 * std::sqrt(ab[0]));
  CHECK(zeta > 0.0);
  CHECK(zeta < 0.05);
  constexpr double measured_zeta = 0.00219;
  CHECK(zeta > 0.5 * measured_zeta);
  CHECK(zeta < 2.0 * measured_zeta);
}

TEST_CASE("thesis regulator case: LQR cuts the unit's heave by an order of magnitude, delay costs effort",
          "[winch][lqr][slow]") {
  model::Model m = thesis_case();
  m.simulation.heave_reference = true;  // the same boom-tip motion without control, for the factor
  // LQR feedback on the unit's heave plus the boom tip's heave fed forward (r = 1).
  m.lines[0].winch = compensating_winch(thesis_lqr(0.0, 1.0, 1.0));
  const auto lqr = run(m, boom_tip_heave);
  INFO("heave std " << lqr.metrics.payload_heave_std << " m, reduction x"
                    << lqr.metrics.heave_reduction_factor << ", winch speed rms "
                    << lqr.metrics.winch_speed_rms << " m/s");
  // Issue 6: at least an order of magnitude (Huang, Figs 6.14-6.16: "a large reduction"), the
  // specification. Measured: x789. The regression floors below are half the measured factor where the
  // compensation is near perfect (0.2 mm of heave left, where the step and the output sampling matter) and
  // 0.8 of it where the control loop (a delay, a feedback gain) sets what is left.
  CHECK(lqr.metrics.heave_reduction_factor >= 10.0);
  CHECK(lqr.metrics.heave_reduction_factor >= 0.5 * 789.0);

  // Huang (Figs 6.17-6.19): with a delay the response can still be kept small, but it takes more energy.
  // Measured with 0.2 s: x43, and 7 % more winch speed (rms).
  m.lines[0].winch = compensating_winch(thesis_lqr(0.2, 1.0, 1.0));
  const auto delayed = run(m, boom_tip_heave);
  INFO("with 0.2 s delay: heave std " << delayed.metrics.payload_heave_std << " m, reduction x"
                                      << delayed.metrics.heave_reduction_factor << ", winch speed rms "
                                      << delayed.metrics.winch_speed_rms << " m/s");
  CHECK(delayed.metrics.heave_reduction_factor >= 10.0);
  CHECK(delayed.metrics.heave_reduction_factor >= 0.8 * 42.9);
  CHECK(delayed.metrics.winch_speed_rms > lqr.metrics.winch_speed_rms);

  // Feedback alone, as Huang chose it: the fitted model hides the cable's second axial mode (4.5 rad/s
  // here), which gains of r <= 1e-2 drive into a limit cycle (+-40 kN at the top, x15); r = 0.1 stays
  // clear of it and gives x7.5.
  m.lines[0].winch = compensating_winch(thesis_lqr(0.0, 0.0, 0.1));
  const auto feedback = run(m, boom_tip_heave);
  INFO("feedback only: reduction x" << feedback.metrics.heave_reduction_factor);
  CHECK(feedback.metrics.heave_reduction_factor >= 5.0);
  CHECK(feedback.metrics.heave_reduction_factor >= 0.8 * 7.54);  // measured x7.54
}

TEST_CASE("PID with crane-tip feed-forward compensates the heave", "[winch][slow]") {
  model::Model m = thesis_case();
  m.simulation.duration = 200.0;
  m.simulation.heave_reference = true;
  m.lines[0].winch = compensating_winch(
      {.law = model::ControlLaw::pid, .kp = 1.0, .kd = 2.0, .feed_forward = 1.0, .bandwidth = 2.0});
  const auto r = run(m, boom_tip_heave);
  INFO("reduction x" << r.metrics.heave_reduction_factor);
  // Issue 6's floor, and half the measured x954 (near-perfect compensation, as for the LQR above).
  CHECK(r.metrics.heave_reduction_factor >= 5.0);
  CHECK(r.metrics.heave_reduction_factor >= 0.5 * 954.0);
}

// SPDX-License-Identifier: MIT
// Rigid bodies in six degrees of freedom (issue 18): the torque-free body, and the Newton-Euler equations
// on their own.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "seacable/cable/rigid_body.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// A free body of inertia diag(1, 2, 3) kg m^2 about its CoG, nothing else.
cable::RigidBody spinning_top() {
  return cable::RigidBody(model::Body{.name = "top", .mass = 1.0, .inertia = {1.0, 2.0, 3.0}}, 1025.0, 9.81);
}

Eigen::Vector3d angular_momentum(const cable::RigidBodyState& s) {  // global axes
  return s.rotation() * Eigen::Vector3d(1.0, 2.0, 3.0).cwiseProduct(s.velocity.tail<3>());
}

/// Integrates torque-free rotation (no load at all: the weight is left out) for `duration` at step dt.
cable::RigidBodyState spin(const cable::RigidBody& body, Eigen::Vector3d omega, double duration, double dt,
                           std::vector<double>* first_axis = nullptr) {
  cable::RigidBodyState s;
  s.velocity.tail<3>() = omega;
  const auto steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    cable::advance_body(s, body.acceleration(s, cable::Vector6::Zero()), dt);
    if (first_axis) first_axis->push_back(s.velocity[3]);
  }
  return s;
}

}  // namespace

TEST_CASE("roll, pitch and yaw: Rz(yaw) Ry(pitch) Rx(roll), and back", "[cable][body]") {
  const Eigen::Vector3d a(0.3, -0.7, 2.1);
  const Eigen::Matrix3d r = cable::orientation_from_angles(a).toRotationMatrix();
  // Yaw alone turns the body x axis towards global +y; pitch alone turns it down (z up, pitch about +y).
  const Eigen::Matrix3d yaw = cable::orientation_from_angles({0, 0, 0.5}).toRotationMatrix();
  CHECK_THAT(yaw(1, 0), WithinAbs(std::sin(0.5), 1e-15));
  const Eigen::Matrix3d pitch = cable::orientation_from_angles({0, 0.5, 0}).toRotationMatrix();
  CHECK_THAT(pitch(2, 0), WithinAbs(-std::sin(0.5), 1e-15));
  CHECK((cable::angles_from_orientation(Eigen::Quaterniond(r)) - a).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("a torque-free body keeps its angular momentum and energy", "[cable][body]") {
  // Euler's equations conserve L (global) and T = 1/2 omega.I omega exactly. The symplectic Euler step of
  // the Newton-Euler equations is first order: its drift over 20 s must halve with the step.
  const auto body = spinning_top();
  const Eigen::Vector3d omega(1.0, 0.3, 0.6);
  cable::RigidBodyState start;
  start.velocity.tail<3>() = omega;
  const Eigen::Vector3d l0 = angular_momentum(start);
  const double e0 = body.kinetic_energy(start);
  double drift[2];
  for (int refine = 0; refine < 2; ++refine) {
    const double dt = 1e-4 / (1 << refine);
    const auto s = spin(body, omega, 20.0, dt);
    const double l_error = (angular_momentum(s) - l0).norm() / l0.norm();
    const double e_error = std::abs(body.kinetic_energy(s) - e0) / e0;
    // Measured at dt = 1e-4 (5e-5): L 1.47e-4 (7.3e-5), T 2.85e-4 (1.43e-4); tolerances twice those at 1e-4.
    CHECK(l_error < 3e-4);
    CHECK(e_error < 6e-4);
    CHECK(std::abs(s.orientation.norm() - 1.0) < 1e-12);
    drift[refine] = l_error;
  }
  CHECK_THAT(drift[0] / drift[1], WithinRel(2.0, 0.1));  // first order
}

TEST_CASE("the intermediate axis is unstable at Euler's rate, the other two are stable", "[cable][body]") {
  // Spin Omega about axis 2 of I1 < I2 < I3: a small perturbation grows as exp(lambda t) with
  // lambda = Omega sqrt((I2 - I1)(I3 - I2) / (I1 I3)) (Landau & Lifshitz, Mechanics, sec. 37): 1/sqrt(3)
  // here. About axes 1 and 3 it stays of its initial size.
  const auto body = spinning_top();
  const double eps = 1e-8, dt = 1e-3;
  std::vector<double> w1;
  const auto s = spin(body, {eps, 1.0, eps}, 40.0, dt, &w1);
  // Growth rate from |omega_1| between 1e-6 and 1e-4, where the motion is linear and exp(-lambda t) gone.
  double t_low = -1.0, t_high = -1.0;
  for (std::size_t k = 0; k < w1.size(); ++k) {
    if (t_low < 0.0 && std::abs(w1[k]) > 1e-6) t_low = dt * static_cast<double>(k + 1);
    if (t_high < 0.0 && std::abs(w1[k]) > 1e-4) t_high = dt * static_cast<double>(k + 1);
  }
  REQUIRE(t_high > t_low);
  REQUIRE(t_low > 0.0);
  const double rate = std::log(100.0) / (t_high - t_low);
  // Measured 0.57723 against 0.57735 (0.02 %); tolerance 0.1 %.
  CHECK_THAT(rate, WithinRel(1.0 / std::sqrt(3.0), 1e-3));
  // The flip: the spin about axis 2 has reversed at some time (Dzhanibekov's nut).
  double lowest = 1.0;
  cable::RigidBodyState t = {};
  t.velocity.tail<3>() = Eigen::Vector3d(eps, 1.0, eps);
  for (int k = 0; k < 40000; ++k) {
    cable::advance_body(t, body.acceleration(t, cable::Vector6::Zero()), dt);
    lowest = std::min(lowest, t.velocity[4]);
  }
  CHECK(lowest < -0.9);  // measured -0.995
  for (const int axis : {0, 2}) {
    Eigen::Vector3d omega = Eigen::Vector3d::Constant(1e-3);
    omega[axis] = 1.0;
    const auto stable = spin(body, omega, 40.0, dt);
    for (int k = 0; k < 3; ++k)
      if (k != axis) CHECK(std::abs(stable.velocity[3 + k]) < 1e-2);  // measured at most 2.0e-3 along the way
  }
  (void)s;
}

TEST_CASE("the implicit scheme's body tangents are the derivatives of C(nu) nu and of the damping",
          "[cable][body]") {
  // Central differences of the loads they linearise, on a submerged body with full added mass (Munk
  // moments) and linear, quadratic and drag damping, moving in all six directions through a current.
  // Central differences of a quadratic load are exact but for round-off: tolerance 1e-7 of the largest
  // entry.
  model::Body b{.name = "unit",
                .kind = model::BodyKind::free,
                .mass = 2000.0,
                .inertia = {500.0, 700.0, 900.0},
                .volume = 1.0,
                .added_mass = {800, 1200, 1500, 100, 150, 200},
                .linear_damping = {10, 20, 30, 4, 5, 6},
                .quadratic_damping = {100, 200, 300, 40, 50, 60},
                .drag_area = {1.0, 1.5, 2.0}};
  b.position = {0, 0, -20};
  const cable::RigidBody body(b, 1025.0, 9.81);
  cable::RigidBodyState s = body.initial_state();
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, -2, 1).normalized()));
  s.velocity << 0.3, -0.2, 0.5, 0.05, -0.08, 0.11;
  waves::WaterMotion water;
  water.velocity = Eigen::Vector3d(0.4, 0.1, 0.0);
  const cable::Matrix6 tangent = body.coriolis_tangent(s);
  const cable::Vector6 damping = body.damping_tangent(s, water);
  cable::Matrix6 coriolis_fd, damping_fd;
  const double h = 1e-6;
  for (int j = 0; j < 6; ++j) {
    cable::RigidBodyState plus = s, minus = s;
    plus.velocity[j] += h;
    minus.velocity[j] -= h;
    coriolis_fd.col(j) = (body.coriolis(plus) - body.coriolis(minus)) / (2.0 * h);
    damping_fd.col(j) = -(body.own_load(plus, water) - body.own_load(minus, water)) / (2.0 * h);
  }
  CHECK((tangent - coriolis_fd).cwiseAbs().maxCoeff() < 1e-7 * coriolis_fd.cwiseAbs().maxCoeff());
  CHECK((cable::Matrix6(damping.asDiagonal()) - damping_fd).cwiseAbs().maxCoeff() <
        1e-7 * damping_fd.cwiseAbs().maxCoeff());
}

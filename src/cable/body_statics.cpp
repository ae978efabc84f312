// SPDX-License-Identifier: MIT
// Newton iterations on rigid-body poses around the lines' statics.
#include "body_statics.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {
namespace {

/// The pose of every free body moved by `delta` (6 per free body: a global translation of the CoG, then
/// a global rotation vector about it).
std::vector<RigidBodyState> moved(const CableSystem& system, std::vector<RigidBodyState> poses,
                                  const Eigen::VectorXd& delta) {
  Eigen::Index k = 0;
  for (std::size_t b = 0; b < poses.size(); ++b) {
    if (!system.bodies()[b].is_free()) continue;
    poses[b].position += delta.segment<3>(k);
    const Eigen::Vector3d turn = delta.segment<3>(k + 3);
    if (const double angle = turn.norm(); angle > 0.0)
      poses[b].orientation =
          Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle)) * poses[b].orientation;
    poses[b].orientation.normalize();
    k += 6;
  }
  return poses;
}

struct Balance {
  StaticsResult lines;
  Eigen::VectorXd residual;  ///< per free body: net force and moment about the CoG, global axes
};

/// The lines' statics with the bodies at `poses` (from `start`), and what is left of each body's load.
Balance balance(CableSystem& system, const std::vector<RigidBodyState>& poses, const Eigen::Matrix3Xd& start,
                const StaticsOptions& options, Eigen::Index unknowns) {
  system.set_bodies(poses);
  Balance out{solve_line_statics(system, start, options), Eigen::VectorXd(unknowns)};
  Loads loads = system.make_loads();
  system.evaluate(0.0, out.lines.x, Eigen::Matrix3Xd::Zero(3, out.lines.x.cols()), false, loads);
  Eigen::Index k = 0;
  for (std::size_t b = 0; b < poses.size(); ++b) {
    if (!system.bodies()[b].is_free()) continue;
    const Eigen::Matrix3d r = poses[b].rotation();
    out.residual.segment<3>(k) = r * loads.body_load[b].head<3>();
    out.residual.segment<3>(k + 3) = r * loads.body_load[b].tail<3>();
    k += 6;
  }
  return out;
}

}  // namespace

StaticsResult solve_body_statics(CableSystem& system, const StaticsOptions& options,
                                 const std::function<StaticsResult()>& first_lines) {
  std::vector<RigidBodyState> poses = system.body_states();
  for (auto& p : poses)
    p.velocity.setZero(), p.acceleration.setZero();
  const auto& bodies = system.bodies();
  const auto unknowns = static_cast<Eigen::Index>(
      6 * std::count_if(bodies.begin(), bodies.end(), [](const RigidBody& b) { return b.is_free(); }));
  double weight = 0.0;  // force scale of the tolerance: the heaviest body's weight
  for (const auto& b : bodies)
    weight = std::max(weight, b.mass() * system.discretisation().gravity);
  system.set_bodies(poses);
  Balance now = balance(system, poses, first_lines().x, options, unknowns);
  // Finite-difference steps: a micrometre and a microradian, well above the inner solve's round-off and
  // well within the linear range of the stiffest cable.
  constexpr double dx = 1e-6, dtheta = 1e-6;
  constexpr int max_iterations = 200;
  // Pseudo-transient continuation as in the line statics: (M / h^2 - J) dq = residual, M the bodies' dry
  // mass matrices, h grown as the residual falls (switched evolution relaxation). Far from equilibrium
  // (slack lines: J vanishes where the guess leaves them unstretched) the steps are those of damped motion
  // under the residual; near it they are Newton steps.
  Eigen::VectorXd inertia(unknowns);
  {
    Eigen::Index k = 0;
    for (const auto& b : bodies) {
      if (!b.is_free()) continue;
      inertia.segment<6>(k) = b.mass_matrix(false).diagonal();
      k += 6;
    }
  }
  double h = 0.1, previous = -1.0;  // s
  for (int it = 1; it <= max_iterations; ++it) {
    const double residual = now.residual.norm();
    if (now.residual.cwiseAbs().maxCoeff() < options.force_tolerance * weight) {
      StaticsResult result = now.lines;
      system.set_bodies(poses);
      result.bodies = poses;
      result.body_iterations = it - 1;
      return result;
    }
    if (previous > 0.0) h = std::clamp(h * std::sqrt(previous / residual), 1e-3, 1e4);
    previous = residual;
    Eigen::MatrixXd jacobian(unknowns, unknowns);
    for (Eigen::Index j = 0; j < unknowns; ++j) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(unknowns);
      e[j] = j % 6 < 3 ? dx : dtheta;
      const Balance probe = balance(system, moved(system, poses, e), now.lines.x, options, unknowns);
      jacobian.col(j) = (probe.residual - now.residual) / e[j];
    }
    // A step that multiplies the residual tenfold overshot onto a stiff cable: shorter pseudo-time.
    for (int attempt = 0;; ++attempt, h *= 0.25) {
      const Eigen::MatrixXd shifted = Eigen::MatrixXd(inertia.asDiagonal()) / (h * h) - jacobian;
      // The complete orthogonal decomposition leaves a direction without stiffness where it is, once h has
      // grown so far that its pseudo-mass no longer holds it (the yaw of a body hung at its CoG).
      Eigen::VectorXd step = shifted.completeOrthogonalDecomposition().solve(now.residual);
      double largest = 0.0;  // no more than 0.5 m or 0.2 rad per iteration
      for (Eigen::Index j = 0; j < unknowns; ++j)
        largest = std::max(largest, std::abs(step[j]) / (j % 6 < 3 ? 0.5 : 0.2));
      if (largest > 1.0) step /= largest;
      Balance trial = balance(system, moved(system, poses, step), now.lines.x, options, unknowns);
      if (trial.residual.norm() < 10.0 * residual || attempt == 12) {
        poses = moved(system, poses, step);
        now = std::move(trial);
        break;
      }
    }
  }
  throw DivergenceError("statics: the rigid bodies found no equilibrium", 0.0, now.residual.norm());
}

}  // namespace seacable::cable

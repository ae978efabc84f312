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
  constexpr int max_iterations = 60;
  for (int it = 1; it <= max_iterations; ++it) {
    if (now.residual.cwiseAbs().maxCoeff() < options.force_tolerance * weight) {
      StaticsResult result = now.lines;
      system.set_bodies(poses);
      result.bodies = poses;
      result.body_iterations = it - 1;
      return result;
    }
    Eigen::MatrixXd jacobian(unknowns, unknowns);
    for (Eigen::Index j = 0; j < unknowns; ++j) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(unknowns);
      e[j] = j % 6 < 3 ? dx : dtheta;
      const Balance probe = balance(system, moved(system, poses, e), now.lines.x, options, unknowns);
      jacobian.col(j) = (probe.residual - now.residual) / e[j];
    }
    // A direction without stiffness (yaw of a body hanging on one line at its CoG) is left where it is:
    // the least-squares step of the complete orthogonal decomposition does not move it.
    Eigen::VectorXd step = -jacobian.completeOrthogonalDecomposition().solve(now.residual);
    // No more than 0.5 m or 0.2 rad per iteration, then halve until the residual falls.
    double largest = 0.0;
    for (Eigen::Index j = 0; j < unknowns; ++j)
      largest = std::max(largest, std::abs(step[j]) / (j % 6 < 3 ? 0.5 : 0.2));
    if (largest > 1.0) step /= largest;
    bool accepted = false;
    for (int halving = 0; halving < 12 && !accepted; ++halving, step *= 0.5) {
      Balance trial = balance(system, moved(system, poses, step), now.lines.x, options, unknowns);
      if (trial.residual.norm() < now.residual.norm() || halving == 11) {
        poses = moved(system, poses, step);
        now = std::move(trial);
        accepted = true;
      }
    }
  }
  throw DivergenceError("statics: the rigid bodies found no equilibrium", 0.0, now.residual.norm());
}

}  // namespace seacable::cable

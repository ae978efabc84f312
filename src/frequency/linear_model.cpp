// SPDX-License-Identifier: MIT
// Statics and the tangent matrices about it, the drag terms and the coupling to prescribed points.
#include "seacable/frequency/linear_model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>

#include "seacable/cable/cable_system.hpp"
#include "seacable/waves/current.hpp"

namespace seacable::frequency {
namespace {

/// A prescribed point held at one state (position and velocity), for the finite-difference coupling.
class HeldState final : public vessel::PointMotion {
 public:
  explicit HeldState(const vessel::PointState& s) : state_(s) {}
  [[nodiscard]] vessel::PointState at(double) const override { return state_; }

 private:
  vessel::PointState state_;
};

/// Two unit vectors completing `q` to an orthonormal frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> normals(const Eigen::Vector3d& q) {
  const Eigen::Vector3d seed = std::abs(q.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d n1 = (seed - seed.dot(q) * q).normalized();
  return {n1, q.cross(n1)};
}

/// The drag terms of the free nodes. They mirror CableSystem::add_node_loads: the node's Morison drag is
/// that of the half segments on either side about its mean tangent, with the properties of its first
/// adjacent segment, and a body's drag acts along the global axes.
std::vector<DragTerm> drag_terms(const cable::Discretisation& d, const Eigen::Matrix3Xd& r,
                                 const Eigen::Matrix3Xd& tangent, const Eigen::VectorXd& half_length,
                                 const std::vector<int>& first_segment,
                                 const waves::WaterKinematics& current) {
  std::vector<DragTerm> out;
  const double rho = d.water_density;
  for (int f = 0; f < d.free_count(); ++f) {
    const int i = d.free_nodes[static_cast<std::size_t>(f)];
    if (r(2, i) > 0.0) continue;  // in air: no drag
    const Eigen::Vector3d u = current.at(r.col(i), 0.0).velocity;
    const auto add = [&](const Eigen::Vector3d& e, double k) {
      if (k > 0.0) out.push_back({f, e, k, e.dot(u)});
    };
    if (half_length[i] > 0.0 && first_segment[static_cast<std::size_t>(i)] >= 0) {
      const cable::Segment& s =
          d.segments[static_cast<std::size_t>(first_segment[static_cast<std::size_t>(i)])];
      const Eigen::Vector3d q = tangent.col(i);
      const auto [n1, n2] = normals(q);
      const double kn = 0.5 * rho * s.cd_normal * s.diameter * half_length[i];
      const double kt = 0.5 * rho * s.cd_tangential * std::numbers::pi * s.diameter * half_length[i];
      add(q, kt);
      add(n1, kn);
      add(n2, kn);
    }
    const cable::Node& node = d.nodes[static_cast<std::size_t>(i)];
    if (node.body_mass > 0.0)
      for (int k = 0; k < 3; ++k)
        add(Eigen::Vector3d::Unit(k), node.body_drag[k]);
  }
  return out;
}

}  // namespace

LinearModel linearise(const model::Model& model) {
  cable::Discretisation d = cable::discretise(model);
  // The excitation is the frequency domain's: statics has every prescribed point at its input position.
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    if (d.nodes[i].kind == cable::NodeKind::prescribed)
      d.motions[i] = std::make_shared<vessel::Stationary>(d.nodes[i].initial_position);
  const waves::CurrentField current(model.environment.current, model.environment.water_depth);
  cable::CableSystem system(d, model.environment, current);

  LinearModel lm;
  lm.statics = cable::solve_statics(system);
  system.set_static(true);
  system.set_drag_tangent(false);
  cable::Loads loads = system.make_loads();
  const Eigen::Matrix3Xd still = Eigen::Matrix3Xd::Zero(3, system.free_count());
  system.evaluate(0.0, lm.statics.x, still, true, loads);
  lm.discretisation = system.discretisation();
  lm.positions = system.node_positions();
  lm.mass = loads.mass;
  lm.stiffness = loads.stiffness;
  lm.damping = loads.damping;
  // The forces at equilibrium with every prescribed point at rest at its input position: the base of each
  // point's one-sided damping difference below (the same state as a HeldState at rest there).
  const Eigen::VectorXd at_rest = Eigen::Map<const Eigen::VectorXd>(loads.force.data(), loads.force.size());

  const auto& dd = lm.discretisation;
  const auto n = static_cast<Eigen::Index>(dd.nodes.size());
  lm.node_tangent = Eigen::Matrix3Xd::Zero(3, n);
  Eigen::VectorXd half_length = Eigen::VectorXd::Zero(n);
  std::vector<int> first_segment(dd.nodes.size(), -1);
  for (std::size_t si = dd.segments.size(); si-- > 0;) {
    const cable::Segment& s = dd.segments[si];
    const Eigen::Vector3d dr = lm.positions.col(s.b) - lm.positions.col(s.a);
    const double l = dr.norm();
    for (const int end : {s.a, s.b}) {
      lm.node_tangent.col(end) += dr / l;
      half_length[end] += 0.5 * s.unstretched_length;
      first_segment[static_cast<std::size_t>(end)] = static_cast<int>(si);
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double q = lm.node_tangent.col(i).norm();
    lm.node_tangent.col(i) = q > 0.0 ? Eigen::Vector3d(lm.node_tangent.col(i) / q) : Eigen::Vector3d::UnitZ();
  }
  lm.drag = drag_terms(dd, lm.positions, lm.node_tangent, half_length, first_segment, current);

  lm.segment_slope.resize(dd.segments.size());
  for (std::size_t si = 0; si < dd.segments.size(); ++si) {
    const cable::Segment& s = dd.segments[si];
    const double strain = (lm.positions.col(s.b) - lm.positions.col(s.a)).norm() / s.unstretched_length - 1.0;
    const auto [t, slope] = cable::CableSystem::tension(s, strain, 0.0);
    lm.segment_slope[si] = (t > 0.0 || s.ei > 0.0) ? slope : 0.0;
  }

  // The coupling to each prescribed point by differences of the nodal forces: exact for the damping
  // (linear in the velocity), O(h^2) (central) for the stiffness, smooth about a taut equilibrium.
  const double h = 1e-5;  // m, m/s
  for (std::size_t i = 0; i < dd.nodes.size(); ++i) {
    if (dd.nodes[i].kind != cable::NodeKind::prescribed) continue;
    PrescribedCoupling pc{static_cast<int>(i), dd.nodes[i].point,
                          Eigen::MatrixXd::Zero(3 * system.free_count(), 3),
                          Eigen::MatrixXd::Zero(3 * system.free_count(), 3)};
    auto& motion = system.mutable_discretisation().motions[i];
    const auto held = motion;
    const auto force_at = [&](const vessel::PointState& s) {
      motion = std::make_shared<HeldState>(s);
      system.evaluate(0.0, lm.statics.x, still, false, loads);
      return Eigen::Map<const Eigen::VectorXd>(loads.force.data(), loads.force.size()).eval();
    };
    const Eigen::Vector3d r0 = dd.nodes[i].initial_position;
    // The damping from one side of the point at rest: the forces are linear in its velocity (axial
    // damping of the strain rate; the nodes' drag sees their own), so no central difference is needed.
    // Its base is the equilibrium's evaluation above (every prescribed point at rest at its position: the
    // same forces bit for bit, checked on test_frequency's models and bench_frequency's), one evaluation
    // of the system fewer per point.
    // Both from two evaluations per axis, the point displaced by +-h and moving at w in both: the
    // difference is the stiffness (the velocity's share cancels but for its change over 2 h, w dC/dx,
    // 1e-5 of the stiffness here), the sum less twice the base the damping (the displacement's share
    // cancels to h^2 F'' / 2 w, 1e-6 of the damping). 6 evaluations per point instead of 9.
    const double w = 1e-3;  // m/s
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k), v = w * Eigen::Vector3d::Unit(k);
      const Eigen::VectorXd plus = force_at({r0 + e, v, {0, 0, 0}}), minus = force_at({r0 - e, v, {0, 0, 0}});
      pc.force.col(k) = (plus - minus) / (2 * h);
      pc.damping.col(k) = (plus + minus - 2.0 * at_rest) / (2 * w);
    }
    motion = held;
    lm.prescribed.push_back(std::move(pc));
  }
  return lm;
}

}  // namespace seacable::frequency

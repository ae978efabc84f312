// SPDX-License-Identifier: MIT
// Statics and the tangent matrices about it, the drag terms and the coupling to prescribed points.
#include "seacable/frequency/linear_model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>

#include "seacable/cable/cable_system.hpp"
#include "seacable/cable/segment_loads.hpp"
#include "seacable/waves/current.hpp"

namespace seacable::frequency {
namespace {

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

/// d(wet)/dz_p of cable::wetted_fraction (seacable/cable/segment_loads.hpp) for a segment from the point at
/// height zp to a node at zf (its fraction below z = 0): -|zf| / (zp - zf)^2 while the segment pierces the
/// surface, 0 while it is wholly on one side. With the point at the surface itself the fraction has a kink
/// (it changes only when the point leaves the water); there the mean of its two one-sided slopes, what a
/// harmonic motion's fundamental sees (and a central difference gives).
double wet_fraction_slope(double zp, double zf) {
  if (zf == 0.0 || (zp < 0.0 && zf < 0.0) || (zp > 0.0 && zf > 0.0)) return 0.0;
  const double slope = -std::abs(zf) / ((zp - zf) * (zp - zf));
  return zp == 0.0 ? 0.5 * slope : slope;
}

/// Each prescribed point's coupling to the free nodes, from the tangent evaluation's blocks (segments and
/// bending hinges that join them: Loads::prescribed_blocks) and two terms of the nodal forces that the
/// tangent leaves out but that a point's motion drives: the current's drag on the free neighbour, which
/// turns with its mean tangent and so with the point's position (CableSystem::add_node_loads), and the
/// wet weight of a segment from the point through the surface, whose wetted fraction moves with it.
std::vector<PrescribedCoupling> prescribed_couplings(
    const cable::Discretisation& d, const Eigen::Matrix3Xd& r,
    const std::vector<cable::Loads::PrescribedBlock>& blocks, const Eigen::Matrix3Xd& tangent,
    const Eigen::VectorXd& tangent_sum, const Eigen::VectorXd& half_length,
    const std::vector<int>& first_segment, const waves::WaterKinematics& current) {
  std::vector<PrescribedCoupling> out;
  std::vector<int> index(d.nodes.size(), -1);
  const Eigen::Index rows = 3 * d.free_count();
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    if (d.nodes[i].kind == cable::NodeKind::prescribed) {
      index[i] = static_cast<int>(out.size());
      out.push_back({static_cast<int>(i), d.nodes[i].point, Eigen::MatrixXd::Zero(rows, 3),
                     Eigen::MatrixXd::Zero(rows, 3)});
    }
  for (const auto& b : blocks) {
    PrescribedCoupling& pc = out[static_cast<std::size_t>(index[static_cast<std::size_t>(b.node)])];
    pc.force.middleRows<3>(3 * b.free_node) -= b.stiffness;
    pc.damping.middleRows<3>(3 * b.free_node) -= b.damping;
  }
  const double rho = d.water_density;
  for (const cable::Segment& s : d.segments) {
    const bool a_held = d.nodes[static_cast<std::size_t>(s.a)].kind == cable::NodeKind::prescribed;
    const bool b_held = d.nodes[static_cast<std::size_t>(s.b)].kind == cable::NodeKind::prescribed;
    if (a_held == b_held) continue;
    const int p = a_held ? s.a : s.b, i = a_held ? s.b : s.a;
    const int f = d.nodes[static_cast<std::size_t>(i)].free_index;
    if (f < 0) continue;
    auto rows_f =
        out[static_cast<std::size_t>(index[static_cast<std::size_t>(p)])].force.middleRows<3>(3 * f);

    // The half segment's wet weight on the free end: 0.5 (m - rho A wet) L0 g.
    const double area = 0.25 * std::numbers::pi * s.diameter * s.diameter;
    rows_f(2, 2) +=
        0.5 * rho * area * s.unstretched_length * d.gravity * wet_fraction_slope(r(2, p), r(2, i));

    // The current's drag kn |vn| vn + kt |vt| vt, vt = (q.u) q, vn = u - vt, about the free node's mean
    // tangent q = sum(t) / |sum(t)|; the point turns this segment's t by P_t / l per metre.
    if (r(2, i) > 0.0 || half_length[i] <= 0.0 || first_segment[static_cast<std::size_t>(i)] < 0) continue;
    const Eigen::Vector3d u = current.at(r.col(i), 0.0).velocity;
    if (u.squaredNorm() == 0.0) continue;
    const cable::Segment& own =
        d.segments[static_cast<std::size_t>(first_segment[static_cast<std::size_t>(i)])];
    const double kn = 0.5 * rho * own.cd_normal * own.diameter * half_length[i];
    const double kt = 0.5 * rho * own.cd_tangential * std::numbers::pi * own.diameter * half_length[i];
    const Eigen::Vector3d q = tangent.col(i);
    const double along = q.dot(u);
    const Eigen::Vector3d vt = along * q, vn = u - vt;
    const Eigen::Vector3d dr = r.col(s.b) - r.col(s.a);
    const double l = dr.norm();
    const Eigen::Vector3d t = dr / l;
    const Matrix3 dq_dsum = (Matrix3::Identity() - q * q.transpose()) / tangent_sum[i];
    const Matrix3 dt_dxp = (a_held ? -1.0 : 1.0) / l * (Matrix3::Identity() - t * t.transpose());
    const Matrix3 identity = Matrix3::Identity();
    rows_f += (kt * cable::quadratic_drag_tangent(vt, identity) -
               kn * cable::quadratic_drag_tangent(vn, identity)) *
              (q * u.transpose() + along * Matrix3::Identity()) * dq_dsum * dt_dxp;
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
  Eigen::VectorXd tangent_sum(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double q = lm.node_tangent.col(i).norm();
    tangent_sum[i] = q;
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

  lm.prescribed = prescribed_couplings(dd, lm.positions, loads.prescribed_blocks, lm.node_tangent,
                                       tangent_sum, half_length, first_segment, current);
  return lm;
}

}  // namespace seacable::frequency

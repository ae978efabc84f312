// SPDX-License-Identifier: MIT
// Segment and node loads of the lumped-mass model.
#include "seacable/cable/cable_system.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "seacable/cable/bending.hpp"
#include "seacable/cable/segment_loads.hpp"

namespace seacable::cable {
namespace {

const Matrix3 identity = Matrix3::Identity();

}  // namespace

CableSystem::CableSystem(Discretisation discretisation, const model::Environment& environment,
                         const waves::WaterKinematics& water, const waves::WaterKinematics* steady)
    : discretisation_(std::move(discretisation)), environment_(environment), water_(water), steady_(steady) {
  const double a = environment.seabed.slope, h = environment.seabed.slope_heading;
  // The seabed deepens along the heading, so its upward normal leans back against it.
  seabed_normal_ = Eigen::Vector3d(std::sin(a) * std::cos(h), std::sin(a) * std::sin(h), std::cos(a));
  seabed_plane_ = {std::cos(h), std::sin(h), std::tan(a)};
  for (const auto& b : discretisation_.bodies)
    body_states_.push_back(b.initial_state());
  rebuild();
}

void CableSystem::rebuild() {
  const auto& d = discretisation_;
  edges_.clear();
  auto& segment_edge = pattern_.segment_edge;
  segment_edge.assign(d.segments.size(), -1);
  for (std::size_t s = 0; s < d.segments.size(); ++s) {
    const int fa = d.nodes[static_cast<std::size_t>(d.segments[s].a)].free_index;
    const int fb = d.nodes[static_cast<std::size_t>(d.segments[s].b)].free_index;
    if (fa < 0 || fb < 0) continue;
    segment_edge[s] = static_cast<int>(edges_.size());
    edges_.emplace_back(std::min(fa, fb), std::max(fa, fb));
  }
  add_hinge_edges(d, edges_, pattern_);
  body_nodes_.clear();
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    if (d.nodes[i].kind == NodeKind::body) body_nodes_.push_back(static_cast<int>(i));
  adjacent_segment_.assign(d.nodes.size(), -1);
  for (std::size_t si = d.segments.size(); si-- > 0;) {
    adjacent_segment_[static_cast<std::size_t>(d.segments[si].a)] = static_cast<int>(si);
    adjacent_segment_[static_cast<std::size_t>(d.segments[si].b)] = static_cast<int>(si);
  }
  const auto n = static_cast<Eigen::Index>(d.nodes.size());
  position_.resize(3, n);
  velocity_.resize(3, n);
  node_tangent_.resize(3, n);
  contact_length_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)
    position_.col(i) = d.nodes[static_cast<std::size_t>(i)].initial_position;
  velocity_.setZero();
  water_cache_.assign(d.nodes.size(), waves::WaterMotion{});
  water_cache_time_.assign(d.nodes.size(), std::numeric_limits<double>::quiet_NaN());
  if (water_points_ == nullptr)
    water_points_ = water_.track(d.nodes.size());
  else
    water_points_->reset(d.nodes.size());
  for (auto& w : winches_) {
    const auto& list = d.line_segments[static_cast<std::size_t>(w.line)];
    w.other_segments_length = 0.0;
    for (std::size_t k = 0; k + 1 < list.size(); ++k)
      w.other_segments_length += d.segments[static_cast<std::size_t>(list[k])].unstretched_length;
  }
}

void CableSystem::add_winch(int line, std::shared_ptr<const LineLength> schedule) {
  const auto& list = discretisation_.line_segments[static_cast<std::size_t>(line)];
  double total = 0.0;
  for (const int s : list)
    total += discretisation_.segments[static_cast<std::size_t>(s)].unstretched_length;
  winches_.push_back({line, std::move(schedule), total / static_cast<double>(list.size()), 0.0});
  rebuild();
}

void CableSystem::apply_winches(double t) {
  for (const auto& w : winches_) {
    Segment& end = discretisation_.segments[static_cast<std::size_t>(
        discretisation_.line_segments[static_cast<std::size_t>(w.line)].back())];
    // The winch end takes all of the change: the rest of the line keeps its nodes and lengths.
    end.unstretched_length =
        std::max(1e-6 * w.nominal_length, w.schedule->length(t) - w.other_segments_length);
    end.length_rate = w.schedule->speed(t);
  }
}

Eigen::Matrix3Xd CableSystem::initial_positions() const {
  Eigen::Matrix3Xd x(3, free_count());
  for (int f = 0; f < free_count(); ++f)
    x.col(f) = discretisation_
                   .nodes[static_cast<std::size_t>(discretisation_.free_nodes[static_cast<std::size_t>(f)])]
                   .initial_position;
  return x;
}

Loads CableSystem::make_loads() const {
  Loads l;
  l.force.resize(3, free_count());
  l.mass.assign(static_cast<std::size_t>(free_count()), Matrix3::Zero());
  l.tension.resize(static_cast<Eigen::Index>(discretisation_.segments.size()));
  l.stiffness.resize(free_count(), edges_);
  l.damping.resize(free_count(), edges_);
  l.connection_force = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(discretisation_.nodes.size()));
  l.body_load.assign(discretisation_.bodies.size(), Vector6::Zero());
  l.body_damping.assign(discretisation_.bodies.size(), Vector6::Zero());
  return l;
}

/// -: the strain below 0 within which a cable counts as at its length (round-off of l / L - 1).
constexpr double taut_round_off = 1e-12;

std::pair<double, double> CableSystem::tension(const Segment& s, double strain, double strain_rate) {
  // A line with bending stiffness (umbilical, jumper, rod) carries compression with its initial axial
  // stiffness, as a beam does: without it nothing would hold its nodes apart while it bends. A cable
  // without bending stiffness goes slack and carries none.
  if (strain <= 0.0) {
    // A cable within round-off of its length is taut in the tangent (the slope of the side it stretches
    // to): a straight line from one end to the other at exactly its length (a lift) is the statics' first
    // guess, and with a slack tangent its first step was a free fall that stretched the top segment by
    // g h^2 (17 % strain) and took 30 more iterations to undo. It carries no tension there.
    if (s.ei <= 0.0) {
      if (strain <= -taut_round_off) return {0.0, 0.0};
      const double first_slope =
          s.curve == nullptr ? s.ea
                             : ((*s.curve)[1][1] - (*s.curve)[0][1]) / ((*s.curve)[1][0] - (*s.curve)[0][0]);
      return {0.0, first_slope};
    }
    return {s.ea * strain + s.damping * strain_rate, s.ea};
  }
  double elastic, slope;
  if (s.curve == nullptr) {
    elastic = s.ea * strain;
    slope = s.ea;
  } else {
    const auto& c = *s.curve;
    std::size_t hi = 1;
    while (hi + 1 < c.size() && c[hi][0] < strain)
      ++hi;  // beyond the table: extrapolate the last slope
    slope = (c[hi][1] - c[hi - 1][1]) / (c[hi][0] - c[hi - 1][0]);
    elastic = c[hi - 1][1] + slope * (strain - c[hi - 1][0]);
  }
  const double total = elastic + s.damping * strain_rate;
  if (total <= 0.0 && s.ei <= 0.0) return {0.0, 0.0};
  return {total, slope};
}

void CableSystem::set_bodies(const std::vector<RigidBodyState>& states) {
  for (std::size_t b = 0; b < body_states_.size(); ++b)
    if (discretisation_.bodies[b].is_free()) body_states_[b] = states[b];
}

bool CableSystem::has_free_bodies() const noexcept {
  return std::any_of(discretisation_.bodies.begin(), discretisation_.bodies.end(),
                     [](const RigidBody& b) { return b.is_free(); });
}

void CableSystem::place_nodes(double t, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, double scale) {
  const auto& d = discretisation_;
  if (!d.bodies.empty()) {
    const double de = ramp_ > 0.0 && t > 0.0 && t < ramp_
                          ? 0.5 * std::numbers::pi / ramp_ * std::sin(std::numbers::pi * t / ramp_)
                          : 0.0;
    for (std::size_t b = 0; b < d.bodies.size(); ++b)
      if (!d.bodies[b].is_free()) body_states_[b] = d.bodies[b].prescribed_state(t, scale, de);
    for (const int i : body_nodes_) {
      const Node& node = d.nodes[static_cast<std::size_t>(i)];
      const RigidBodyState& s = body_states_[static_cast<std::size_t>(node.body)];
      const Eigen::Vector3d& p = d.bodies[static_cast<std::size_t>(node.body)]
                                     .connections()[static_cast<std::size_t>(node.connection)];
      position_.col(i) = s.point(p);
      velocity_.col(i) = s.point_velocity(p);
    }
  }
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    const Node& node = d.nodes[i];
    const auto col = static_cast<Eigen::Index>(i);
    if (node.free_index >= 0) {
      position_.col(col) = x.col(node.free_index);
      velocity_.col(col) = v.col(node.free_index);
    } else if (node.kind == NodeKind::prescribed) {
      // Ramped motion r0 + e(t) (r(t) - r0); its velocity includes e'(t) (r - r0), so that positions and
      // velocities stay consistent through the ramp.
      const vessel::PointState s = d.motions[i]->at(t);
      const double de = ramp_ > 0.0 && t > 0.0 && t < ramp_
                            ? 0.5 * std::numbers::pi / ramp_ * std::sin(std::numbers::pi * t / ramp_)
                            : 0.0;
      position_.col(col) = node.initial_position + scale * (s.position - node.initial_position);
      velocity_.col(col) = scale * s.velocity + de * (s.position - node.initial_position);
    }
  }
}

double CableSystem::excitation(double t) const noexcept {
  if (t <= 0.0) return ramp_ > 0.0 ? 0.0 : 1.0;
  if (t >= ramp_) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_));
}

void CableSystem::evaluate(double t, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, bool tangent,
                           Loads& out) {
  apply_winches(t);
  place_nodes(t, x, v, excitation(t));
  time_ = t;
  out.force.setZero();
  for (auto& m : out.mass)
    m.setZero();
  if (tangent) {
    out.stiffness.set_zero();
    out.damping.set_zero();
  }
  node_tangent_.setZero();
  contact_length_.setZero();
  out.connection_force.setZero();
  out.body_segments.clear();  // keeps its capacity: no allocation after the first evaluation
  out.prescribed_blocks.clear();
  const auto& d = discretisation_;
  const double rho = d.water_density, g = d.gravity;

  for (std::size_t si = 0; si < d.segments.size(); ++si) {
    const Segment& s = d.segments[si];
    const Eigen::Vector3d dr = position_.col(s.b) - position_.col(s.a);
    // A segment collapsed to a point (a slack vertical line held at both ends piles its nodes up, as
    // statics with a body held does from a guess at exactly the unstretched length) has no direction: it
    // carries nothing, and its tangent must not be NaN.
    const double l = std::max(dr.norm(), 1e-300);
    const Eigen::Vector3d t_hat = dr / l;
    const double strain = l / s.unstretched_length - 1.0;
    // d/dt (l / l0): the winch's change of l0 is not a stretching of the line.
    const double strain_rate =
        (t_hat.dot(velocity_.col(s.b) - velocity_.col(s.a)) - (l / s.unstretched_length) * s.length_rate) /
        s.unstretched_length;
    const auto [tension_value, slope] = tension(s, strain, strain_rate);
    out.tension[static_cast<Eigen::Index>(si)] = tension_value;

    const double area = 0.25 * std::numbers::pi * s.diameter * s.diameter;
    const double wet = wetted_fraction(position_(2, s.a), position_(2, s.b));
    // Half the segment's wet weight and its added mass go to each end.
    const double half_weight = 0.5 * (s.mass_per_length - rho * area * wet) * s.unstretched_length * g;
    const Matrix3 tt = t_hat * t_hat.transpose();
    const Matrix3 half_mass = 0.5 * s.unstretched_length *
                              (s.mass_per_length * identity +
                               rho * area * wet * (s.ca_normal * (identity - tt) + s.ca_tangential * tt));
    const Eigen::Vector3d axial = tension_value * t_hat;
    Matrix3 k_seg = Matrix3::Zero(), c_seg = Matrix3::Zero();
    if (tangent && (tension_value > 0.0 || s.ei > 0.0 || slope > 0.0)) {  // slope: at its length (tension())
      k_seg = (slope / s.unstretched_length) * tt + (tension_value / l) * (identity - tt);
      c_seg = (s.damping / s.unstretched_length) * tt;
    }
    for (const int end : {s.a, s.b}) {
      node_tangent_.col(end) += t_hat;
      contact_length_[end] += 0.5 * s.unstretched_length;
      const int f = d.nodes[static_cast<std::size_t>(end)].free_index;
      if (f < 0) {
        // A body connection takes what a free node would: the pull of the segment and its half weight.
        const Node& n = d.nodes[static_cast<std::size_t>(end)];
        const int other_free = d.nodes[static_cast<std::size_t>(end == s.a ? s.b : s.a)].free_index;
        if (n.kind == NodeKind::body) {
          out.connection_force.col(end) += (end == s.a ? axial : Eigen::Vector3d(-axial));
          out.connection_force(2, end) -= half_weight;
          if (tangent) out.body_segments.push_back({other_free, n.body, n.connection, k_seg, c_seg});
        } else if (tangent && n.kind == NodeKind::prescribed && other_free >= 0) {
          // The free end's force is +-T t_hat: its derivative in the prescribed end is minus that in its own.
          out.prescribed_blocks.push_back({end, other_free, -k_seg, -c_seg});
        }
        continue;
      }
      out.force.col(f) += (end == s.a ? axial : Eigen::Vector3d(-axial));
      out.force(2, f) -= half_weight;
      out.mass[static_cast<std::size_t>(f)] += half_mass;
      if (tangent) {
        out.stiffness.diagonal[static_cast<std::size_t>(f)] += k_seg;
        out.damping.diagonal[static_cast<std::size_t>(f)] += c_seg;
      }
    }
    if (tangent && pattern_.segment_edge[si] >= 0) {
      out.stiffness.coupling[static_cast<std::size_t>(pattern_.segment_edge[si])] -= k_seg;
      out.damping.coupling[static_cast<std::size_t>(pattern_.segment_edge[si])] -= c_seg;
    }
  }
  add_bending(d, position_, pattern_, tangent, out);
  add_node_loads(tangent, out);
  add_body_loads(tangent, out);
}

waves::WaterMotion CableSystem::body_water(const Eigen::Vector3d& r) const {
  if (static_) return steady_ != nullptr ? steady_->at(r, 0.0) : water_.at(r, 0.0);
  waves::WaterMotion w = water_.at(r, time_);
  const double e = excitation(time_);
  if (steady_ != nullptr && e < 1.0) {  // the waves ramp in as at the nodes (water_at)
    const waves::WaterMotion c = steady_->at(r, time_);
    w.velocity = c.velocity + e * (w.velocity - c.velocity);
    w.acceleration = c.acceleration + e * (w.acceleration - c.acceleration);
  }
  return w;
}

void CableSystem::add_body_loads(bool tangent, Loads& out) {
  const auto& d = discretisation_;
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    const RigidBody& body = d.bodies[b];
    const RigidBodyState& s = body_states_[b];
    // Fixed and prescribed bodies carry their line loads into whatever holds them: nothing to add up.
    if (!body.is_free()) continue;
    const bool wet = body.submerged(s);
    const waves::WaterMotion water = wet ? body_water(s.position) : waves::WaterMotion{};
    Vector6 tau = body.own_load(s, water);
    if (tangent) out.body_damping[b] = body.damping_tangent(s, water, drag_tangent_);
    const Eigen::Matrix3d rt = s.rotation().transpose();
    for (const int i : body_nodes_) {
      const Node& node = d.nodes[static_cast<std::size_t>(i)];
      if (node.body != static_cast<int>(b)) continue;
      const Eigen::Vector3d f = rt * out.connection_force.col(i);
      tau.head<3>() += f;
      tau.tail<3>() += body.connections()[static_cast<std::size_t>(node.connection)].cross(f);
    }
    out.body_load[b] = tau;
  }
}

void CableSystem::tensions(double t, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v,
                           Eigen::VectorXd& tension) {
  place_nodes(t, x, v, excitation(t));
  const auto& segments = discretisation_.segments;
  for (std::size_t si = 0; si < segments.size(); ++si) {
    const Segment& s = segments[si];
    const Eigen::Vector3d dr = position_.col(s.b) - position_.col(s.a);
    const double l = std::max(dr.norm(), 1e-300);  // a collapsed segment: see evaluate()
    const double rate =
        (dr.dot(velocity_.col(s.b) - velocity_.col(s.a)) / l - (l / s.unstretched_length) * s.length_rate) /
        s.unstretched_length;
    tension[static_cast<Eigen::Index>(si)] = this->tension(s, l / s.unstretched_length - 1.0, rate).first;
  }
}

waves::WaterMotion CableSystem::water_at(int node, const Eigen::Vector3d& r) {
  if (static_) return steady_ != nullptr ? steady_->at(r, 0.0) : water_.at(r, 0.0);
  auto& cached = water_cache_[static_cast<std::size_t>(node)];
  double& cached_time = water_cache_time_[static_cast<std::size_t>(node)];
  if (time_ == cached_time) return cached;
  cached_time = time_;
  waves::WaterMotion w = water_points_->at(static_cast<std::size_t>(node), r, time_);
  const double e = excitation(time_);
  if (steady_ != nullptr && e < 1.0) {  // ramp the waves in on top of the steady current
    const waves::WaterMotion c = steady_->at(r, time_);
    w.velocity = c.velocity + e * (w.velocity - c.velocity);
    w.acceleration = c.acceleration + e * (w.acceleration - c.acceleration);
  }
  return cached = w;
}

Eigen::Vector3d CableSystem::end_force(int line, bool end_b, const Eigen::VectorXd& tension) const {
  const auto& d = discretisation_;
  const auto& list = d.line_segments[static_cast<std::size_t>(line)];
  const int si = end_b ? list.back() : list.front();
  const Segment& s = d.segments[static_cast<std::size_t>(si)];
  const Eigen::Vector3d dr = position_.col(s.b) - position_.col(s.a);
  const Eigen::Vector3d t_hat = dr / dr.norm();
  const double half_weight =
      half_wet_weight(s, position_(2, s.a), position_(2, s.b), d.water_density, d.gravity);
  // At end B the line pulls towards A and the half segment hangs on the node; at end A the reverse.
  return (end_b ? -1.0 : 1.0) * tension[si] * t_hat - half_weight * Eigen::Vector3d::UnitZ();
}

double CableSystem::seabed_clearance() const {
  // The plane of Environment::seabed_z, its slope taken once: this runs at every recorded step.
  const auto& bed = environment_.seabed;
  const double tan_slope = std::tan(bed.slope);
  const double dx = tan_slope * std::cos(bed.slope_heading), dy = tan_slope * std::sin(bed.slope_heading);
  double least = std::numeric_limits<double>::infinity();
  for (const int i : discretisation_.free_nodes) {
    const Eigen::Vector3d r = position_.col(i);
    const double z_bed = -environment_.water_depth - r.x() * dx - r.y() * dy;
    // As the contact measures its penetration: along the normal of the (planar) seabed.
    least = std::min(least, (r.z() - z_bed) * seabed_normal_.z());
  }
  return least;
}

void CableSystem::add_node_loads(bool tangent, Loads& out) {
  const auto& d = discretisation_;
  const double rho = d.water_density, g = d.gravity;
  for (int f = 0; f < free_count(); ++f) {
    const int i = d.free_nodes[static_cast<std::size_t>(f)];
    const Node& node = d.nodes[static_cast<std::size_t>(i)];
    const Eigen::Vector3d r = position_.col(i);
    // Only a submerged node meets the water: in air there is no drag, inertia or buoyancy to evaluate.
    const bool submerged = r.z() <= 0.0;
    const waves::WaterMotion w = submerged ? water_at(i, r) : waves::WaterMotion{};
    const Eigen::Vector3d relative = w.velocity - velocity_.col(i);

    // Morison drag and fluid inertia of the half segments on either side, about the node's mean tangent.
    Eigen::Vector3d q = node_tangent_.col(i);
    const double qn = q.norm();
    q = qn > 0.0 ? Eigen::Vector3d(q / qn) : Eigen::Vector3d::UnitZ();
    if (submerged && contact_length_[i] > 0.0) {
      // A node's hydrodynamic line properties are those of its first adjacent segment (where two line types
      // meet at a node, the difference is a half segment's).
      const Segment* s =
          &d.segments[static_cast<std::size_t>(adjacent_segment_[static_cast<std::size_t>(i)])];
      const double half_length = contact_length_[i];
      const Matrix3 pt = q * q.transpose(), pn = identity - pt;
      const Eigen::Vector3d vt = pt * relative, vn = pn * relative;
      const double kn = 0.5 * rho * s->cd_normal * s->diameter * half_length;
      const double kt = 0.5 * rho * s->cd_tangential * std::numbers::pi * s->diameter * half_length;
      out.force.col(f) += kn * vn.norm() * vn + kt * vt.norm() * vt;
      const double volume = 0.25 * std::numbers::pi * s->diameter * s->diameter * half_length;
      out.force.col(f) +=
          rho * volume *
          ((1.0 + s->ca_normal) * (pn * w.acceleration) + (1.0 + s->ca_tangential) * (pt * w.acceleration));
      if (tangent && drag_tangent_)
        out.damping.diagonal[static_cast<std::size_t>(f)] +=
            kn * quadratic_drag_tangent(vn, pn) + kt * quadratic_drag_tangent(vt, pt);
    }

    if (node.body_mass > 0.0) {
      out.force(2, f) -= node.body_mass * g;
      out.mass[static_cast<std::size_t>(f)] += node.body_mass * identity;
      if (submerged) {
        out.force(2, f) += rho * node.body_volume * g;
        out.mass[static_cast<std::size_t>(f)].diagonal() += node.body_added_mass;
        for (int k = 0; k < 3; ++k) {
          out.force(k, f) += node.body_drag[k] * std::abs(relative[k]) * relative[k] +
                             (rho * node.body_volume + node.body_added_mass[k]) * w.acceleration[k];
          if (tangent && drag_tangent_)
            out.damping.diagonal[static_cast<std::size_t>(f)](k, k) +=
                2.0 * node.body_drag[k] * std::abs(relative[k]);
        }
      }
    }
    add_seabed(i, f, q, std::max(contact_length_[i], 1e-3), tangent, out);
  }
}

void CableSystem::add_seabed(int node, int f, const Eigen::Vector3d& tangent_dir, double contact_length,
                             bool tangent, Loads& out) const {
  const auto& bed = environment_.seabed;
  const Eigen::Vector3d r = position_.col(node), v = velocity_.col(node);
  // Environment::seabed_z with its cos, sin and tan taken once: this runs for every node at every
  // evaluation, and the three were a tenth of a linearisation's statics.
  const double along = r.x() * seabed_plane_[0] + r.y() * seabed_plane_[1];
  const double z_bed = -environment_.water_depth - along * seabed_plane_[2];
  // Penetration measured along the normal of the (planar) seabed.
  const double penetration = (z_bed - r.z()) * seabed_normal_.z();
  if (penetration <= 0.0) return;
  const Eigen::Vector3d& n = seabed_normal_;
  const double k = bed.stiffness * contact_length;
  const double m = out.mass[static_cast<std::size_t>(f)].trace() / 3.0;
  const double c = 2.0 * bed.damping_ratio * std::sqrt(k * m);
  const double vn = v.dot(n);
  const double normal = std::max(0.0, k * penetration - c * vn);  // the seabed pushes, never pulls
  out.force.col(f) += normal * n;
  if (tangent) {
    out.stiffness.diagonal[static_cast<std::size_t>(f)] += k * n * n.transpose();
    out.damping.diagonal[static_cast<std::size_t>(f)] += c * n * n.transpose();
  }
  // Regularised Coulomb friction, axial and lateral to the line: viscous below friction_velocity.
  const Eigen::Vector3d slip = v - vn * n;
  Eigen::Vector3d axial_dir = tangent_dir - tangent_dir.dot(n) * n;
  const double axial_norm = axial_dir.norm();
  axial_dir = axial_norm > 1e-12 ? Eigen::Vector3d(axial_dir / axial_norm) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d lateral_dir = n.cross(axial_dir);
  for (const auto& [dir, mu] :
       {std::pair{axial_dir, bed.friction_axial}, std::pair{lateral_dir, bed.friction_lateral}}) {
    if (mu <= 0.0) continue;
    const double u = slip.dot(dir);
    const double limit = mu * normal;
    const double force = std::abs(u) < bed.friction_velocity ? limit * u / bed.friction_velocity
                                                             : limit * (u > 0 ? 1.0 : -1.0);
    out.force.col(f) -= force * dir;
    if (tangent && std::abs(u) < bed.friction_velocity)
      out.damping.diagonal[static_cast<std::size_t>(f)] +=
          (limit / bed.friction_velocity) * dir * dir.transpose();
  }
}

double CableSystem::energy(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v) {
  Loads loads = make_loads();
  evaluate(time_, x, v, false, loads);
  double e = 0.0;
  for (int f = 0; f < free_count(); ++f)
    e += 0.5 * v.col(f).dot(loads.mass[static_cast<std::size_t>(f)] * v.col(f));
  const auto& d = discretisation_;
  const double rho = d.water_density, g = d.gravity;
  for (const Segment& s : d.segments) {
    const double l = (position_.col(s.b) - position_.col(s.a)).norm();
    const double strain = l / s.unstretched_length - 1.0;
    if ((strain > 0.0 || s.ei > 0.0) && s.curve == nullptr)
      e += 0.5 * s.ea * strain * strain * s.unstretched_length;
    const double half_weight = half_wet_weight(s, position_(2, s.a), position_(2, s.b), rho, g);
    for (const int end : {s.a, s.b})
      if (d.nodes[static_cast<std::size_t>(end)].free_index >= 0) e += half_weight * position_(2, end);
  }
  for (const int i : d.free_nodes) {
    const Node& n = d.nodes[static_cast<std::size_t>(i)];
    e += (n.body_mass - (position_(2, i) <= 0.0 ? rho * n.body_volume : 0.0)) * g * position_(2, i);
  }
  e += bending_energy(d, position_);
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    const RigidBody& body = d.bodies[b];
    if (!body.is_free()) continue;
    const RigidBodyState& s = body_states_[b];
    // Kinetic energy, the weight's potential at the CoG and the buoyancy's at the CoB while submerged.
    e += body.kinetic_energy(s) + body.mass() * g * s.position.z();
    if (body.submerged(s)) e -= rho * body.volume() * g * s.point(body.buoyancy_centre()).z();
  }
  return e;
}

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// Building nodes and segments from a model.
#include "seacable/cable/discretisation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "seacable/cable/line_properties.hpp"

namespace seacable::cable {
namespace {

/// The axial stiffness at small strain: EA, or the first slope of a tabulated curve.
double initial_stiffness(const model::LineType& type) {
  return type.tension_strain.size() >= 2 ? type.tension_strain[1][1] / type.tension_strain[1][0] : type.ea;
}

}  // namespace

Discretisation discretise(const model::Model& model) {
  Discretisation d;
  d.water_density = model.environment.water_density;
  d.gravity = model.environment.gravity;
  const double rho = d.water_density;

  // Points are nodes of their own, shared by the lines that meet there.
  std::map<std::string, int> point_node;
  auto node_of_point = [&](const std::string& name) {
    if (const auto it = point_node.find(name); it != point_node.end()) return it->second;
    const auto* p = model.find_point(name);
    if (p == nullptr) {
      const auto [body, connection] = model.find_connection(name);
      if (connection == nullptr) throw std::invalid_argument("unknown point " + name);
      Node n;
      n.kind = NodeKind::body;
      n.body = static_cast<int>(body - model.bodies.data());
      n.connection = static_cast<int>(connection - body->connections.data());
      n.initial_position = *model.end_position(name);
      d.nodes.push_back(n);
      return point_node[name] = static_cast<int>(d.nodes.size()) - 1;
    }
    Node n;
    n.point = static_cast<int>(p - model.points.data());
    n.initial_position = p->position;
    n.kind = p->kind == model::PointKind::free    ? NodeKind::free
             : p->kind == model::PointKind::fixed ? NodeKind::fixed
                                                  : NodeKind::prescribed;
    if (p->kind == model::PointKind::free) {
      n.body_mass = p->mass;
      n.body_volume = p->volume;
      n.body_added_mass = p->added_mass;
      n.body_drag = 0.5 * rho * p->cd.cwiseProduct(p->drag_area);
    }
    d.nodes.push_back(n);
    return point_node[name] = static_cast<int>(d.nodes.size()) - 1;
  };

  for (const auto& b : model.bodies)
    d.bodies.emplace_back(b, d.water_density, d.gravity);
  d.line_segments.resize(model.lines.size());
  for (std::size_t li = 0; li < model.lines.size(); ++li) {
    const model::Line& line = model.lines[li];
    const model::LineType& type = *model.find_line_type(line.line_type);
    const int a = node_of_point(line.end_a);
    const Eigen::Vector3d pa = d.nodes[a].initial_position;
    const Eigen::Vector3d pb = *model.end_position(line.end_b);

    // Break points along the line: its buoys, in arc-length order.
    std::vector<std::pair<double, int>> breaks;
    for (std::size_t bi = 0; bi < model.buoys.size(); ++bi)
      if (model.buoys[bi].line == line.name)
        breaks.emplace_back(model.buoys[bi].arc_length, static_cast<int>(bi));
    std::sort(breaks.begin(), breaks.end());
    std::vector<double> cuts{0.0};
    for (const auto& [s, bi] : breaks)
      cuts.push_back(s);
    cuts.push_back(line.length);

    const auto total = static_cast<double>(line.segments);
    int previous = a;
    double done = 0.0;  // segments placed so far, as a real count for proportional rounding
    for (std::size_t piece = 0; piece + 1 < cuts.size(); ++piece) {
      const double s0 = cuts[piece], s1 = cuts[piece + 1];
      done += total * (s1 - s0) / line.length;
      const int placed = static_cast<int>(d.line_segments[li].size());
      const int count = std::max(1, static_cast<int>(std::lround(done)) - placed);
      const double l0 = (s1 - s0) / count;
      for (int k = 1; k <= count; ++k) {
        const bool last_of_line = piece + 2 == cuts.size() && k == count;
        int next;
        if (last_of_line) {
          next = node_of_point(line.end_b);
        } else {
          Node n;
          const double s = s0 + k * l0;
          // Initial guess: straight between the end points, at the node's fraction of the length.
          n.initial_position = pa + (pb - pa) * (s / line.length);
          if (k == count) {  // a buoy sits here
            const model::Buoy& buoy = model.buoys[static_cast<std::size_t>(breaks[piece].second)];
            n.buoy = breaks[piece].second;
            n.body_mass = buoy.mass;
            n.body_volume = buoy.volume;
            n.body_added_mass = Eigen::Vector3d::Constant(buoy.added_mass);
            n.body_drag = Eigen::Vector3d::Constant(0.5 * rho * buoy.cd * buoy.drag_area);
          }
          d.nodes.push_back(n);
          next = static_cast<int>(d.nodes.size()) - 1;
        }
        Segment seg;
        seg.a = previous;
        seg.b = next;
        seg.unstretched_length = l0;
        seg.ea = initial_stiffness(type);
        seg.curve = type.tension_strain.size() >= 2 ? &type.tension_strain : nullptr;
        seg.damping = axial_damping_coefficient(type, l0);
        seg.mass_per_length = type.mass_per_length;
        seg.diameter = type.diameter;
        seg.cd_normal = type.cd_normal;
        seg.cd_tangential = type.cd_tangential;
        seg.ca_normal = type.ca_normal;
        seg.ca_tangential = type.ca_tangential;
        seg.ei = type.ei;
        seg.line = static_cast<int>(li);
        d.line_segments[li].push_back(static_cast<int>(d.segments.size()));
        d.segments.push_back(seg);
        previous = next;
      }
    }
  }

  d.motions.resize(d.nodes.size());
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    Node& n = d.nodes[i];
    if (n.kind == NodeKind::free) {
      n.free_index = d.free_count();
      d.free_nodes.push_back(static_cast<int>(i));
    } else if (n.kind == NodeKind::prescribed) {
      const auto& p = model.points[static_cast<std::size_t>(n.point)];
      if (p.motion)
        d.motions[i] = std::make_shared<vessel::RegularPointMotion>(p.position, *p.motion);
      else
        d.motions[i] = std::make_shared<vessel::Stationary>(p.position);
    }
  }
  return d;
}

}  // namespace seacable::cable

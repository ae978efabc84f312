// SPDX-License-Identifier: MIT
// The lumped-mass discretisation of a model: nodes (points and interior line nodes) joined by segments.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "seacable/cable/rigid_body.hpp"
#include "seacable/model/model.hpp"
#include "seacable/vessel/point_motion.hpp"

namespace seacable::cable {

/// Per-segment properties, in structure-of-arrays form for the force loop.
struct Segment {
  int a = 0, b = 0;               ///< node indices, a towards end A of its line
  double unstretched_length = 0;  ///< m
  double ea = 0;                  ///< N; for tabulated lines the first slope (used only for damping)
  const std::vector<model::StrainTension>* curve = nullptr;  ///< tabulated (strain, tension), or null
  double damping = 0;                                        ///< N s: tension per unit strain rate
  double mass_per_length = 0;                                ///< kg/m
  double diameter = 0;                                       ///< m
  double cd_normal = 0, cd_tangential = 0, ca_normal = 0, ca_tangential = 0;
  double ei = 0;           ///< N m^2: bending stiffness, 0 for wire rope
  double length_rate = 0;  ///< m/s: rate of change of the unstretched length (a winch end's)
  int line = 0;            ///< index of the model line it belongs to
};

/// body: a connection point of a rigid body, placed by the body's pose.
enum class NodeKind { free, fixed, prescribed, body };

/// A node: a line node, or a point of the model (anchor, crane tip, payload, buoy).
struct Node {
  NodeKind kind = NodeKind::free;
  int point = -1;       ///< index in model.points, or -1 for interior line nodes
  int buoy = -1;        ///< index in model.buoys when the node is a buoy
  int body = -1;        ///< index in Discretisation::bodies for a body connection node
  int connection = -1;  ///< index in that body's connections
  Eigen::Vector3d initial_position = Eigen::Vector3d::Zero();
  double body_mass = 0;    ///< kg: lumped body mass (payload, buoy), without line mass
  double body_volume = 0;  ///< m^3
  Eigen::Vector3d body_added_mass = Eigen::Vector3d::Zero();  ///< kg per global axis
  Eigen::Vector3d body_drag = Eigen::Vector3d::Zero();        ///< 0.5 rho Cd A per axis [kg/m]
  int free_index = -1;  ///< index among the free nodes (the integrator's unknowns), or -1
};

/// Node and segment tables of a whole model. Lines are split at their buoys; each line gets its segments
/// in order from end A to end B, and its node indices run the same way.
struct Discretisation {
  std::vector<Node> nodes;
  std::vector<Segment> segments;
  std::vector<int> free_nodes;  ///< node index of each free node, in unknown order
  std::vector<std::shared_ptr<const vessel::PointMotion>> motions;  ///< per node; set for prescribed nodes
  std::vector<std::vector<int>> line_segments;  ///< segment indices of each model line, A to B
  std::vector<RigidBody> bodies;                ///< the model's bodies, in its order
  double water_density = 1025, gravity = 9.80665;

  [[nodiscard]] int free_count() const { return static_cast<int>(free_nodes.size()); }
};

/// Builds the discretisation of a model that passed model::check. A buoy becomes a node at its arc length;
/// the segments of a line are spread over the pieces between buoys in proportion to their lengths.
[[nodiscard]] Discretisation discretise(const model::Model& model);

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// The loads on the free nodes of a discretised model: effective tension, weight and buoyancy, Morison drag
// and fluid inertia, seabed contact and friction, lumped bodies; with their tangent for implicit schemes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <vector>

#include "seacable/cable/bending.hpp"
#include "seacable/cable/block_system.hpp"
#include "seacable/cable/discretisation.hpp"
#include "seacable/cable/payout.hpp"
#include "seacable/cable/rigid_body.hpp"
#include "seacable/model/environment.hpp"
#include "seacable/waves/water_kinematics.hpp"

namespace seacable::cable {

/// What one evaluation produces, on the free nodes (columns in free-node order).
struct Loads {
  Eigen::Matrix3Xd force;     ///< N: net force on each free node
  std::vector<Matrix3> mass;  ///< kg: lumped mass with added mass, per free node
  Eigen::VectorXd tension;    ///< N: effective tension of each segment (< 0 only with bending stiffness)
  BlockSystem stiffness;      ///< N/m: -dF/dx (only when asked for)
  BlockSystem damping;        ///< N s/m: -dF/dv (only when asked for)
  /// N: per discretisation node that is a body connection (a column per node, zero elsewhere), the force
  /// the lines exert on the body there (global axes): the reaction to the load on the line's end.
  Eigen::Matrix3Xd connection_force;
  /// [N; N m]: per body, its total load in body axes about its CoG: its own loads (weight, buoyancy, fluid)
  /// and the connection forces; the Newton-Euler right-hand side without the gyroscopic terms.
  std::vector<Vector6> body_load;
  /// Per body, -d(own load)/d nu [N s/m; N m s], diagonal: its damping and drag (only with the tangent).
  std::vector<Vector6> body_damping;
  /// The stiffness and damping (-dF/dx, -dF/dv, global axes) of each segment that ends at a body
  /// connection, with the free node at its other end (-1: none): what the implicit scheme borders onto the
  /// node blocks (only when the tangent is asked for).
  struct BodySegment {
    int free_node, body, connection;
    Matrix3 stiffness, damping;
  };
  std::vector<BodySegment> body_segments;
  /// The tangent blocks that join a free node to a prescribed one, through a segment between them or a
  /// hinge that both belong to: K_fp = -dF_f/dx_p and C_fp = -dF_f/dv_p (global axes; a pair can appear
  /// more than once, the entries add up). What the frequency domain drives the free nodes with; the time
  /// domain does not read them (only when the tangent is asked for).
  struct PrescribedBlock {
    int node, free_node;  ///< the prescribed node (discretisation index), the free node (free index)
    Matrix3 stiffness, damping;
  };
  std::vector<PrescribedBlock> prescribed_blocks;
};

/// The second-order system M(x) a = F(t, x, v) on the free nodes. Integrators see only this interface.
/// Owns its workspace: evaluate() allocates nothing.
class CableSystem {
 public:
  /// `water` is the full water motion (current and waves); `steady`, when given, its steady part (the
  /// current): statics sees only that, and the unsteady part is ramped in with the excitation.
  CableSystem(Discretisation discretisation, const model::Environment& environment,
              const waves::WaterKinematics& water, const waves::WaterKinematics* steady = nullptr);

  /// The poses of the free bodies for the next evaluations (those of fixed and prescribed bodies follow
  /// from the time); one state per body of the discretisation.
  void set_bodies(const std::vector<RigidBodyState>& states);
  /// Every body's pose as of the last evaluation (prescribed ones at its time).
  [[nodiscard]] const std::vector<RigidBodyState>& body_states() const noexcept { return body_states_; }
  [[nodiscard]] const std::vector<RigidBody>& bodies() const noexcept { return discretisation_.bodies; }
  [[nodiscard]] bool has_free_bodies() const noexcept;

  /// While true (statics), loads use the steady water only and nothing is cached.
  void set_static(bool value) noexcept { static_ = value; }
  /// While false, the damping blocks leave out the tangent of the quadratic drag (of the line and of
  /// bodies): the frequency domain replaces it by its equivalent linearisation at the response amplitude.
  void set_drag_tangent(bool value) noexcept { drag_tangent_ = value; }

  [[nodiscard]] int free_count() const noexcept { return discretisation_.free_count(); }
  [[nodiscard]] const Discretisation& discretisation() const noexcept { return discretisation_; }
  /// A winch at end B of `line`: its end segment's unstretched length follows the schedule.
  void add_winch(int line, std::shared_ptr<const LineLength> schedule);
  /// The discretisation, for regridding at winch ends; call rebuild() after changing it.
  [[nodiscard]] Discretisation& mutable_discretisation() noexcept { return discretisation_; }
  /// Recomputes what depends on the node and segment sets (edges, adjacency, workspaces).
  void rebuild();
  /// Lines with a winch, and the nominal segment length of each [m].
  struct Winch {
    int line;
    std::shared_ptr<const LineLength> schedule;
    double nominal_length;
    double other_segments_length = 0.0;  ///< m: unstretched length of the line but its end segment
  };
  [[nodiscard]] const std::vector<Winch>& winches() const noexcept { return winches_; }

  /// Free-node edges (i < j) for the block pattern of the tangent matrices: the segments with two free
  /// ends, then the (i-1, i+1) pairs that bending couples.
  [[nodiscard]] const std::vector<std::pair<int, int>>& edges() const noexcept { return edges_; }

  /// Initial positions of the free nodes (the discretisation's straight-line guess).
  [[nodiscard]] Eigen::Matrix3Xd initial_positions() const;

  /// Loads at time t for free-node positions x and velocities v; prescribed nodes follow their motion,
  /// ramped in about their initial position (see set_ramp). With `tangent`, also the stiffness and damping
  /// blocks.
  void evaluate(double t, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, bool tangent, Loads& out);

  /// The excitation (prescribed motion about the initial positions) grows as 0.5 (1 - cos(pi t / ramp))
  /// over `ramp` seconds: smooth in velocity, so the start-up sends no impulse down the line. 0 = none.
  void set_ramp(double ramp) noexcept { ramp_ = ramp; }
  [[nodiscard]] double excitation(double t) const noexcept;

  /// Only the segment tensions at (t, x, v): the cheap evaluation for recording the end of a step.
  void tensions(double t, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, Eigen::VectorXd& tension);

  /// Effective tension at an end of a line, as a load cell there would measure it: the end segment's tension
  /// plus the half segment's wet weight that the lumping puts on the end node (the segment tension itself
  /// is that of the segment's middle). Uses the node positions of the last evaluation.
  [[nodiscard]] double end_tension(int line, bool end_b, const Eigen::VectorXd& tension) const {
    return end_force(line, end_b, tension).norm();
  }
  /// The force vector of end_tension: what the line exerts on its end's node (global axes) [N].
  [[nodiscard]] Eigen::Vector3d end_force(int line, bool end_b, const Eigen::VectorXd& tension) const;
  /// The least distance of a free node above the seabed, along the seabed's normal, at the node positions
  /// of the last evaluation [m]; < 0 is a penetration. +infinity without free nodes.
  [[nodiscard]] double seabed_clearance() const;

  /// Loads storage of the right shape.
  [[nodiscard]] Loads make_loads() const;

  /// Positions and velocities of all nodes after the last evaluate() (free and constrained).
  [[nodiscard]] const Eigen::Matrix3Xd& node_positions() const noexcept { return position_; }
  [[nodiscard]] const Eigen::Matrix3Xd& node_velocities() const noexcept { return velocity_; }

  /// Mechanical energy for conservation checks: kinetic (with added mass), elastic, and the potential of
  /// the wet weight; constrained nodes are taken as they were at the last evaluate().
  [[nodiscard]] double energy(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v);

  /// Tension of a segment at given strain and strain rate (tension-only, with damping) [N], and its
  /// derivative with respect to strain [N].
  static std::pair<double, double> tension(const Segment& s, double strain, double strain_rate);

 private:
  void apply_winches(double t);
  void place_nodes(double t, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v, double scale);
  void add_body_loads(bool tangent, Loads& out);
  [[nodiscard]] waves::WaterMotion body_water(const Eigen::Vector3d& r) const;
  void add_node_loads(bool tangent, Loads& out);
  [[nodiscard]] waves::WaterMotion water_at(int node, const Eigen::Vector3d& r);
  void add_seabed(int node, int f, const Eigen::Vector3d& tangent_dir, double contact_length, bool tangent,
                  Loads& out) const;

  Discretisation discretisation_;
  model::Environment environment_;
  const waves::WaterKinematics& water_;
  const waves::WaterKinematics* steady_;
  bool static_ = false;
  bool drag_tangent_ = true;
  /// Water motion at each node, kept for the Newton iterations of one implicit step: they evaluate the
  /// loads at one time with positions that differ by the iteration's corrections (millimetres), and the
  /// wave kinematics, the costliest part of a run in waves, need not follow them.
  std::vector<waves::WaterMotion> water_cache_;
  std::vector<double> water_cache_time_;  ///< per node: the time its cached water motion is for
  /// The wave kinematics per node, updated from the node's previous evaluation (one slot per node, reset
  /// when rebuild() regrids).
  std::unique_ptr<waves::MovingPointKinematics> water_points_;
  std::vector<std::pair<int, int>> edges_;
  BendingPattern pattern_;  ///< edge index per segment (-1 when an end is constrained) and per hinge
  std::vector<int> adjacent_segment_;  ///< per node, the first segment that touches it
  double time_ = 0.0;                  ///< time of the evaluation in progress
  double ramp_ = 0.0;
  std::vector<Winch> winches_;
  Eigen::Matrix3Xd position_, velocity_;  ///< all nodes
  std::vector<RigidBodyState> body_states_;
  std::vector<int> body_nodes_;  ///< the nodes that are body connections
  // Per-node accumulators filled by the segment pass.
  Eigen::Matrix3Xd node_tangent_;   ///< sum of adjacent unit tangents
  Eigen::VectorXd contact_length_;  ///< half lengths of adjacent segments [m]
  Eigen::Vector3d seabed_normal_;
  std::array<double, 3> seabed_plane_{};  ///< cos, sin of the slope heading, tan of the slope
};

}  // namespace seacable::cable

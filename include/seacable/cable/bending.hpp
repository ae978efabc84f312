// SPDX-License-Identifier: MIT
// Bending stiffness (EI) of lines: conservative discrete-curvature forces on the nodes, and their tangent.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "seacable/cable/discretisation.hpp"

namespace seacable::cable {

struct Loads;  // cable_system.hpp

/// Bending energy [J] of all lines, for node positions `positions` (3 x nodes, column = node index).
///
/// Every interior node i of a line whose two adjacent segments a (towards end A) and b both have ei > 0 is
/// a hinge of energy
///   E_i = EI_i kappa_i^2 lbar_i / 2 = (EI_i / lbar_i) (1 - cos theta_i),
///   kappa_i = 2 sin(theta_i / 2) / lbar_i,  lbar_i = (l0_a + l0_b) / 2,
///   EI_i = (ei_a l0_a + ei_b l0_b) / (l0_a + l0_b),
/// with theta_i the angle between the two segments and l0 their unstretched lengths. kappa_i is the
/// curvature of MoorDyn v2 (source/Misc.cpp GetCurvature: 4 / (l_a + l_b) sqrt((1 - q_a.q_b) / 2)); it is
/// exact for nodes on a circular arc (chord l, radius R: 2 sin(theta / 2) / l = 1 / R). EI_i is the stiffness
/// of the node's share of the line, half of each segment, so that E_i is the integral of EI kappa^2 / 2 over
/// it. Lengths are unstretched so that the energy depends on the segment directions only and adds no axial
/// force (the stretch changes the curvature by the strain, well under 1 %).
///
/// Moments are zero where a hinge is missing: at the ends of every line (pinned to their points: lines
/// meeting at a point, body or anchor carry no moment across it) and at a node next to a segment with
/// ei = 0 (a wire rope joined to an umbilical is a hinge). Buoys are nodes inside their line: the line
/// bends through them.
[[nodiscard]] double bending_energy(const Discretisation& d, const Eigen::Matrix3Xd& positions);

/// Where add_bending puts its tangent in the block pattern of CableSystem.
struct BendingPattern {
  std::vector<int> segment_edge;  ///< per segment: the edge joining its two ends, -1 when one is constrained
  std::vector<int> hinge_edge;    ///< per hinge (bending_energy's order): the edge (i-1, i+1), or -1
};

/// Fills pattern.hinge_edge for pattern.segment_edge and `edges`: every hinge whose neighbours i-1 and
/// i+1 are both free couples them, and the edge is appended to `edges` unless it is there already.
void add_hinge_edges(const Discretisation& d, std::vector<std::pair<int, int>>& edges,
                     BendingPattern& pattern);

/// Adds the bending forces F = -dE/dx of bending_energy to out.force (3 x free nodes, by Node::free_index;
/// forces on fixed and prescribed nodes are dropped). With `tangent`, adds the exact stiffness -dF/dx (the
/// Hessian of the energy) to out.stiffness on `pattern`: the diagonal blocks, the coupling of every segment
/// with two free ends and that of every hinge's two neighbours; and appends the blocks that join a free node
/// to a prescribed one to out.prescribed_blocks. No damping; allocates nothing (once that list has its
/// capacity). `out.stiffness` must have the pattern's edges when `tangent` is set.
void add_bending(const Discretisation& d, const Eigen::Matrix3Xd& positions, const BendingPattern& pattern,
                 bool tangent, Loads& out);

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// Bending stiffness (EI) of lines: conservative discrete-curvature forces on the nodes, and their tangent.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "seacable/cable/cable_system.hpp"
#include "seacable/cable/discretisation.hpp"

namespace seacable::cable {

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

/// Adds the bending forces F = -dE/dx of bending_energy to out.force (3 x free nodes, by Node::free_index;
/// forces on fixed and prescribed nodes are dropped). With `tangent`, adds the stiffness -dF/dx to
/// out.stiffness on the pattern of CableSystem: the diagonal blocks, and the coupling block of every
/// segment with two free ends, `segment_edge[s]` being that segment's edge index in out.stiffness.edges
/// (-1 when an end is constrained). Each hinge also couples its two neighbours i-1 and i+1, which the
/// block-tridiagonal pattern has no room for; that block is replaced by a positive semi-definite bound on
/// the diagonal (see bending.cpp), which keeps the tangent positive definite where the exact one is but
/// makes it approximate. Newton then converges linearly: each iteration multiplies the error by about
/// 4 (EI / l^3) / D, with D the Newton matrix's diagonal, while that is small, and by less than 1 always.
/// For generalised-alpha D = m l / ((1 - alpha_f) beta dt^2): the factor is 4 (1 - alpha_f) beta EI dt^2 /
/// (m l^4). No damping; allocates nothing. `out.stiffness` must have the pattern when `tangent` is set.
void add_bending(const Discretisation& d, const Eigen::Matrix3Xd& positions,
                 const std::vector<int>& segment_edge, bool tangent, Loads& out);

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// The cable system linearised about its static equilibrium: M u'' + C u' + K u = f for small motions u of
// the free nodes, with the quadratic drag kept apart as scalar terms for equivalent linearisation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "seacable/cable/block_system.hpp"
#include "seacable/cable/discretisation.hpp"
#include "seacable/cable/statics.hpp"
#include "seacable/model/model.hpp"

namespace seacable::frequency {

using Matrix3 = Eigen::Matrix3d;

/// One quadratic drag force along a fixed direction e at a free node: f = k |w| w e with w = e . (water
/// velocity - node velocity). A line node has three (its mean tangent and two normals: "per node and
/// direction"), a body node three more along the global axes.
struct DragTerm {
  int free = 0;                                          ///< free-node index
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit vector
  double coefficient = 0.0;                              ///< kg/m: 0.5 rho Cd A (times the node's length)
  double current = 0.0;                                  ///< m/s: the mean relative velocity along e
};

/// How a prescribed point's motion drives the free nodes: the force on them for a unit displacement
/// (stiffness) and velocity (damping) of the point along each global axis; columns x, y, z. Assembled from
/// the tangent's blocks between the point and its neighbours (axial, geometric, bending and axial damping),
/// with the two terms the point's position adds to its free neighbour's force beyond them: the current's
/// drag turning with the neighbour's mean tangent, and the wet weight of a segment through the surface.
struct PrescribedCoupling {
  int node = 0;             ///< node index in the discretisation
  int point = -1;           ///< model point index
  Eigen::MatrixXd force;    ///< N/m: 3 free_count x 3, dF_free / dx_point (-K_fp)
  Eigen::MatrixXd damping;  ///< N s/m: 3 free_count x 3, dF_free / dv_point (-C_fp)
};

/// The linearised system. Damping holds the linear damping of the model (axial structural damping, seabed
/// damping and its regularised friction); the drag is in `drag`, linearised per frequency or per sea state.
struct LinearModel {
  cable::Discretisation discretisation;
  cable::StaticsResult statics;
  Eigen::Matrix3Xd positions;     ///< m: every node at equilibrium
  Eigen::Matrix3Xd node_tangent;  ///< unit mean tangent of each node (for axial/transverse shares)
  std::vector<Matrix3> mass;      ///< kg: per free node, structural plus added and body mass
  cable::BlockSystem stiffness;   ///< N/m: elastic, geometric, bending, seabed
  cable::BlockSystem damping;     ///< N s/m: the linear damping
  std::vector<DragTerm> drag;
  std::vector<PrescribedCoupling> prescribed;
  std::vector<double> segment_slope;  ///< N: dT/dstrain of each segment at equilibrium (0 when slack)

  [[nodiscard]] int free_count() const { return discretisation.free_count(); }
};

/// Statics (with the current's mean drag) and the linearisation about it. Prescribed points stay at their
/// input positions for statics; their motion is the excitation of the frequency domain. Throws
/// std::runtime_error when statics does not converge.
[[nodiscard]] LinearModel linearise(const model::Model& model);

}  // namespace seacable::frequency

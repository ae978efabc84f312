// SPDX-License-Identifier: MIT
// Discrete bending: hinge energy (EI / lbar)(1 - cos theta) at interior line nodes, gradient, Hessian.
#include "seacable/cable/bending.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "seacable/cable/cable_system.hpp"

namespace seacable::cable {
namespace {

/// An interior line node i with bending stiffness, between nodes `prev` (i-1, towards end A) and `next`.
struct Hinge {
  int prev, node, next;
  int segment_a, segment_b;  ///< segments (prev, node) and (node, next)
  double stiffness;          ///< EI_i / lbar_i [N m]
};

/// Calls f(hinge) for every hinge of every line (the nodes that bending_energy documents).
template <class F>
void for_each_hinge(const Discretisation& d, F&& f) {
  std::size_t index = 0;
  for (const auto& line : d.line_segments) {
    for (std::size_t k = 1; k < line.size(); ++k) {
      const int sa = line[k - 1], sb = line[k];
      const Segment& a = d.segments[static_cast<std::size_t>(sa)];
      const Segment& b = d.segments[static_cast<std::size_t>(sb)];
      if (a.ei <= 0.0 || b.ei <= 0.0) continue;
      const double la = a.unstretched_length, lb = b.unstretched_length;
      const double lbar = 0.5 * (la + lb);
      const double ei = (a.ei * la + b.ei * lb) / (la + lb);
      f(Hinge{a.a, a.b, b.b, sa, sb, ei / lbar}, index++);
    }
  }
}

/// Adds a block of the Hessian between nodes p and q (rows p, columns q) to the coupling of their segment,
/// stored at (row min, column max) of the two free indices.
void add_coupling(BlockSystem& k, int edge, int fp, int fq, const Matrix3& h_pq) {
  if (edge < 0) return;
  if (fp < fq)
    k.coupling[static_cast<std::size_t>(edge)] += h_pq;
  else
    k.coupling[static_cast<std::size_t>(edge)] += h_pq.transpose();
}

}  // namespace

double bending_energy(const Discretisation& d, const Eigen::Matrix3Xd& positions) {
  double e = 0.0;
  for_each_hinge(d, [&](const Hinge& h, std::size_t) {
    const Eigen::Vector3d t1 = (positions.col(h.node) - positions.col(h.prev)).normalized();
    const Eigen::Vector3d t2 = (positions.col(h.next) - positions.col(h.node)).normalized();
    // 1 - cos theta = |t2 - t1|^2 / 2 for unit vectors, without the cancellation of 1 - t1.t2 at small
    // angles.
    e += 0.5 * h.stiffness * (t2 - t1).squaredNorm();
  });
  return e;
}

void add_hinge_edges(const Discretisation& d, std::vector<std::pair<int, int>>& edges,
                     BendingPattern& pattern) {
  std::map<std::pair<int, int>, int> known;
  for (std::size_t e = 0; e < edges.size(); ++e)
    known.emplace(edges[e], static_cast<int>(e));
  pattern.hinge_edge.clear();
  for_each_hinge(d, [&](const Hinge& h, std::size_t) {
    const int fp = d.nodes[static_cast<std::size_t>(h.prev)].free_index;
    const int fq = d.nodes[static_cast<std::size_t>(h.next)].free_index;
    // i-1 or i+1 constrained: the coupling is not in the free system at all (a prescribed node's goes to
    // Loads::prescribed_blocks, add_bending).
    if (fp < 0 || fq < 0) {
      pattern.hinge_edge.push_back(-1);
      return;
    }
    const std::pair<int, int> edge{std::min(fp, fq), std::max(fp, fq)};
    const auto [it, added] = known.emplace(edge, static_cast<int>(edges.size()));
    if (added) edges.push_back(edge);
    pattern.hinge_edge.push_back(it->second);
  });
}

void add_bending(const Discretisation& d, const Eigen::Matrix3Xd& positions, const BendingPattern& pattern,
                 bool tangent, Loads& out) {
  const Matrix3 identity = Matrix3::Identity();
  const std::vector<int>& segment_edge = pattern.segment_edge;
  for_each_hinge(d, [&](const Hinge& h, std::size_t hinge) {
    // E = c (1 - t1.t2), t = e / |e| for the segment vectors e1 = x_i - x_{i-1}, e2 = x_{i+1} - x_i;
    // dt1/de1 = P1 / l1 with P = I - t t^T and l the current lengths, so
    //   dE/de1 = -(c / l1) P1 t2,  dE/de2 = -(c / l2) P2 t1,
    // and F_{i-1} = dE/de1, F_{i+1} = -dE/de2, F_i = -(F_{i-1} + F_{i+1}).
    const Eigen::Vector3d e1 = positions.col(h.node) - positions.col(h.prev);
    const Eigen::Vector3d e2 = positions.col(h.next) - positions.col(h.node);
    const double l1 = e1.norm(), l2 = e2.norm();
    const Eigen::Vector3d t1 = e1 / l1, t2 = e2 / l2;
    const Eigen::Vector3d dt = t2 - t1;
    // P1 t2 = P1 (t2 - t1) and P2 t1 = -P2 (t2 - t1): both are O(theta) and computed without cancellation.
    const Eigen::Vector3d w1 = dt - t1 * t1.dot(dt);
    const Eigen::Vector3d w2 = -(dt - t2 * t2.dot(dt));
    const double c = h.stiffness;
    const Eigen::Vector3d f_prev = -(c / l1) * w1;
    const Eigen::Vector3d f_next = (c / l2) * w2;
    const int fp = d.nodes[static_cast<std::size_t>(h.prev)].free_index;
    const int fi = d.nodes[static_cast<std::size_t>(h.node)].free_index;
    const int fq = d.nodes[static_cast<std::size_t>(h.next)].free_index;
    if (fp >= 0) out.force.col(fp) += f_prev;
    if (fi >= 0) out.force.col(fi) -= f_prev + f_next;
    if (fq >= 0) out.force.col(fq) += f_next;
    if (!tangent) return;

    // Second derivatives in the segment vectors (A21 = A12^T):
    //   A11 = (c / l1^2) (w1 t1^T + t1 w1^T + cos theta P1),  A22 likewise with 2 for 1,
    //   A12 = -(c / (l1 l2)) P1 P2,
    // and with e1 = x_i - x_{i-1}, e2 = x_{i+1} - x_i the node blocks H = d2E/dx dx = -dF/dx are
    //   H_pp = A11, H_pi = A12 - A11, H_ii = A11 - A12 - A21 + A22, H_iq = A12 - A22, H_qq = A22,
    //   H_pq = -A12.
    const double cos_theta = t1.dot(t2);
    const Matrix3 p1 = identity - t1 * t1.transpose(), p2 = identity - t2 * t2.transpose();
    const Matrix3 a11 = (c / (l1 * l1)) * (w1 * t1.transpose() + t1 * w1.transpose() + cos_theta * p1);
    const Matrix3 a22 = (c / (l2 * l2)) * (w2 * t2.transpose() + t2 * w2.transpose() + cos_theta * p2);
    // P1 P2 = I - t1 t1^T - t2 t2^T + cos(theta) t1 t2^T, without the 3x3 product.
    const Matrix3 a12 = -(c / (l1 * l2)) * (p2 - t1 * (t1 - cos_theta * t2).transpose());
    auto& k = out.stiffness;
    if (fp >= 0) k.diagonal[static_cast<std::size_t>(fp)] += a11;
    if (fi >= 0) k.diagonal[static_cast<std::size_t>(fi)] += a11 - a12 - a12.transpose() + a22;
    if (fq >= 0) k.diagonal[static_cast<std::size_t>(fq)] += a22;
    add_coupling(k, segment_edge[static_cast<std::size_t>(h.segment_a)], fp, fi, a12 - a11);
    add_coupling(k, segment_edge[static_cast<std::size_t>(h.segment_b)], fi, fq, a12 - a22);

    // H_pq = -A12 joins i-1 and i+1: the second-neighbour edge of the pattern. Without it the tangent is
    // not the Hessian, and no tridiagonal substitute is both exact and definite: on a straight line the
    // bending stiffness of a transverse mode of wavenumber q is (EI / l^3)(2 - 2 cos ql)^2, O(q^4) only by
    // the cancellation that H_pq takes part in.
    add_coupling(k, pattern.hinge_edge[hinge], fp, fq, -a12);

    // The blocks H_rc that join a free node r to a prescribed node c (the rest of H above, left out of the
    // free system): the frequency domain's excitation through the line's bending.
    const auto to_prescribed = [&](int row_free, int column, const Matrix3& h_rc) {
      if (row_free >= 0 && d.nodes[static_cast<std::size_t>(column)].kind == NodeKind::prescribed)
        out.prescribed_blocks.push_back({column, row_free, h_rc, Matrix3::Zero()});
    };
    to_prescribed(fi, h.prev, a12.transpose() - a11);  // H_ip = A21 - A11
    to_prescribed(fq, h.prev, -a12.transpose());       // H_qp = -A21
    to_prescribed(fp, h.node, a12 - a11);              // H_pi
    to_prescribed(fq, h.node, a12.transpose() - a22);  // H_qi = A21 - A22
    to_prescribed(fi, h.next, a12 - a22);              // H_iq
    to_prescribed(fp, h.next, -a12);                   // H_pq
  });
}

}  // namespace seacable::cable

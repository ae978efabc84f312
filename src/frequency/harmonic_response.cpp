// SPDX-License-Identifier: MIT
// One complex solve per drag iteration: (K - omega^2 M + i omega (C + C_drag)) X = f.
#include "seacable/frequency/harmonic_response.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "seacable/cable/segment_loads.hpp"
#include "seacable/frequency/drag_linearisation.hpp"

namespace seacable::frequency {
namespace {

/// The wet half weight the lumping hangs on a segment's end node [N] (as CableSystem::end_tension).
double half_weight(const cable::Discretisation& d, const cable::Segment& s, double za, double zb) {
  return cable::half_wet_weight(s, za, zb, d.water_density, d.gravity);
}

/// Whether no matrix of the linear model couples two global axes (exact zeros off every block's diagonal
/// and every drag term along an axis): a line straight along an axis, as a lift hanging plumb in still
/// water, whose three directions then move independently.
bool axes_apart(const LinearModel& lm) {
  const auto diagonal = [](const Matrix3& m) {
    return m(0, 1) == 0.0 && m(0, 2) == 0.0 && m(1, 0) == 0.0 && m(1, 2) == 0.0 && m(2, 0) == 0.0 &&
           m(2, 1) == 0.0;
  };
  const auto all = [&](const std::vector<Matrix3>& blocks) {
    return std::all_of(blocks.begin(), blocks.end(), diagonal);
  };
  if (!all(lm.mass) || !all(lm.stiffness.diagonal) || !all(lm.stiffness.coupling) ||
      !all(lm.damping.diagonal) || !all(lm.damping.coupling))
    return false;
  return std::all_of(lm.drag.begin(), lm.drag.end(),
                     [](const DragTerm& t) { return (t.direction.array() != 0.0).count() <= 1; });
}

}  // namespace

double static_end_tension(const LinearModel& model, int line, bool end_b) {
  const auto& d = model.discretisation;
  const auto& list = d.line_segments[static_cast<std::size_t>(line)];
  const int si = end_b ? list.back() : list.front();
  const cable::Segment& s = d.segments[static_cast<std::size_t>(si)];
  const Eigen::Vector3d t = (model.positions.col(s.b) - model.positions.col(s.a)).normalized();
  const double w = half_weight(d, s, model.positions(2, s.a), model.positions(2, s.b));
  return ((end_b ? -1.0 : 1.0) * model.statics.tension[si] * t - w * Eigen::Vector3d::UnitZ()).norm();
}

Complex end_tension_amplitude(const LinearModel& model, int line, bool end_b, const Matrix3Xc& node_motion,
                              const Eigen::VectorXcd& tension) {
  const auto& d = model.discretisation;
  const auto& list = d.line_segments[static_cast<std::size_t>(line)];
  const int si = end_b ? list.back() : list.front();
  const cable::Segment& s = d.segments[static_cast<std::size_t>(si)];
  const Eigen::Vector3d dr = model.positions.col(s.b) - model.positions.col(s.a);
  const double l = dr.norm();
  const Eigen::Vector3d t = dr / l;
  const double t0 = model.statics.tension[si];
  const double sign = end_b ? -1.0 : 1.0;
  const Eigen::Vector3d pull =
      sign * t0 * t -
      half_weight(d, s, model.positions(2, s.a), model.positions(2, s.b)) * Eigen::Vector3d::UnitZ();
  // d|p| = p^ . dp, dp = sign (dT t + T (I - t t^T) du / l): the tension's change and the segment's turn.
  const Eigen::Vector3cd du = node_motion.col(s.b) - node_motion.col(s.a);
  const Eigen::Vector3cd turn = (du - t * t.dot(du)) * (t0 / l);
  const Eigen::Vector3cd dp = sign * (tension[si] * t.cast<Complex>() + turn);
  return pull.normalized().cast<Complex>().dot(dp);  // dot() conjugates its left side, which is real
}

HarmonicSolver::HarmonicSolver(const LinearModel& model)
    : model_(model),
      solver_(model.free_count(), model.stiffness.edges),
      axes_apart_(solver_.is_chain() && axes_apart(model)),
      lanes_(axes_apart_ && solver_.is_tridiagonal()) {
  const auto n = static_cast<std::size_t>(model.free_count());
  for (std::size_t i = 0; i < model.discretisation.nodes.size(); ++i)
    if (model.discretisation.nodes[i].free_index < 0) held_nodes_.push_back(static_cast<int>(i));
  if (lanes_) {
    axis_lanes_.diagonal.assign(3 * n, ComplexLanes{});
    axis_lanes_.coupling.assign(3 * model.stiffness.edges.size(), ComplexLanes{});
    for (std::size_t e = 0; e < model.stiffness.coupling.size(); ++e)
      for (int d = 0; d < 3; ++d)
        axis_lanes_.coupling[3 * e + static_cast<std::size_t>(d)].re =
            Eigen::Array2d::Constant(model.stiffness.coupling[e](d, d));
    lanes_rhs_.assign(3 * n, ComplexLanes{});
  } else if (axes_apart_) {
    axes_.diagonal.assign(n, Eigen::Vector3cd::Zero());
    axes_.coupling.assign(model.stiffness.edges.size(), Eigen::Vector3cd::Zero());
  } else {
    a_.diagonal.assign(n, Matrix3c::Zero());
    a_.coupling.assign(model.stiffness.edges.size(), Matrix3c::Zero());
    a_.edges = model.stiffness.edges;
  }
  // What every frequency shares, computed once: each solve was a third assembly and bookkeeping.
  for (const DragTerm& term : model.drag)
    drag_outer_.push_back(term.direction * term.direction.transpose());
  if (axes_apart_) {
    for (std::size_t u = 0; u < n; ++u) {
      axis_stiffness_.push_back(model.stiffness.diagonal[u].diagonal());
      axis_mass_.push_back(model.mass[u].diagonal());
      axis_damping_.push_back(model.damping.diagonal[u].diagonal());
    }
    for (std::size_t e = 0; e < model.stiffness.coupling.size(); ++e) {
      axis_stiffness_coupling_.push_back(model.stiffness.coupling[e].diagonal());
      axis_damping_coupling_.push_back(model.damping.coupling[e].diagonal());
    }
    for (std::size_t j = 0; j < model.drag.size(); ++j) {
      Eigen::Index axis = 0;  // the axis the term lies along (axes_apart: the others are 0)
      model.drag[j].direction.cwiseAbs().maxCoeff(&axis);
      axis_drag_.push_back(
          {static_cast<std::size_t>(model.drag[j].free), static_cast<int>(axis), drag_outer_[j](axis, axis)});
    }
  }
  for (const PrescribedCoupling& pc : model.prescribed) {
    std::vector<int> rows;  // the free nodes the point pulls on: its neighbours along the line
    for (int f = 0; f < static_cast<int>(n); ++f)
      if (!pc.force.middleRows(3 * f, 3).isZero(0.0) || !pc.damping.middleRows(3 * f, 3).isZero(0.0))
        rows.push_back(f);
    coupled_rows_.push_back(std::move(rows));
  }
  const auto& d = model.discretisation;
  segment_tangent_.resize(3, static_cast<Eigen::Index>(d.segments.size()));
  for (std::size_t si = 0; si < d.segments.size(); ++si) {
    const cable::Segment& s = d.segments[si];
    const Eigen::Vector3d dr = model.positions.col(s.b) - model.positions.col(s.a);
    segment_tangent_.col(static_cast<Eigen::Index>(si)) = dr / dr.norm();
  }
}

HarmonicResponse HarmonicSolver::solve_linear(double omega, const std::vector<PointExcitation>& excitation,
                                              const std::vector<double>& drag_damping) {
  HarmonicResponse r;
  solve_linear(omega, excitation, drag_damping, r);
  return r;
}

void HarmonicSolver::excite(double omega, const std::vector<PointExcitation>& excitation,
                            const std::vector<double>& drag_damping, HarmonicResponse& r) const {
  const LinearModel& lm = model_;
  // Into r's own buffers: a pass over the frequencies reuses those of the pass before.
  r.omega = omega;
  r.drag_damping.assign(drag_damping.begin(), drag_damping.end());
  r.iterations = 0;
  r.converged = true;
  const auto nodes = static_cast<Eigen::Index>(lm.discretisation.nodes.size());
  // The free nodes' columns are all written by the solve: only the others are set here.
  if (r.node_motion.cols() != nodes) r.node_motion.resize(3, nodes);
  for (const int i : held_nodes_)
    r.node_motion.col(i).setZero();
  for (const PointExcitation& x : excitation)
    for (const PrescribedCoupling& pc : lm.prescribed)
      if (pc.point == x.point) r.node_motion.col(pc.node) = x.amplitude;
}

template <class Add>
void HarmonicSolver::excitation_force(double omega, const std::vector<PointExcitation>& excitation,
                                      Add&& add) const {
  for (const PointExcitation& x : excitation)
    for (std::size_t p = 0; p < model_.prescribed.size(); ++p) {
      const PrescribedCoupling& pc = model_.prescribed[p];
      if (pc.point != x.point) continue;
      // Real matrices times the real and imaginary parts, on the rows the point pulls on only.
      const Eigen::Vector3d re = x.amplitude.real(), im = x.amplitude.imag();
      for (const int f : coupled_rows_[p]) {
        const auto force = pc.force.middleRows<3>(3 * f), damping = pc.damping.middleRows<3>(3 * f);
        add(f, Eigen::Vector3d(force * re - omega * (damping * im)),
            Eigen::Vector3d(force * im + omega * (damping * re)));
      }
    }
}

void HarmonicSolver::add_tensions(double omega, HarmonicResponse& r) const {
  const LinearModel& lm = model_;
  const auto& d = lm.discretisation;
  r.tension.resize(static_cast<Eigen::Index>(d.segments.size()));
  for (std::size_t si = 0; si < d.segments.size(); ++si) {
    const cable::Segment& s = d.segments[si];
    const auto column = static_cast<Eigen::Index>(si);
    const Eigen::Vector3cd du = r.node_motion.col(s.b) - r.node_motion.col(s.a);
    const Eigen::Vector3d t = segment_tangent_.col(column);
    const Complex stretch = t.x() * du.x() + t.y() * du.y() + t.z() * du.z();
    const double stiffness = lm.segment_slope[si] / s.unstretched_length;
    const double damping = lm.segment_slope[si] > 0.0 ? s.damping / s.unstretched_length : 0.0;
    r.tension[column] = Complex(stiffness, omega * damping) * stretch;
  }
  r.top_tension = end_tension_amplitude(lm, 0, true, r.node_motion, r.tension);
}

void HarmonicSolver::solve_linear(double omega, const std::vector<PointExcitation>& excitation,
                                  const std::vector<double>& drag_damping, HarmonicResponse& r,
                                  bool tensions) {
  if (lanes_) {
    solve_lanes({omega, omega}, {&excitation, &excitation}, drag_damping, {&r, nullptr}, tensions);
    return;
  }
  const LinearModel& lm = model_;
  const int n = lm.free_count();
  // Real and imaginary parts written apart: complex products with a real matrix waste three quarters of
  // their work.
  if (axes_apart_) {
    // From the compact diagonals (the 3 x 3 blocks' strided entries cost more to gather than to use).
    for (int f = 0; f < n; ++f) {
      const auto u = static_cast<std::size_t>(f);
      axes_.diagonal[u].real() = axis_stiffness_[u] - omega * omega * axis_mass_[u];
      axes_.diagonal[u].imag() = omega * axis_damping_[u];
    }
    for (std::size_t e = 0; e < axes_.coupling.size(); ++e) {
      axes_.coupling[e].real() = axis_stiffness_coupling_[e];
      axes_.coupling[e].imag() = omega * axis_damping_coupling_[e];
    }
    for (std::size_t j = 0; j < lm.drag.size(); ++j) {
      const AxisDrag& t = axis_drag_[j];
      axes_.diagonal[t.free][t.axis] += Complex(0.0, (omega * drag_damping[j]) * t.outer);
    }
  } else {
    for (int f = 0; f < n; ++f) {
      const auto u = static_cast<std::size_t>(f);
      a_.diagonal[u].real() = lm.stiffness.diagonal[u] - omega * omega * lm.mass[u];
      a_.diagonal[u].imag() = omega * lm.damping.diagonal[u];
    }
    for (std::size_t e = 0; e < a_.coupling.size(); ++e) {
      a_.coupling[e].real() = lm.stiffness.coupling[e];
      a_.coupling[e].imag() = omega * lm.damping.coupling[e];
    }
    for (std::size_t j = 0; j < lm.drag.size(); ++j)
      a_.diagonal[static_cast<std::size_t>(lm.drag[j].free)].imag() +=
          (omega * drag_damping[j]) * drag_outer_[j];
  }
  excite(omega, excitation, drag_damping, r);
  free_motion_.setZero(3, n);
  excitation_force(omega, excitation, [&](int f, const Eigen::Vector3d& re, const Eigen::Vector3d& im) {
    free_motion_.col(f).real() += re;
    free_motion_.col(f).imag() += im;
  });
  if (axes_apart_)
    solver_.solve_axes(axes_, free_motion_);
  else
    solver_.solve(a_, free_motion_);
  for (int f = 0; f < n; ++f)
    r.node_motion.col(lm.discretisation.free_nodes[static_cast<std::size_t>(f)]) = free_motion_.col(f);
  if (tensions) add_tensions(omega, r);
}

void HarmonicSolver::solve_linear_pair(const std::array<double, 2>& omega,
                                       const std::array<const std::vector<PointExcitation>*, 2>& excitation,
                                       const std::vector<double>& drag_damping,
                                       const std::array<HarmonicResponse*, 2>& out, bool tensions) {
  if (lanes_) {
    solve_lanes(omega, excitation, drag_damping, out, tensions);
    return;
  }
  for (std::size_t k = 0; k < 2; ++k)
    solve_linear(omega[k], *excitation[k], drag_damping, *out[k], tensions);
}

void HarmonicSolver::solve_lanes(const std::array<double, 2>& omega,
                                 const std::array<const std::vector<PointExcitation>*, 2>& excitation,
                                 const std::vector<double>& drag_damping,
                                 const std::array<HarmonicResponse*, 2>& out, bool tensions) {
  const LinearModel& lm = model_;
  const int n = lm.free_count();
  // The assembly of solve_linear's axes, both frequencies in one operation: the same operations in the
  // same order, lane by lane. The drag's damping is folded into the nodes' once per drag pass (it is the
  // same for every frequency of a pass), and the couplings' stiffness is in place from the constructor.
  if (drag_damping != lanes_drag_) {
    lanes_drag_ = drag_damping;
    lanes_damping_ = axis_damping_;
    for (std::size_t j = 0; j < lm.drag.size(); ++j) {
      const AxisDrag& t = axis_drag_[j];
      lanes_damping_[t.free][t.axis] += drag_damping[j] * t.outer;
    }
  }
  const Eigen::Array2d w(omega[0], omega[1]), w2 = w * w;
  ComplexLanes* diagonal = axis_lanes_.diagonal.data();
  for (int f = 0; f < n; ++f)
    for (int d = 0; d < 3; ++d) {
      const auto u = static_cast<std::size_t>(f);
      ComplexLanes& a = diagonal[static_cast<std::size_t>(3 * f + d)];
      a.re = axis_stiffness_[u][d] - w2 * axis_mass_[u][d];
      a.im = w * lanes_damping_[u][d];
    }
  for (std::size_t e = 0; e < axis_damping_coupling_.size(); ++e)
    for (int d = 0; d < 3; ++d)
      axis_lanes_.coupling[3 * e + static_cast<std::size_t>(d)].im = w * axis_damping_coupling_[e][d];
  // A lone frequency fills both lanes: the second's result is dropped.
  const std::size_t lanes = out[1] != nullptr ? 2 : 1;
  for (std::size_t k = 0; k < lanes; ++k)
    excite(omega[k], *excitation[k], drag_damping, *out[k]);
  std::fill(lanes_rhs_.begin(), lanes_rhs_.end(), ComplexLanes{});
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t from = std::min(k, lanes - 1);
    const auto lane = static_cast<Eigen::Index>(k);
    excitation_force(omega[from], *excitation[from],
                     [&](int f, const Eigen::Vector3d& re, const Eigen::Vector3d& im) {
                       for (int d = 0; d < 3; ++d) {
                         ComplexLanes& b = lanes_rhs_[static_cast<std::size_t>(3 * f + d)];
                         b.re[lane] += re[d];
                         b.im[lane] += im[d];
                       }
                     });
  }
  solver_.solve_axes(axis_lanes_, lanes_rhs_);
  for (std::size_t k = 0; k < lanes; ++k) {
    const auto lane = static_cast<Eigen::Index>(k);
    for (int f = 0; f < n; ++f) {
      auto x = out[k]->node_motion.col(lm.discretisation.free_nodes[static_cast<std::size_t>(f)]);
      for (int d = 0; d < 3; ++d) {
        const ComplexLanes& z = lanes_rhs_[static_cast<std::size_t>(3 * f + d)];
        x[d] = Complex(z.re[lane], z.im[lane]);
      }
    }
    if (tensions) add_tensions(omega[k], *out[k]);
  }
}

HarmonicResponse HarmonicSolver::solve(double omega, const std::vector<PointExcitation>& excitation,
                                       const DragIteration& iteration) {
  const LinearModel& lm = model_;
  // First guess: every drag term moves at the largest prescribed velocity amplitude.
  double speed = 0.0;
  for (const auto& x : excitation)
    speed = std::max(speed, omega * x.amplitude.norm());
  std::vector<double> c(lm.drag.size());
  for (std::size_t j = 0; j < c.size(); ++j)
    c[j] = lm.drag[j].coefficient * harmonic_drag_damping(lm.drag[j].current, speed);
  HarmonicResponse r = solve_linear(omega, excitation, c);
  if (lm.drag.empty()) return r;
  r.converged = false;
  for (int it = 1; it <= iteration.max_iterations; ++it) {
    double change = 0.0, scale = 0.0;
    for (std::size_t j = 0; j < c.size(); ++j) {
      const DragTerm& term = lm.drag[j];
      const int node = lm.discretisation.free_nodes[static_cast<std::size_t>(term.free)];
      // Still water apart from the current: the oscillating relative velocity is the node's own.
      const double a = omega * std::abs(term.direction.cast<Complex>().dot(r.node_motion.col(node)));
      const double target = term.coefficient * harmonic_drag_damping(term.current, a);
      change = std::max(change, std::abs(target - c[j]));
      scale = std::max(scale, target);
      c[j] += iteration.relaxation * (target - c[j]);
    }
    r = solve_linear(omega, excitation, c);
    r.iterations = it;
    if (change <= iteration.tolerance * std::max(scale, 1e-300)) {
      r.converged = true;
      break;
    }
  }
  return r;
}

}  // namespace seacable::frequency

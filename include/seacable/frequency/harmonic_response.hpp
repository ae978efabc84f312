// SPDX-License-Identifier: MIT
// Steady harmonic response of the linearised line to prescribed point motion at one frequency, with the
// drag linearised to the response amplitude: complex node motion and segment tension amplitudes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "seacable/frequency/complex_block_solver.hpp"
#include "seacable/frequency/linear_model.hpp"

namespace seacable::frequency {

/// A prescribed point's motion Re{amplitude e^(i omega t)} about its static position [m, per global axis].
struct PointExcitation {
  int point = 0;  ///< model point index (a prescribed point)
  Eigen::Vector3cd amplitude = Eigen::Vector3cd::Zero();
};

struct DragIteration {
  double tolerance = 1e-4;  ///< -: converged when no term's damping changes by more than this (relative)
  int max_iterations = 200;
  double relaxation = 0.5;  ///< -: share of the new damping taken per iteration (damps the fixed point)
};

/// Complex amplitudes: x(t) = Re{X e^(i omega t)}.
struct HarmonicResponse {
  double omega = 0.0;
  Matrix3Xc node_motion;     ///< m: every node of the discretisation (fixed: 0; prescribed: its motion)
  Eigen::VectorXcd tension;  ///< N: effective tension of each segment
  Complex top_tension{};     ///< N: the load cell at end B of the first line (as the time domain's)
  std::vector<double> drag_damping;  ///< N s/m: the equivalent damping of each LinearModel::drag term
  int iterations = 0;                ///< of the drag linearisation
  bool converged = true;
};

/// The response at omega [rad/s] > 0 to the given point motions (points not listed stay still).
class HarmonicSolver {
 public:
  explicit HarmonicSolver(const LinearModel& model);
  [[nodiscard]] HarmonicResponse solve(double omega, const std::vector<PointExcitation>& excitation,
                                       const DragIteration& iteration = {});
  /// One linear solve with given drag damping per term (the stochastic iteration's step).
  [[nodiscard]] HarmonicResponse solve_linear(double omega, const std::vector<PointExcitation>& excitation,
                                              const std::vector<double>& drag_damping);
  /// The same into `out`, whose buffers are reused (no allocation when it holds a response of this model);
  /// without `tensions` only the node motion (out.tension and out.top_tension are left as they were: a
  /// drag pass that only sets the next pass's damping needs no tension).
  void solve_linear(double omega, const std::vector<PointExcitation>& excitation,
                    const std::vector<double>& drag_damping, HarmonicResponse& out, bool tensions = true);
  /// Two frequencies at once, into *out[0] and *out[1]: bit for bit two solve_linear calls. Where the axes
  /// are apart on a chain of next neighbours (a plumb line without bending) the pair is solved in lanes,
  /// in about the time of one solve.
  void solve_linear_pair(const std::array<double, 2>& omega,
                         const std::array<const std::vector<PointExcitation>*, 2>& excitation,
                         const std::vector<double>& drag_damping, const std::array<HarmonicResponse*, 2>& out,
                         bool tensions = true);
  [[nodiscard]] const LinearModel& model() const noexcept { return model_; }

 private:
  /// r's fields but the free nodes' motion and the tensions: the prescribed nodes move as excited.
  void excite(double omega, const std::vector<PointExcitation>& excitation,
              const std::vector<double>& drag_damping, HarmonicResponse& r) const;
  /// Calls add(f, re, im) with the force the excited points put on each free node f they pull on: the
  /// right-hand side's rows that are not zero.
  template <class Add>
  void excitation_force(double omega, const std::vector<PointExcitation>& excitation, Add&& add) const;
  /// r's segment tensions and top tension from its node motion.
  void add_tensions(double omega, HarmonicResponse& r) const;
  /// solve_linear_pair in lanes (lanes_); out[1] null: one frequency, in both lanes.
  void solve_lanes(const std::array<double, 2>& omega,
                   const std::array<const std::vector<PointExcitation>*, 2>& excitation,
                   const std::vector<double>& drag_damping, const std::array<HarmonicResponse*, 2>& out,
                   bool tensions);

  const LinearModel& model_;
  ComplexBlockSolver solver_;
  ComplexBlockSystem a_;
  bool axes_apart_ = false;      ///< no block couples two axes, on a chain: three scalar chains (solve_axes)
  bool lanes_ = false;           ///< axes_apart_ on a chain of next neighbours: solves in lanes (solve_lanes)
  ComplexAxisSystem axes_;       ///< the system by its diagonals, where axes_apart_ but not lanes_
  ComplexAxisLanes axis_lanes_;  ///< the same for two frequencies, where lanes_
  std::vector<ComplexLanes> lanes_rhs_;         ///< workspace of solve_lanes
  std::vector<double> lanes_drag_;              ///< the drag damping lanes_damping_ holds
  std::vector<Eigen::Vector3d> lanes_damping_;  ///< per free node: axis_damping_ with the drag's
  Matrix3Xc free_motion_;            ///< workspace: the right-hand side, then the free nodes' motion
  std::vector<int> held_nodes_;      ///< the nodes that are not free (fixed, prescribed, body connections)
  std::vector<Matrix3> drag_outer_;  ///< e e^T of each drag term
  /// Where axes_apart_: the blocks' diagonals, per free node and per edge, and each drag term's entry.
  std::vector<Eigen::Vector3d> axis_stiffness_, axis_mass_, axis_damping_, axis_stiffness_coupling_,
      axis_damping_coupling_;
  struct AxisDrag {
    std::size_t free;
    int axis;
    double outer;  ///< e e^T's (axis, axis) entry
  };
  std::vector<AxisDrag> axis_drag_;
  std::vector<std::vector<int>> coupled_rows_;  ///< per prescribed coupling: the free nodes it pulls on
  Eigen::Matrix3Xd segment_tangent_;            ///< unit tangent of each segment at equilibrium
  int top_segment_ = -1;
};

/// The static load-cell tension at end B (or A) of `line` [N], as CableSystem::end_tension measures it.
[[nodiscard]] double static_end_tension(const LinearModel& model, int line, bool end_b);

/// The linearised load-cell tension at end B (or A) of `line` from the node motion and segment tensions.
[[nodiscard]] Complex end_tension_amplitude(const LinearModel& model, int line, bool end_b,
                                            const Matrix3Xc& node_motion, const Eigen::VectorXcd& tension);

}  // namespace seacable::frequency

// SPDX-License-Identifier: MIT
// Payout schedule and regridding at the winch end.
#include "seacable/cable/payout.hpp"

#include <algorithm>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {

PayoutSchedule::PayoutSchedule(const model::Payout& payout, double initial_length)
    : payout_(payout), initial_(initial_length) {
  payout_.speed *= payout_.speed_scale;
  for (auto& point : payout_.speed_history)
    point[1] *= payout_.speed_scale;
}

double PayoutSchedule::raw_speed(double t) const {
  if (t < payout_.start_time) return 0.0;
  const double tau = t - payout_.start_time;
  const auto& h = payout_.speed_history;
  if (h.empty()) return payout_.speed;
  if (tau <= h.front()[0]) return h.front()[1];
  if (tau >= h.back()[0]) return h.back()[1];
  std::size_t i = 1;
  while (h[i][0] < tau)
    ++i;
  const double w = (tau - h[i - 1][0]) / (h[i][0] - h[i - 1][0]);
  return h[i - 1][1] + w * (h[i][1] - h[i - 1][1]);
}

double PayoutSchedule::free_length(double t) const {
  if (t <= payout_.start_time) return initial_;
  const double tau = t - payout_.start_time;
  const auto& h = payout_.speed_history;
  if (h.empty()) return initial_ + payout_.speed * tau;
  // Exact integral of the piecewise-linear speed (held constant outside the table).
  double paid = 0.0, previous_time = 0.0, previous_speed = h.front()[1];
  for (const auto& [time, speed] : h) {
    if (time <= 0.0) {
      previous_speed = speed;
      continue;
    }
    const double end = std::min(time, tau);
    const double speed_at_end =
        previous_speed + (speed - previous_speed) * (end - previous_time) / (time - previous_time);
    paid += 0.5 * (previous_speed + speed_at_end) * (end - previous_time);
    if (time >= tau) return initial_ + paid;
    previous_time = time;
    previous_speed = speed;
  }
  return initial_ + paid + previous_speed * (tau - previous_time);
}

double PayoutSchedule::length(double t) const {
  const double l = free_length(t);
  if (!payout_.final_length) return l;
  const double target = *payout_.final_length;
  return target >= initial_ ? std::min(l, target) : std::max(l, target);
}

double PayoutSchedule::speed(double t) const {
  const double l = free_length(t);
  if (payout_.final_length) {
    const double target = *payout_.final_length;
    if ((target >= initial_ && l >= target) || (target < initial_ && l <= target)) return 0.0;
  }
  return raw_speed(t);
}

namespace {

void rebuild_free_nodes(Discretisation& d) {
  d.free_nodes.clear();
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    d.nodes[i].free_index = d.nodes[i].kind == NodeKind::free ? static_cast<int>(d.free_nodes.size()) : -1;
    if (d.nodes[i].kind == NodeKind::free) d.free_nodes.push_back(static_cast<int>(i));
  }
}

void append_column(Eigen::Matrix3Xd& m, const Eigen::Vector3d& c) {
  m.conservativeResize(Eigen::NoChange, m.cols() + 1);
  m.col(m.cols() - 1) = c;
}

void erase_column(Eigen::Matrix3Xd& m, Eigen::Index c) {
  const Eigen::Index tail = m.cols() - c - 1;
  if (tail > 0) m.middleCols(c, tail) = m.rightCols(tail).eval();
  m.conservativeResize(Eigen::NoChange, m.cols() - 1);
}

}  // namespace

bool regrid_winch_end(Discretisation& d, int line, double nominal_length, const Eigen::Matrix3Xd& positions,
                      const Eigen::Matrix3Xd& velocities, MotionState& state) {
  auto& list = d.line_segments[static_cast<std::size_t>(line)];
  const int top = list.back();
  Segment& end = d.segments[static_cast<std::size_t>(top)];
  if (end.unstretched_length > 1.5 * nominal_length) {
    const int lower = end.a, winch = end.b;
    const double f = nominal_length / end.unstretched_length;
    Node n;
    n.initial_position = positions.col(lower) + f * (positions.col(winch) - positions.col(lower));
    d.nodes.push_back(n);
    d.motions.emplace_back();
    const int added = static_cast<int>(d.nodes.size()) - 1;
    Segment upper = end;
    upper.a = added;
    upper.unstretched_length = end.unstretched_length - nominal_length;
    end.b = added;
    end.unstretched_length = nominal_length;
    end.length_rate = 0.0;
    d.segments.push_back(upper);
    list.push_back(static_cast<int>(d.segments.size()) - 1);
    rebuild_free_nodes(d);
    // The new node is the last node, hence the last free node: append its state.
    const int fl = d.nodes[static_cast<std::size_t>(lower)].free_index;
    const Eigen::Vector3d a_lower = fl >= 0 ? Eigen::Vector3d(state.a.col(fl)) : Eigen::Vector3d::Zero();
    append_column(state.x, n.initial_position);
    append_column(state.v, velocities.col(lower) + f * (velocities.col(winch) - velocities.col(lower)));
    append_column(state.a, (1.0 - f) * a_lower);  // the winch end's acceleration is not tracked: take it as 0
    return true;
  }
  if (end.unstretched_length < 0.5 * nominal_length && list.size() > 1) {
    const int below = list[list.size() - 2];
    Segment& merged = d.segments[static_cast<std::size_t>(below)];
    const int removed = end.a;
    if (d.nodes[static_cast<std::size_t>(removed)].kind != NodeKind::free) return false;
    merged.b = end.b;
    merged.unstretched_length += end.unstretched_length;
    merged.length_rate = end.length_rate;
    const int removed_free = d.nodes[static_cast<std::size_t>(removed)].free_index;
    // Drop the end segment and the node, renumbering what follows them.
    d.segments.erase(d.segments.begin() + top);
    list.pop_back();
    for (auto& l : d.line_segments)
      for (int& s : l)
        if (s > top) --s;
    d.nodes.erase(d.nodes.begin() + removed);
    d.motions.erase(d.motions.begin() + removed);
    for (auto& s : d.segments) {
      if (s.a > removed) --s.a;
      if (s.b > removed) --s.b;
    }
    rebuild_free_nodes(d);
    erase_column(state.x, removed_free);
    erase_column(state.v, removed_free);
    erase_column(state.a, removed_free);
    return true;
  }
  return false;
}

}  // namespace seacable::cable

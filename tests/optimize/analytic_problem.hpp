// SPDX-License-Identifier: MIT
// Run functions whose metrics are analytic in the design, for the optimiser's tests (shared by the Catch2
// tests and the MPI check): the optimiser's whole path (batches through study::submit, statistics per sea
// state, aggregation, NLopt) with a closed-form answer instead of a cable.
#pragma once

#include <cmath>
#include <numbers>

#include "seacable/optimize/optimizer.hpp"

namespace seacable::optimize::testing {

/// A noise that depends on the sea state and realisation only, never on the design (common random
/// numbers): it shifts every design's mean by the same amount, so it moves no optimum.
inline double sea_noise(const study::RunSpec& spec) {
  return std::fmod(
      std::abs(std::sin(static_cast<double>(spec.sea_state * 977 + spec.realisation * 131 + 7)) * 43758.5453),
      1.0);
}

inline study::RunRow ok_row(const study::RunSpec& spec) {
  study::RunRow row;
  row.status = static_cast<std::int32_t>(study::RunState::ok);
  row.run_id = spec.run_id, row.case_id = spec.case_id, row.design = spec.design;
  row.sea_state = spec.sea_state, row.realisation = spec.realisation;
  return row;
}

/// The quadratic: top_tension_max = (x0 - 1)^2 + (x1 - 2)^2 + noise, static_top_tension = x0 + x1.
/// Minimised with x0 + x1 <= 2 its optimum is the projection of (1, 2) on the line: (0.5, 1.5).
inline study::RunRow quadratic_run(const Point& p, const study::RunSpec& spec, const std::atomic<bool>&) {
  auto row = ok_row(spec);
  const double a = p.x[0] - 1.0, b = p.x[1] - 2.0;
  row.metrics.top_tension_max = a * a + b * b + sea_noise(spec);
  row.static_top_tension = p.x[0] + p.x[1];
  return row;
}

/// The global minimum of `multimodal_run` (its only zero) and its bounds [-3, 3]^2.
inline constexpr double multimodal_x0 = 0.3, multimodal_x1 = -0.7;

/// Rastrigin's function about (0.3, -0.7): 20 + sum (d^2 - 10 cos 2 pi d), local minima near every
/// integer offset, the global one where d = 0.
inline study::RunRow multimodal_run(const Point& p, const study::RunSpec& spec, const std::atomic<bool>&) {
  auto row = ok_row(spec);
  double f = 20.0;
  for (const double d : {p.x[0] - multimodal_x0, p.x[1] - multimodal_x1})
    f += d * d - 10.0 * std::cos(2.0 * std::numbers::pi * d);
  row.metrics.top_tension_max = f + sea_noise(spec);
  return row;
}

/// Two variables in [-3, 3], the mean of top_tension_max over two sea states x 3 realisations minimised;
/// with `constrained`, mean static_top_tension <= 2 in the worst sea state.
inline Settings analytic_settings(bool constrained) {
  Settings s;
  auto& p = s.problem;
  for (const char* path : {"x0", "x1"}) {
    Variable v;
    v.path = path, v.low = -3.0, v.high = 3.0, v.start = -2.0;
    p.variables.push_back(v);
  }
  p.objective.criterion.metric = "top_tension_max";
  p.objective.criterion.statistic = envelope::Statistic::mean;
  s.objective_value = [](const study::RunRow& r) { return r.metrics.top_tension_max; };
  if (constrained) {
    Constraint c;
    c.criterion.metric = "static_top_tension", c.criterion.statistic = envelope::Statistic::mean;
    c.criterion.limit = 2.0;
    p.constraints.push_back(c);
    s.constraint_values.push_back([](const study::RunRow& r) { return r.static_top_tension; });
    s.constraint_limits.push_back({2.0});
  }
  p.stopping.max_evaluations = 1000;
  p.stopping.xtol_rel = 1e-9;
  s.sea_state_weights = {0.3, 0.7};
  s.realisations = 3;
  s.bootstrap_resamples = 50;
  s.seed = 11;
  return s;
}

}  // namespace seacable::optimize::testing

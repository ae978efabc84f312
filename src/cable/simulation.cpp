// SPDX-License-Identifier: MIT
// The run loop: statics, integration, recording.
#include "seacable/cable/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "seacable/cable/integrator.hpp"
#include "seacable/cable/line_properties.hpp"

namespace seacable::cable {
namespace {

/// The payload: the heaviest free point that is a body (not a buoy), or -1.
int payload_node(const Discretisation& d) {
  int best = -1;
  double mass = 0.0;
  for (const int i : d.free_nodes) {
    const Node& n = d.nodes[static_cast<std::size_t>(i)];
    if (n.point >= 0 && n.body_mass > mass) best = i, mass = n.body_mass;
  }
  return best;
}

/// Steps of dt from 0 to duration such that they land on the output instants: dt is shortened to divide
/// the output interval.
double fit_step(double dt, double output_interval) {
  const double per_output = std::ceil(output_interval / dt - 1e-9);
  return output_interval / per_output;
}

/// Advances by dt, splitting the step in halves (recursively, down to dt / 2^max_depth) where the
/// integrator fails: Newton can stall at the kink of tension-only segments going slack or snapping taut,
/// and a shorter step resolves the event instead of stopping the run.
void advance(Integrator& integrator, CableSystem& system, MotionState& state, double dt, Loads& loads,
             int depth, std::int64_t& substeps) {
  constexpr int max_depth = 8;
  try {
    integrator.step(system, state, dt, loads);
  } catch (const DivergenceError&) {
    if (depth >= max_depth) throw;
    ++substeps;
    advance(integrator, system, state, 0.5 * dt, loads, depth + 1, substeps);
    advance(integrator, system, state, 0.5 * dt, loads, depth + 1, substeps);
  }
}

}  // namespace

double automatic_implicit_step(const model::Model& model) {
  double period = 1e9;
  for (const auto& p : model.points)
    if (p.motion) period = std::min(period, p.motion->period);
  return fit_step(std::min(model.simulation.output_interval, period / 50.0),
                  model.simulation.output_interval);
}

RunResult simulate(const model::Model& model, const waves::WaterKinematics& water,
                   const SimulateOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  const auto& settings = model.simulation;
  CableSystem system(discretise(model), model.environment, water);
  system.set_ramp(settings.ramp);
  const Discretisation& d = system.discretisation();

  result.explicit_step_limit = explicit_step_limit(model);
  const bool explicit_scheme = settings.integrator == model::Integrator::explicit_;
  double dt = settings.time_step ? *settings.time_step
              : explicit_scheme  ? options.explicit_safety * result.explicit_step_limit
                                 : automatic_implicit_step(model);
  if (!settings.time_step) dt = fit_step(dt, settings.output_interval);
  result.time_step = dt;

  std::unique_ptr<Integrator> integrator;
  if (explicit_scheme)
    integrator = std::make_unique<SymplecticEuler>();
  else
    integrator = std::make_unique<GeneralisedAlpha>(system, settings.rho_infinity);
  result.integrator = integrator->name();

  const int payload = payload_node(d);
  std::vector<int> segment_line;
  for (const auto& s : d.segments)
    segment_line.push_back(s.line);
  MetricsRecorder recorder(segment_line, static_cast<int>(model.lines.size()), settings.ramp);
  Loads loads = system.make_loads();

  try {
    result.statics = solve_statics(system);
  } catch (const DivergenceError& e) {
    result.status = RunStatus::diverged;
    result.message = std::string(e.what());
    return result;
  }
  result.static_top_tension = system.end_tension(0, true, result.statics.tension);
  MotionState state{0.0, result.statics.x, Eigen::Matrix3Xd::Zero(3, system.free_count()),
                    Eigen::Matrix3Xd::Zero(3, system.free_count())};
  const Eigen::Vector3d payload_static =
      payload >= 0 ? Eigen::Vector3d(state.x.col(d.nodes[static_cast<std::size_t>(payload)].free_index))
                   : Eigen::Vector3d::Zero();

  const auto steps = static_cast<std::int64_t>(std::llround(settings.duration / dt));
  const std::int64_t per_output = std::max<std::int64_t>(1, std::llround(settings.output_interval / dt));
  const auto samples = static_cast<Eigen::Index>(steps / per_output + 1);
  TimeSeries& series = result.series;
  if (options.record_series) {
    series.tension.resize(samples, static_cast<Eigen::Index>(d.segments.size()));
    series.node_positions.resize(samples, 3 * static_cast<Eigen::Index>(d.nodes.size()));
    if (payload >= 0) series.payload_position.resize(samples, 3);
  }
  Eigen::Index sample = 0;
  auto record = [&](double t) {
    const double top = system.end_tension(0, true, loads.tension);
    double disp = 0, vel = 0, acc = 0;
    if (payload >= 0) {
      const int f = d.nodes[static_cast<std::size_t>(payload)].free_index;
      disp = (state.x.col(f) - payload_static).norm();
      vel = state.v.col(f).norm();
      acc = state.a.col(f).norm();
    }
    recorder.record(t, dt, loads.tension, top, disp, vel, acc);
    return top;
  };
  auto store = [&](double t, double top) {
    if (!options.record_series || sample >= samples) return;
    series.time.push_back(t);
    series.top_tension.push_back(top);
    series.tension.row(sample) = loads.tension.transpose();
    const auto& p = system.node_positions();
    series.node_positions.row(sample) = Eigen::Map<const Eigen::RowVectorXd>(p.data(), p.size());
    if (payload >= 0) series.payload_position.row(sample) = p.col(payload).transpose();
    ++sample;
  };

  // Sample 0 is the static state.
  system.evaluate(0.0, state.x, state.v, false, loads);
  store(0.0, record(0.0));
  try {
    for (std::int64_t k = 1; k <= steps; ++k) {
      advance(*integrator, system, state, dt, loads, 0, result.substeps);
      state.t = static_cast<double>(k) * dt;  // no drift of the clock over millions of steps
      if (explicit_scheme) system.tensions(state.t, state.x, state.v, loads.tension);
      const double top = record(state.t);
      if (k % per_output == 0) store(state.t, top);
      ++result.steps;
    }
  } catch (const DivergenceError& e) {
    result.status = RunStatus::diverged;
    result.message = std::string(e.what()) + " at t = " + std::to_string(e.time()) + " s";
  }
  if (options.record_series && sample < samples) {
    series.tension.conservativeResize(sample, Eigen::NoChange);
    series.node_positions.conservativeResize(sample, Eigen::NoChange);
    if (payload >= 0) series.payload_position.conservativeResize(sample, Eigen::NoChange);
  }
  result.metrics = recorder.finish();
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace seacable::cable

// SPDX-License-Identifier: MIT
// The run loop: statics, integration, recording.
#include "seacable/cable/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

#include "seacable/cable/body_metrics.hpp"
#include "seacable/cable/integrator.hpp"
#include "seacable/cable/line_properties.hpp"
#include "seacable/cable/payout.hpp"
#include "seacable/cable/step_splitter.hpp"
#include "seacable/winch/drum.hpp"
#include "seacable/winch/heave_controller.hpp"
#include "seacable/winch/passive_compensator.hpp"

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

/// A drum winch at end B of a line, and the length it sets in the cable model.
struct DrumWinch {
  int line;  ///< the line with the [lines.winch]
  winch::Drum drum;
  std::shared_ptr<SteppedLength> length;
  int tip_point = -1;                                  ///< the point at the line's end B
  std::optional<winch::HeaveController> controller{};  ///< active heave compensation
  /// The other lines spooled on the drum (lines.drum): each paid out as much as `line`, from its own
  /// initial length.
  struct Spooled {
    int line;
    std::shared_ptr<SteppedLength> length;
    double initial_length;
  };
  std::vector<Spooled> spooled{};

  [[nodiscard]] bool carries(int l) const {
    return l == line ||
           std::any_of(spooled.begin(), spooled.end(), [&](const Spooled& s) { return s.line == l; });
  }
};

int line_index(const model::Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.lines.size(); ++i)
    if (m.lines[i].name == name) return static_cast<int>(i);
  return -1;
}

/// The node of a model point (node indices change when a winch end is regridded).
int node_of_point(const Discretisation& d, int point) {
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    if (d.nodes[i].point == point) return static_cast<int>(i);
  return -1;
}

int point_index(const model::Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (m.points[i].name == name) return static_cast<int>(i);
  return -1;
}

/// The line whose end A is the anchor of the anchor metrics: the first with a fixed point there, or -1.
/// (Lines run from end A at the anchor or the lower end to end B at the top, whose tension is the top
/// tension.)
int anchor_line(const model::Model& m) {
  for (std::size_t li = 0; li < m.lines.size(); ++li) {
    const int p = point_index(m, m.lines[li].end_a);
    if (p >= 0 && m.points[static_cast<std::size_t>(p)].kind == model::PointKind::fixed)
      return static_cast<int>(li);
  }
  return -1;
}

/// The model with its heave compensation (active winch control, passive compensator) taken out: the
/// reference of the heave reduction factor.
model::Model without_compensation(model::Model m) {
  for (auto& l : m.lines)
    if (l.winch && l.winch->control == model::WinchControl::active) l.winch.reset();
  m.compensator.reset();
  m.simulation.heave_reference = false;
  return m;
}

/// An upper bound of the length a drum can pay out to over the run [m], for sizing the recorded series.
double longest_drum_length(const model::Winch& w, const winch::Drum& drum, double duration) {
  const double initial = drum.length();
  switch (w.control) {
    case model::WinchControl::length:
      return std::max(initial, *w.target_length);
    case model::WinchControl::speed:
      if (w.speed <= 0.0) return initial;
      if (w.final_length) return std::max(initial, *w.final_length);
      return initial + w.speed * duration;
    case model::WinchControl::tension:
    case model::WinchControl::active:
      break;
  }
  double paid = drum.radius() * w.max_speed / w.gear_ratio * duration;
  if (w.spooled_length > 0.0) paid = std::min(paid, w.spooled_length);
  return initial + paid;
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
  Discretisation discretisation = discretise(model);
  for (const auto& [point, motion] : options.point_motions)
    for (std::size_t i = 0; i < discretisation.nodes.size(); ++i)
      if (discretisation.nodes[i].point == point) discretisation.motions[i] = motion;
  CableSystem system(std::move(discretisation), model.environment, water, options.steady_water);
  system.set_ramp(settings.ramp);
  const Discretisation& d = system.discretisation();
  int length_line = 0;  // the line whose length is recorded
  std::vector<DrumWinch> drums;
  for (std::size_t li = model.lines.size(); li-- > 0;) {
    const model::Line& line = model.lines[li];
    if (line.payout) {
      system.add_winch(static_cast<int>(li), std::make_shared<PayoutSchedule>(*line.payout, line.length));
      length_line = static_cast<int>(li);
    } else if (line.winch) {
      auto length = std::make_shared<SteppedLength>(line.length);
      system.add_winch(static_cast<int>(li), length);
      drums.push_back({static_cast<int>(li),
                       winch::Drum(*line.winch, model.find_line_type(line.line_type)->diameter, line.length),
                       length, point_index(model, line.end_b)});
      length_line = static_cast<int>(li);
    }
  }
  for (std::size_t li = 0; li < model.lines.size(); ++li) {
    const model::Line& line = model.lines[li];
    if (line.drum.empty()) continue;
    const int owner = line_index(model, line.drum);
    auto length = std::make_shared<SteppedLength>(line.length);
    system.add_winch(static_cast<int>(li), length);
    for (auto& dw : drums)
      if (dw.line == owner) dw.spooled.push_back({static_cast<int>(li), length, line.length});
  }
  // A passive compensator at a line's end B: its stroke lengthens the line (set after statics). On a line
  // with a drum winch (passive plus active) the two length changes add in the drum's variable length.
  int compensator_line = -1;
  std::shared_ptr<SteppedLength> compensator_length;
  bool compensator_on_drum = false;
  if (model.compensator) {
    for (std::size_t li = 0; li < model.lines.size(); ++li)
      if (model.lines[li].name == model.compensator->line) compensator_line = static_cast<int>(li);
    compensator_on_drum = std::any_of(drums.begin(), drums.end(),
                                      [&](const DrumWinch& dw) { return dw.line == compensator_line; });
    if (!compensator_on_drum) {
      const model::Line& line = model.lines[static_cast<std::size_t>(compensator_line)];
      compensator_length = std::make_shared<SteppedLength>(line.length);
      system.add_winch(compensator_line, compensator_length);
    }
  }

  result.explicit_step_limit = explicit_step_limit(model);
  const bool explicit_scheme = settings.integrator == model::Integrator::explicit_;
  // A winch end segment ranges over 0.5 to 1.5 nominal lengths: a shorter segment is stiffer, so the
  // explicit limit falls by up to 1 / sqrt(2) (Gershgorin on its lower node).
  const double winch_factor = system.winches().empty() ? 1.0 : 0.7;
  double dt = settings.time_step ? *settings.time_step
              : explicit_scheme  ? options.explicit_safety * winch_factor * result.explicit_step_limit
                                 : automatic_implicit_step(model);
  // A drum's coupling to the tension is explicit: keep the automatic step within its stable limit on the
  // stiffest end segments (half a nominal length) of its lines, springs in parallel on the drum.
  if (!settings.time_step)
    for (const auto& dw : drums) {
      double stiffness = 0.0;
      for (const auto& w : system.winches())
        if (dw.carries(w.line))
          stiffness += line_properties(model, model.lines[static_cast<std::size_t>(w.line)]).axial_stiffness /
                       (0.5 * w.nominal_length);
      dt = std::min(dt, dw.drum.stable_step(stiffness));
    }
  if (!settings.time_step && model.compensator)
    for (const auto& w : system.winches())
      if (w.line == compensator_line) {
        const double ea =
            line_properties(model, model.lines[static_cast<std::size_t>(w.line)]).axial_stiffness;
        const auto& c = *model.compensator;
        dt = std::min(dt, std::sqrt(c.piston_mass / (ea / (0.5 * w.nominal_length) + c.end_stop_stiffness)));
      }
  if (!settings.time_step) dt = fit_step(dt, settings.output_interval);
  result.time_step = dt;
  for (auto& dw : drums)
    if (const auto& c = model.lines[static_cast<std::size_t>(dw.line)].winch->controller;
        c && model.lines[static_cast<std::size_t>(dw.line)].winch->control == model::WinchControl::active)
      dw.controller.emplace(*c, dt);

  const auto make_integrator = [&]() -> std::unique_ptr<Integrator> {
    if (explicit_scheme) return std::make_unique<SymplecticEuler>();
    return std::make_unique<GeneralisedAlpha>(system, settings.rho_infinity);
  };
  std::unique_ptr<Integrator> integrator = make_integrator();
  result.integrator = integrator->name();

  const int anchor = anchor_line(model);
  int payload = payload_node(d);  // a node index: renewed when a winch end is regridded
  const auto segment_lines = [&] {
    std::vector<int> lines;
    for (const auto& s : d.segments)
      lines.push_back(s.line);
    return lines;
  };
  MetricsRecorder recorder(segment_lines(), static_cast<int>(model.lines.size()), settings.metrics_start());
  Loads loads = system.make_loads();

  try {
    result.statics = solve_statics(system);
  } catch (const std::runtime_error& e) {  // no convergence, or a tangent the solver cannot factorise
    result.status = RunStatus::diverged;
    result.message = "statics: " + std::string(e.what());
    result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }
  result.statics_wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.static_top_tension = system.end_tension(0, true, result.statics.tension);
  std::optional<winch::PassiveCompensator> compensator;
  const int compensator_point =
      model.compensator ? point_index(model, model.lines[static_cast<std::size_t>(compensator_line)].end_b)
                        : -1;
  double heave_sum = 0.0, heave_squares = 0.0, heave_time = 0.0, speed_squares = 0.0, heave_max = 0.0;
  double stroke_min = std::numeric_limits<double>::infinity(), stroke_max = -stroke_min;
  if (model.compensator)
    compensator.emplace(*model.compensator,
                        system.end_tension(compensator_line, true, result.statics.tension),
                        model.environment.gravity);
  MotionState state{0.0, result.statics.x, Eigen::Matrix3Xd::Zero(3, system.free_count()),
                    Eigen::Matrix3Xd::Zero(3, system.free_count()), system.body_states()};
  // The first free body's motion metrics, from its static pose.
  int metric_body = -1;
  for (std::size_t b = 0; b < d.bodies.size() && metric_body < 0; ++b)
    if (d.bodies[b].is_free()) metric_body = static_cast<int>(b);
  std::optional<BodyMotionRecorder> body_recorder;
  if (metric_body >= 0) body_recorder.emplace(state.bodies[static_cast<std::size_t>(metric_body)]);
  const Eigen::Vector3d payload_static =
      payload >= 0 ? Eigen::Vector3d(state.x.col(d.nodes[static_cast<std::size_t>(payload)].free_index))
                   : Eigen::Vector3d::Zero();

  const auto steps = static_cast<std::int64_t>(std::llround(settings.duration / dt));
  const std::int64_t per_output = std::max<std::int64_t>(1, std::llround(settings.output_interval / dt));
  const auto samples = static_cast<Eigen::Index>(steps / per_output + 1);
  TimeSeries& series = result.series;
  // Room for the most segments the winches will pay out.
  Eigen::Index max_segments = static_cast<Eigen::Index>(d.segments.size());
  for (const auto& w : system.winches()) {
    double longest = 0.0;
    const auto drum =
        std::find_if(drums.begin(), drums.end(), [&](const DrumWinch& dw) { return dw.carries(w.line); });
    if (drum != drums.end())
      // A spooled line pays out what the drum's own line does.
      longest = longest_drum_length(*model.lines[static_cast<std::size_t>(drum->line)].winch, drum->drum,
                                    settings.duration) -
                model.lines[static_cast<std::size_t>(drum->line)].length +
                model.lines[static_cast<std::size_t>(w.line)].length;
    else
      for (int k = 0; k <= 1000; ++k)
        longest = std::max(longest, w.schedule->length(settings.duration * k / 1000.0));
    const double initial = w.schedule->length(0.0);
    if (w.line == compensator_line) longest = std::max(longest, initial) + model.compensator->stroke;
    if (longest > initial)
      max_segments += static_cast<Eigen::Index>(std::ceil((longest - initial) / w.nominal_length)) + 2;
  }
  const Eigen::Index max_nodes = static_cast<Eigen::Index>(d.nodes.size()) +
                                 (max_segments - static_cast<Eigen::Index>(d.segments.size()));
  SeriesSink* const sink = options.series_sink;
  const bool recording = options.record_series || sink != nullptr;
  Eigen::RowVectorXd tension_row, position_row, pose_row;  // the sample being stored, reused
  const auto pose_columns = static_cast<Eigen::Index>(6 * d.bodies.size());
  if (recording) {
    tension_row.resize(max_segments);
    position_row.resize(3 * max_nodes);
    pose_row.resize(pose_columns);
  }
  if (sink != nullptr) {
    sink->begin(static_cast<std::size_t>(max_segments), static_cast<std::size_t>(3 * max_nodes), payload >= 0,
                static_cast<std::size_t>(pose_columns));
  } else if (options.record_series) {
    series.tension.resize(samples, max_segments);
    series.node_positions.resize(samples, 3 * max_nodes);
    if (payload >= 0) series.payload_position.resize(samples, 3);
    if (pose_columns > 0) series.body_pose.resize(samples, pose_columns);
    for (auto* v : {&series.time, &series.top_tension, &series.line_length})
      v->reserve(static_cast<std::size_t>(samples));
  }
  Eigen::Index sample = 0;
  std::exception_ptr sink_error;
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
    recorder.record_anchor_and_seabed(
        t, dt, anchor >= 0 ? system.end_force(anchor, false, loads.tension) : Eigen::Vector3d::Zero(),
        system.seabed_clearance());
    return top;
  };
  auto store = [&](double t, double top) {
    if (!recording || sample >= samples) return;
    // Segments and nodes in line order (the order of the model's lines, each from end A to end B), NaN past
    // those that exist.
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    Eigen::Index column = 0;
    for (const auto& list : d.line_segments)
      for (const int si : list)
        if (column < tension_row.size()) tension_row[column++] = loads.tension[si];
    tension_row.tail(tension_row.size() - column).setConstant(none);
    const auto& p = system.node_positions();
    const Eigen::Index values = std::min<Eigen::Index>(p.size(), position_row.size());
    position_row.head(values) = Eigen::Map<const Eigen::RowVectorXd>(p.data(), values);
    position_row.tail(position_row.size() - values).setConstant(none);
    double length = 0.0;
    for (const int si : d.line_segments[static_cast<std::size_t>(length_line)])
      length += d.segments[static_cast<std::size_t>(si)].unstretched_length;
    const Eigen::Vector3d payload_xyz =
        payload >= 0 ? Eigen::Vector3d(p.col(payload)) : Eigen::Vector3d::Zero();
    // Every body's pose as the last evaluation had it (free ones: the state's, prescribed: at its time).
    for (std::size_t b = 0; b < d.bodies.size(); ++b) {
      const RigidBodyState& pose = system.body_states()[b];
      const auto k = static_cast<Eigen::Index>(6 * b);
      pose_row.segment<3>(k) = pose.position.transpose();
      pose_row.segment<3>(k + 3) = angles_from_orientation(pose.orientation).transpose();
    }
    if (sink != nullptr) {
      const auto span_of = [](const auto& v) {
        return std::span<const double>(v.data(), static_cast<std::size_t>(v.size()));
      };
      try {
        sink->sample({t, top, length, span_of(tension_row), span_of(position_row),
                      payload >= 0 ? span_of(payload_xyz) : std::span<const double>(), span_of(pose_row)});
      } catch (...) {  // the writer failed (a full disk): rethrown after the loop, not taken for a divergence
        sink_error = std::current_exception();
      }
    } else {
      series.time.push_back(t);
      series.top_tension.push_back(top);
      series.line_length.push_back(length);
      series.tension.row(sample) = tension_row;
      series.node_positions.row(sample) = position_row;
      if (payload >= 0) series.payload_position.row(sample) = payload_xyz.transpose();
      if (pose_columns > 0) series.body_pose.row(sample) = pose_row;
    }
    ++sample;
  };

  // Sample 0 is the static state.
  system.evaluate(0.0, state.x, state.v, false, loads);
  store(0.0, record(0.0));
  StepSplitter splitter;
  try {
    for (std::int64_t k = 1; k <= steps; ++k) {
      if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
        result.status = RunStatus::cancelled;
        result.message = "cancelled at t = " + std::to_string(state.t) + " s";
        break;
      }
      splitter.advance(*integrator, system, state, dt, loads);
      state.t = static_cast<double>(k) * dt;  // no drift of the clock over millions of steps
      if (explicit_scheme) system.tensions(state.t, state.x, state.v, loads.tension);
      const bool counted = state.t >= settings.metrics_start();
      if (body_recorder && counted)
        body_recorder->record(state.bodies[static_cast<std::size_t>(metric_body)], dt);
      if (payload >= 0 && counted) {
        const int f = d.nodes[static_cast<std::size_t>(payload)].free_index;
        const double heave = state.x(2, f) - payload_static.z();
        heave_sum += heave * dt, heave_squares += heave * heave * dt, heave_time += dt;
        heave_max = std::max(heave_max, std::abs(heave));
      }
      // The compensator's stroke beyond its static stroke, and its rate: the line length it adds.
      double stroke_offset = 0.0, stroke_rate = 0.0;
      if (compensator) {
        const bool hit = compensator->step(dt, system.end_tension(compensator_line, true, loads.tension),
                                           system.node_velocities()(2, node_of_point(d, compensator_point)));
        stroke_offset = compensator->stroke() - compensator->static_stroke();
        stroke_rate = compensator->stroke_rate();
        if (compensator_length) {
          const double initial = model.lines[static_cast<std::size_t>(compensator_line)].length;
          compensator_length->set(state.t, initial + stroke_offset, stroke_rate);
        }
        if (state.t >= settings.metrics_start()) {
          stroke_min = std::min(stroke_min, compensator->stroke());
          stroke_max = std::max(stroke_max, compensator->stroke());
          if (hit) ++result.metrics.compensator_end_stop_hits;
        }
      }
      for (auto& dw : drums) {
        if (dw.controller) {
          winch::HeaveMeasurement m;
          if (payload >= 0) {
            const int f = d.nodes[static_cast<std::size_t>(payload)].free_index;
            m.payload_heave = state.x(2, f) - payload_static.z();
            m.payload_velocity = state.v(2, f);
          }
          const int tip = node_of_point(d, dw.tip_point);
          m.tip_heave =
              system.node_positions()(2, tip) - d.nodes[static_cast<std::size_t>(tip)].initial_position.z();
          m.tip_velocity = system.node_velocities()(2, tip);
          const double initial = model.lines[static_cast<std::size_t>(dw.line)].length;
          dw.drum.set_reference(
              dw.controller->speed_reference(m, dw.drum.length() + dw.drum.line_speed() * dt - initial));
        }
        if (counted) speed_squares += dw.drum.line_speed() * dw.drum.line_speed() * dt;
        // The drum turns under all its lines' tensions.
        double drum_load = system.end_tension(dw.line, true, loads.tension);
        for (const auto& sp : dw.spooled)
          drum_load += system.end_tension(sp.line, true, loads.tension);
        dw.drum.step(state.t, dt, drum_load);
        if (compensator_on_drum && dw.line == compensator_line)
          dw.length->set(state.t, dw.drum.length() + stroke_offset, dw.drum.line_speed() + stroke_rate);
        else
          dw.length->set(state.t, dw.drum.length(), dw.drum.line_speed());
        const double paid = dw.drum.length() - model.lines[static_cast<std::size_t>(dw.line)].length;
        for (const auto& sp : dw.spooled)
          sp.length->set(state.t, sp.initial_length + paid, dw.drum.line_speed());
        recorder.record_winch(dw.drum.drum_speed(), dw.drum.motor_torque(), dw.drum.motor_power());
      }
      bool regridded = false;
      for (const auto& w : system.winches())
        regridded |= regrid_winch_end(system.mutable_discretisation(), w.line, w.nominal_length,
                                      system.node_positions(), system.node_velocities(), state);
      if (regridded) {
        result.evaluations += integrator->evaluations();
        system.rebuild();
        loads = system.make_loads();
        integrator = make_integrator();
        system.tensions(state.t, state.x, state.v, loads.tension);
        recorder.set_segment_lines(segment_lines());
        payload = payload_node(d);
      }
      const double top = record(state.t);
      if (k % per_output == 0) store(state.t, top);
      if (sink_error) break;
      ++result.steps;
    }
  } catch (const DivergenceError& e) {
    result.status = RunStatus::diverged;
    result.message = std::string(e.what()) + " at t = " + std::to_string(e.time()) + " s";
  } catch (const std::runtime_error& e) {  // the block solve could not factorise the Newton matrix
    result.status = RunStatus::diverged;
    result.message = std::string(e.what()) + " at t = " + std::to_string(state.t) + " s";
  }
  if (sink_error) std::rethrow_exception(sink_error);
  result.substeps = splitter.splits();
  result.evaluations += integrator->evaluations();
  if (sink == nullptr && options.record_series && sample < samples) {
    series.tension.conservativeResize(sample, Eigen::NoChange);
    series.node_positions.conservativeResize(sample, Eigen::NoChange);
    if (payload >= 0) series.payload_position.conservativeResize(sample, Eigen::NoChange);
    if (pose_columns > 0) series.body_pose.conservativeResize(sample, Eigen::NoChange);
  }
  const std::int64_t end_stop_hits = result.metrics.compensator_end_stop_hits;
  result.metrics = recorder.finish();
  result.metrics.compensator_end_stop_hits = end_stop_hits;
  if (stroke_max >= stroke_min) result.metrics.compensator_stroke_used = stroke_max - stroke_min;
  result.metrics.payload_heave_max = heave_max;
  if (body_recorder) body_recorder->finish(result.metrics);
  if (heave_time > 0.0) {
    const double mean = heave_sum / heave_time;
    result.metrics.payload_heave_std = std::sqrt(std::max(0.0, heave_squares / heave_time - mean * mean));
    if (!drums.empty()) result.metrics.winch_speed_rms = std::sqrt(speed_squares / heave_time);
  }
  const auto active = [](const model::Line& l) {
    return l.winch && l.winch->control == model::WinchControl::active;
  };
  const bool compensated = model.compensator || std::any_of(model.lines.begin(), model.lines.end(), active);
  if (settings.heave_reference && compensated && result.status == RunStatus::ok) {
    SimulateOptions reference_options = options;
    reference_options.record_series = false;
    reference_options.series_sink = nullptr;
    const RunResult reference = simulate(without_compensation(model), water, reference_options);
    if (reference.status == RunStatus::ok && result.metrics.payload_heave_std > 0.0)
      result.metrics.heave_reduction_factor =
          reference.metrics.payload_heave_std / result.metrics.payload_heave_std;
  }
  const auto has_winch = [](const model::Line& l) { return l.payout || l.winch; };
  if (std::any_of(model.lines.begin(), model.lines.end(), has_winch)) {
    double length = 0.0;
    for (const int si : d.line_segments[static_cast<std::size_t>(length_line)])
      length += d.segments[static_cast<std::size_t>(si)].unstretched_length;
    result.metrics.winch_payout = length - model.lines[static_cast<std::size_t>(length_line)].length;
  }
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace seacable::cable

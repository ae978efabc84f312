// SPDX-License-Identifier: MIT
// Per-line run metrics (issue 18: tension and slack per cable): the recorder's bookkeeping on a made-up
// history, and a body hung on two cables at offsets, whose static tensions the metrics must show.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "seacable/cable/run_metrics.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/model/check.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

TEST_CASE("per-line metrics: each line's extremes, slack time and slack events", "[cable][body]") {
  // Five lines of one segment each (the fifth has no metrics of its own); steps of 0.5 s from t = 1 s,
  // statistics from t = 2 s. Line 0 goes slack twice (at 3 s and 5 s, for a step each), line 1 never,
  // line 2 is slack from the start of the statistics.
  cable::MetricsRecorder recorder({0, 1, 2, 3, 4}, 5, 2.0);
  const double dt = 0.5;
  std::vector<double> slack_0 = {3.0, 5.0};
  double expected_max_1 = 0.0;
  for (int k = 2; k <= 12; ++k) {
    const double t = 0.5 * k;
    Eigen::VectorXd tension(5);
    const bool slack = t == 3.0 || t == 5.0;
    tension << (slack ? -1.0 : 100.0 + t), 200.0 + 10.0 * std::sin(t), (t < 4.0 ? 0.0 : 50.0), 7.0, 1e6 * t;
    if (t >= 2.0) expected_max_1 = std::max(expected_max_1, tension[1]);
    recorder.record(t, dt, tension, tension[0], 0.0, 0.0, 0.0);
  }
  const auto m = recorder.finish();
  // Statistics over t = 2 .. 6 s: nine steps of 0.5 s, 4.5 s.
  CHECK(m.lines[0].slack_events == 2);
  CHECK_THAT(m.lines[0].slack_time_fraction, WithinRel(2 * dt / 4.5, 1e-14));
  CHECK(m.lines[0].min_tension == -1.0);
  CHECK(m.lines[0].max_tension == 106.0);
  CHECK(m.lines[1].slack_events == 0);
  CHECK(m.lines[1].slack_time_fraction == 0.0);
  CHECK(m.lines[1].max_tension == expected_max_1);
  CHECK(m.lines[2].slack_events == 1);  // slack at the first step counted: taut before is assumed
  CHECK_THAT(m.lines[2].slack_time_fraction, WithinRel(4 * dt / 4.5, 1e-14));
  CHECK(m.lines[3].min_tension == 7.0);
  CHECK(m.lines[3].max_tension == 7.0);
  // The fifth line only counts in the whole-model metrics.
  CHECK(m.max_tension == 6e6);
}

TEST_CASE("per-line metrics of a body on two cables at offsets: the closed-form static tensions",
          "[cable][body]") {
  // A 1000 kg body hung at a = 1 m and b = 2 m from its CoG on two vertical cables of 5 m (10 segments,
  // 1 kg/m) in air, left at rest from statics: the moments about the CoG give T1 = W b / (a + b) and
  // T2 = W a / (a + b) at the connections, and each cable's segment tensions grow by their weight above
  // it: the lowest (at its middle) w g L / 20 above T, the highest 19 w g L / 20.
  model::Model m;
  m.environment.water_depth = 100.0;
  const double ea = 1.0e6, w_line = 1.0, length = 5.0, a = 1.0, b = 2.0, mass = 1000.0;
  const double g = m.environment.gravity;
  m.line_types.push_back({.name = "rope", .diameter = 0.02, .mass_per_length = w_line, .ea = ea, .mbl = 1e6});
  m.points.push_back({.name = "top_1", .kind = model::PointKind::fixed, .position = {-a, 0, 20}});
  m.points.push_back({.name = "top_2", .kind = model::PointKind::fixed, .position = {b, 0, 20}});
  model::Body body{.name = "beam",
                   .kind = model::BodyKind::free,
                   .position = {0, 0, 15.0},
                   .mass = mass,
                   .inertia = {100.0, 400.0, 400.0}};
  body.connections = {{.name = "end_1", .position = {-a, 0, 0}}, {.name = "end_2", .position = {b, 0, 0}}};
  m.bodies.push_back(body);
  for (int k = 1; k <= 2; ++k)
    m.lines.push_back({.name = "c" + std::to_string(k),
                       .line_type = "rope",
                       .end_a = "beam.end_" + std::to_string(k),
                       .end_b = "top_" + std::to_string(k),
                       .length = length,
                       .segments = 10});
  m.simulation = {.duration = 1.0, .integrator = model::Integrator::implicit, .output_interval = 0.01};
  REQUIRE(model::check(m).empty());
  const waves::StillWater water;
  cable::SimulateOptions options;
  options.record_series = false;
  const auto r = cable::simulate(m, water, options);
  REQUIRE(r.status == cable::RunStatus::ok);
  const double weight = mass * g, segment_weight = w_line * g * length / 10.0;
  const double t1 = weight * b / (a + b), t2 = weight * a / (a + b);
  // The statics' force tolerance, 1e-6 of the weight, is 3e-6 of T2, and the run from it stays at rest
  // within that; the closed form leaves out the cables' lean (1e-5 rad, cos - 1 = 5e-11). Measured
  // within 5e-8; tolerance 1e-5.
  CHECK_THAT(r.metrics.lines[0].min_tension, WithinRel(t1 + 0.5 * segment_weight, 1e-5));
  CHECK_THAT(r.metrics.lines[0].max_tension, WithinRel(t1 + 9.5 * segment_weight, 1e-5));
  CHECK_THAT(r.metrics.lines[1].min_tension, WithinRel(t2 + 0.5 * segment_weight, 1e-5));
  CHECK_THAT(r.metrics.lines[1].max_tension, WithinRel(t2 + 9.5 * segment_weight, 1e-5));
  CHECK(r.metrics.lines[0].slack_events == 0);
  CHECK(r.metrics.lines[1].slack_time_fraction == 0.0);
  CHECK(r.metrics.lines[2].max_tension == 0.0);  // the model has two lines
}

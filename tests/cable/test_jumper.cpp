// SPDX-License-Identifier: MIT
// The shipped jumper studies (issue 19): a 170 m flexible jumper with bending stiffness reaches statics
// from the straight guess, and both integrators give the same top tension history when its top is moved
// 10 m along x, y and z.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "seacable/io/load_model.hpp"
#include "seacable/study/run_case.hpp"

using namespace seacable;

namespace {

struct JumperRuns {
  cable::RunResult explicit_run, implicit_run;
};

/// The study along `axis`, through the ramp's end (27 s) and 8 s of the hold: both transients (the ramp's
/// start and its end, where the top's acceleration steps) are in. Explicit at 0.5 ms (below the damped
/// stable step, ~0.9 ms with the axial damping ratio 0.5), converged to 1.2 N against 0.25 ms; implicit at
/// 2.5 ms, which resolves the jumper's first axial mode (~5 Hz) that a 10 ms step with rho_inf = 0 damps.
JumperRuns run_jumper(char axis) {
  const std::filesystem::path file =
      std::filesystem::path(SEACABLE_SOURCE_DIR) / "studies" / (std::string("jumper_") + axis + ".toml");
  model::Model m = io::load_model(file.string()).model;
  m.simulation.duration = 35.0;
  JumperRuns runs;
  for (const auto scheme : {model::Integrator::explicit_, model::Integrator::implicit}) {
    m.simulation.integrator = scheme;
    m.simulation.time_step = scheme == model::Integrator::explicit_ ? 0.0005 : 0.0025;
    auto r = study::run_model(m, file.parent_path(), {}, true);
    (scheme == model::Integrator::explicit_ ? runs.explicit_run : runs.implicit_run) = std::move(r);
  }
  return runs;
}

/// Checks the two histories of one axis against each other, relative to the static top tension.
void check_agreement(char axis, double agreement) {
  const JumperRuns runs = run_jumper(axis);
  const auto& e = runs.explicit_run;
  const auto& i = runs.implicit_run;
  INFO("axis " << axis << ": " << e.message << i.message);
  REQUIRE(e.status == cable::RunStatus::ok);
  REQUIRE(i.status == cable::RunStatus::ok);
  // Same statics, from the same solver: the jumper's sag bend with EI, a tensioned line.
  CHECK(e.static_top_tension == i.static_top_tension);
  REQUIRE(e.series.time.size() == i.series.time.size());
  double largest = 0.0, at = 0.0;
  for (std::size_t k = 0; k < e.series.time.size(); ++k) {
    const double d = std::abs(e.series.top_tension[k] - i.series.top_tension[k]);
    if (d > largest) largest = d, at = e.series.time[k];
  }
  INFO("static top tension " << i.static_top_tension << " N; largest difference " << largest
                             << " N at t = " << at << " s; max " << e.metrics.top_tension_max << " / "
                             << i.metrics.top_tension_max << " N");
  CHECK(largest < agreement * i.static_top_tension);
}

}  // namespace

// The largest difference of the two histories, measured relative to the 47.1 kN static top tension: x 16 N
// (3.4e-4), y 1.9 N (4.0e-5), z 61 N (1.3e-3: the top rises 5 m out of the water); the tolerances are those
// with a margin of half again.
TEST_CASE("jumper x: statics, and both integrators agree on the top tension",
          "[cable][bending][studies][slow]") {
  check_agreement('x', 5e-4);
}

TEST_CASE("jumper y: statics, and both integrators agree on the top tension",
          "[cable][bending][studies][slow]") {
  check_agreement('y', 6e-5);
}

TEST_CASE("jumper z: statics, and both integrators agree on the top tension",
          "[cable][bending][studies][slow]") {
  check_agreement('z', 2e-3);
}

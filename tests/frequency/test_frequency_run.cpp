// SPDX-License-Identifier: MIT
// simulation.analysis = "frequency": a run through the study's run_model gives the frequency domain's
// metrics, close to the time domain's on the same models.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "seacable/io/load_model.hpp"
#include "seacable/study/run_case.hpp"
#include "seacable/waves/sea_from_model.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

TEST_CASE("analysis = frequency: a lift in waves, the metrics against the time domain's", "[frequency]") {
  const std::filesystem::path file =
      std::filesystem::path(SEACABLE_SOURCE_DIR) / "studies/lift_in_waves.toml";
  model::Model m = io::load_model(file).model;
  const auto key = waves::realisation_key(m.sea->realisation, 0, 0, 0);
  const auto td = study::run_model(m, file.parent_path(), key, false);
  m.simulation.analysis = model::Analysis::frequency;
  const auto fd = study::run_model(m, file.parent_path(), key, false);
  REQUIRE(td.status == cable::RunStatus::ok);
  REQUIRE(fd.status == cable::RunStatus::ok);
  CHECK(fd.integrator == "frequency");
  CHECK(fd.steps == 0);
  // One realisation of 580 s: measured -4.9 % (sigma), -1.3 % (the MPM against this run's maximum),
  // +7.8 % (payload displacement, MPM of its norm against the run's largest); the tolerances hold them
  // with margins of 1.5 to 3.
  INFO("sigma " << fd.metrics.top_tension_std << " against " << td.metrics.top_tension_std << "; max "
                << fd.metrics.top_tension_max << " against " << td.metrics.top_tension_max << "; payload "
                << fd.metrics.payload_max_displacement << " against " << td.metrics.payload_max_displacement);
  CHECK_THAT(fd.metrics.top_tension_mean, WithinRel(td.metrics.top_tension_mean, 5e-4));
  CHECK_THAT(fd.metrics.top_tension_std, WithinRel(td.metrics.top_tension_std, 0.08));
  CHECK_THAT(fd.metrics.top_tension_max, WithinRel(td.metrics.top_tension_max, 0.03));
  CHECK_THAT(fd.metrics.payload_max_displacement, WithinRel(td.metrics.payload_max_displacement, 0.15));
  INFO("payload velocity " << fd.metrics.payload_max_velocity << " against "
                           << td.metrics.payload_max_velocity << ", acceleration "
                           << fd.metrics.payload_max_acceleration << " against "
                           << td.metrics.payload_max_acceleration);
  // Measured +9.5 % (velocity) and -11.7 % (acceleration): MPMs of a norm against one run's largest value,
  // held at 20 % and 25 %.
  CHECK_THAT(fd.metrics.payload_max_velocity, WithinRel(td.metrics.payload_max_velocity, 0.2));
  CHECK_THAT(fd.metrics.payload_max_acceleration, WithinRel(td.metrics.payload_max_acceleration, 0.25));
  CHECK(fd.metrics.slack_time_fraction == 0.0);
}

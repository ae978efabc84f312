// SPDX-License-Identifier: MIT
// `seacable simulate CASE -o out.h5`: statics and one time-domain run of one case.
#include <omp.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/run_output.hpp"
#include "seacable/io/series_writer.hpp"
#include "seacable/study/run_case.hpp"
#include "seacable/waves/sea_from_model.hpp"

namespace seacable::cli {
namespace {

void print_summary(const cable::RunResult& r) {
  const auto& m = r.metrics;
  std::printf("  statics: top tension %.4g kN (%d iterations)\n", r.static_top_tension / 1e3,
              r.statics.iterations);
  if (r.integrator == "frequency")
    std::printf("  frequency-domain evaluation (linearised about statics), %.3g s wall\n", r.wall_time);
  else
    std::printf("  %s integration, dt %.4g s (explicit stable step %.3g s), %lld steps, %.3g s wall\n",
                r.integrator.c_str(), r.time_step, r.explicit_step_limit, static_cast<long long>(r.steps),
                r.wall_time);
  std::printf("  top tension: max %.4g kN, min %.4g kN, mean %.4g kN, std %.4g kN\n", m.top_tension_max / 1e3,
              m.top_tension_min / 1e3, m.top_tension_mean / 1e3, m.top_tension_std / 1e3);
  std::printf(
      "  tension anywhere: max %.4g kN, min %.4g kN; slack %.3g %% of the time, %lld snaps (peak %.4g kN)\n",
      m.max_tension / 1e3, m.min_tension / 1e3, 100.0 * m.slack_time_fraction,
      static_cast<long long>(m.snap_count), m.peak_snap_load / 1e3);
  std::printf("  payload: max displacement %.3g m, velocity %.3g m/s, acceleration %.3g m/s^2\n",
              m.payload_max_displacement, m.payload_max_velocity, m.payload_max_acceleration);
  if (m.body_max_acceleration > 0.0) {
    constexpr double deg = 180.0 / 3.14159265358979323846;
    std::printf(
        "  body: max surge %.3g m, sway %.3g m, heave %.3g m; roll %.3g deg, pitch %.3g deg, yaw %.3g deg\n",
        m.body_surge_max, m.body_sway_max, m.body_heave_max, deg * m.body_roll_max, deg * m.body_pitch_max,
        deg * m.body_yaw_max);
    std::printf("  body: std heave %.3g m, yaw %.3g deg; max acceleration %.3g m/s^2, angular %.3g rad/s^2\n",
                m.body_heave_std, deg * m.body_yaw_std, m.body_max_acceleration,
                m.body_max_angular_acceleration);
  }
  if (m.winch_max_drum_speed > 0.0 || m.winch_payout != 0.0)
    std::printf("  winch: payout %.4g m, max drum speed %.3g rad/s, motor torque %.4g N m, power %.4g kW\n",
                m.winch_payout, m.winch_max_drum_speed, m.winch_max_motor_torque, m.winch_max_power / 1e3);
  if (m.heave_reduction_factor > 0.0 || m.winch_speed_rms > 0.0 || m.compensator_stroke_used > 0.0)
    std::printf("  payload heave: std %.3g m, max %.3g m; reduction factor %.3g; winch speed rms %.3g m/s\n",
                m.payload_heave_std, m.payload_heave_max, m.heave_reduction_factor, m.winch_speed_rms);
  if (m.anchor_horizontal_force_max > 0.0)
    std::printf(
        "  anchor: horizontal max %.4g kN, mean %.4g kN; vertical max %.4g kN, min %.4g kN (> 0 uplift)\n",
        m.anchor_horizontal_force_max / 1e3, m.anchor_horizontal_force_mean / 1e3,
        m.anchor_vertical_force_max / 1e3, m.anchor_vertical_force_min / 1e3);
  if (r.integrator != "frequency")
    std::printf("  seabed clearance: least %.4g m (< 0 resting on the seabed)\n", m.seabed_clearance_min);
  if (m.compensator_stroke_used > 0.0)
    std::printf("  compensator: stroke used %.3g m, %lld end-stop hits\n", m.compensator_stroke_used,
                static_cast<long long>(m.compensator_end_stop_hits));
  if (r.status != cable::RunStatus::ok) std::printf("  run FAILED: %s\n", r.message.c_str());
}

}  // namespace

Action add_simulate(CLI::App& app, const Invocation& invocation) {
  auto* command = app.add_subcommand("simulate", "Run one case: statics, then the time-domain simulation");
  struct Options {
    std::string file;
    std::string output;
  };
  auto options = std::make_shared<Options>();
  command->add_option("case", options->file, "Model file (TOML)")->required();
  command->add_option("-o,--output", options->output, "Results file (.h5)")->required();
  return [options, invocation] {
    const auto start = io::utc_now_iso8601();
    io::ModelInput input;
    try {
      input = io::load_model(options->file);
    } catch (const io::InputError& e) {
      std::cerr << e.diagnostics().text();
      return int{exit_input_error};
    }
    // The sea of a single run is realisation `sea.realisation.realisation` of sea state 0, design 0.
    const model::Model& m = input.model;
    const auto settings = m.sea ? m.sea->realisation : model::WaveRealisation{};
    const auto key = waves::realisation_key(settings, 0, static_cast<std::uint64_t>(settings.realisation), 0);
    io::ResultsFile results(
        options->output, {input.path, input.text, io::join_command_line(invocation.argc, invocation.argv), "",
                          start, 1, omp_get_max_threads()});
    std::cout << options->file << ": " << input.model.title << "\n";
    auto group = results.root().create_group("run");
    // The series go to the file as they are recorded (bounded memory), the rest of the run after it.
    io::SeriesWriter series(group, m.simulation.output_interval);
    cable::RunResult run;
    try {
      run = study::run_model(m, std::filesystem::path(input.path).parent_path(), key, &series);
    } catch (const std::exception& e) {
      // simulate() records a run that diverges itself, with its series; anything else that stops the run
      // (the sea or the vessel motion cannot be built) is recorded the same way, so the file always says
      // why, as `seacable run` does for its failed rows.
      run.status = cable::RunStatus::diverged;
      run.message = e.what();
    }
    print_summary(run);
    series.finish();
    io::write_run(group, input.model, run);
    results.commit();  // a failed run is recorded, with its status and message, never lost
    std::cout << "results: " << std::filesystem::absolute(options->output).string() << "\n";
    // A failed run is written like any other (status and message in /run) and exits 1 (exit_failure):
    // scripts see the failure without opening the file, and the file says why.
    return int{run.status == cable::RunStatus::ok ? exit_ok : exit_failure};
  };
}

}  // namespace seacable::cli

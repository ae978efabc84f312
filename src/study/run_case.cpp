// SPDX-License-Identifier: MIT
// Model + realisation key -> water, vessel motion, simulation, run row.
#include "seacable/study/run_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "seacable/cable/line_properties.hpp"
#include "seacable/frequency/frequency_run.hpp"
#include "seacable/study/statistics.hpp"
#include "seacable/vessel/vessel_from_model.hpp"
#include "seacable/waves/current.hpp"
#include "seacable/waves/sea_from_model.hpp"

namespace seacable::study {

namespace {

cable::RunResult run_with(const model::Model& m, const std::filesystem::path& base_directory,
                          const waves::RealisationKey& key, bool record_series, cable::SeriesSink* sink,
                          const std::atomic<bool>* cancel) {
  // The frequency domain needs no realisation: every run of a sea state gives its spectral estimate.
  if (m.simulation.analysis == model::Analysis::frequency)
    return frequency::evaluate_frequency_run(m, base_directory);
  const waves::CurrentField current(m.environment.current, m.environment.water_depth);
  std::shared_ptr<const waves::WaterKinematics> water =
      std::make_shared<waves::CurrentField>(m.environment.current, m.environment.water_depth);
  waves::WaveComponents sea;
  if (m.sea) {
    sea = waves::realise_sea(*m.sea, m.environment, m.simulation.duration, key);
    water = waves::make_water(*m.sea, m.environment, sea);
  }
  cable::SimulateOptions options;
  options.steady_water = &current;
  options.record_series = record_series;
  options.series_sink = sink;
  options.cancel = cancel;
  if (m.vessel) {
    const auto* point = m.find_point(m.vessel->point);
    options.point_motions.emplace_back(
        static_cast<int>(point - m.points.data()),
        vessel::make_vessel_motion(*m.vessel, base_directory, sea, point->position, m.simulation.duration));
  }
  return cable::simulate(m, *water, options);
}

}  // namespace

cable::RunResult run_model(const model::Model& m, const std::filesystem::path& base_directory,
                           const waves::RealisationKey& key, bool record_series,
                           const std::atomic<bool>* cancel) {
  return run_with(m, base_directory, key, record_series, nullptr, cancel);
}

cable::RunResult run_model(const model::Model& m, const std::filesystem::path& base_directory,
                           const waves::RealisationKey& key, cable::SeriesSink* series) {
  return run_with(m, base_directory, key, false, series, nullptr);
}

waves::RealisationKey run_key(const model::Model& model, std::int64_t study_seed, const RunSpec& run) {
  model::WaveRealisation settings = model.sea ? model.sea->realisation : model::WaveRealisation{};
  settings.seed = study_seed;
  return waves::realisation_key(settings, static_cast<std::uint64_t>(run.sea_state),
                                static_cast<std::uint64_t>(run.realisation),
                                static_cast<std::uint64_t>(run.design));
}

namespace {

RunRow base_row(const RunSpec& run, const waves::RealisationKey& key) {
  RunRow row;
  row.attempt = 1;
  row.run_id = run.run_id;
  row.case_id = run.case_id;
  row.design = run.design;
  row.sea_state = run.sea_state;
  row.realisation = run.realisation;
  // The first draw of the key's wave stream: the same for every design meeting this sea.
  const auto u = waves::uniforms(key, waves::RandomStream::wave_components, 0);
  row.sea_seed = static_cast<std::uint64_t>(u[0] * 0x1.0p53);
  return row;
}

void set_message(RunRow& row, const std::string& message) {
  const std::size_t n = std::min(message.size(), sizeof(row.message) - 1);
  std::memcpy(row.message, message.data(), n);
  row.message[n] = '\0';
}

}  // namespace

RunRow make_run_row(const RunSpec& run, const waves::RealisationKey& key, const cable::RunResult& result,
                    double duration) {
  RunRow row = base_row(run, key);
  row.status =
      static_cast<std::int32_t>(result.status == cable::RunStatus::ok ? RunState::ok : RunState::failed);
  set_message(row, result.message);
  row.analysis = static_cast<std::int32_t>(result.integrator == "frequency" ? RunAnalysis::frequency
                                                                            : RunAnalysis::time);
  row.wall_time = result.wall_time;
  row.static_top_tension = result.static_top_tension;
  row.metrics = result.metrics;
  row.dynamic_amplification =
      result.static_top_tension > 0 ? result.metrics.top_tension_max / result.static_top_tension : NAN;
  row.top_tension_rayleigh_mpm = rayleigh_mpm(result.metrics.top_tension_mean, result.metrics.top_tension_std,
                                              duration, result.metrics.top_tension_tz);
  return row;
}

RunRow failed_run_row(const RunSpec& run, const waves::RealisationKey& key, const std::string& message) {
  RunRow row = base_row(run, key);
  row.status = static_cast<std::int32_t>(RunState::failed);
  set_message(row, message);
  row.dynamic_amplification = row.top_tension_rayleigh_mpm = NAN;
  return row;
}

double estimated_run_seconds(const model::Model& m) {
  double nodes = 0.0;
  for (const auto& line : m.lines) {
    const double growth = line.payout && line.payout->final_length
                              ? std::max(1.0, *line.payout->final_length / line.length)
                              : 1.0;
    nodes += static_cast<double>(line.segments) * growth + 1.0;
  }
  const bool implicit = m.simulation.integrator == model::Integrator::implicit;
  const double dt = m.simulation.time_step.value_or(implicit ? cable::automatic_implicit_step(m)
                                                             : 0.8 * cable::explicit_step_limit(m));
  const double steps = m.simulation.duration / std::max(dt, 1e-6);
  const double components =
      m.sea && m.sea->spectrum ? static_cast<double>(m.sea->realisation.components) : (m.sea ? 1.0 : 0.0);
  return steps * nodes * ((implicit ? 0.9e-6 : 0.12e-6) + 4e-9 * components);
}

}  // namespace seacable::study

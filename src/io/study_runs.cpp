// SPDX-License-Identifier: MIT
// A study's runs: case model, sea, simulation, row.
#include "seacable/io/study_runs.hpp"

#include <cmath>
#include <filesystem>
#include <memory>

#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/optimize_runs.hpp"
#include "seacable/study/run_case.hpp"

namespace seacable::io {
namespace {

std::filesystem::path base_directory(const StudyInput& input) {
  return std::filesystem::path(input.path).parent_path();
}

}  // namespace

std::vector<study::SeaState> study_sea_states(const StudyInput& input) {
  if (!input.study.sea_states.empty()) return input.study.sea_states;
  const auto& sea = input.base.sea;
  if (!sea || !sea->spectrum) return {{NAN, NAN, NAN, 1.0}};
  return {{sea->spectrum->hs, sea->spectrum->tp.value_or(NAN), sea->spectrum->heading, 1.0}};
}

model::Model case_model(const StudyInput& input, const study::Plan& plan, const study::RunSpec& run) {
  model::Model m = input.models.model_for(plan.design_point(run.design));
  if (!input.study.sea_states.empty())
    apply_sea_state(m, input.study.sea_states[static_cast<std::size_t>(run.sea_state)]);
  return m;
}

std::vector<study::ScreenLimit> study_screen_limits(const StudyInput& input, const study::Plan& plan) {
  if (input.envelope) return screen_limits(envelope_settings(input, plan).rules);
  if (input.optimize) return optimize_screen_limits(input, plan);
  return {};
}

study::RunFunction study_run_function(const StudyInput& input, const study::Plan& plan) {
  const double record = input.base.simulation.duration - input.base.simulation.metrics_start();
  const bool screen = input.base.simulation.analysis == model::Analysis::screen;
  auto limits = std::make_shared<const std::vector<study::ScreenLimit>>(
      screen ? study_screen_limits(input, plan) : std::vector<study::ScreenLimit>{});
  const double margin = input.base.simulation.screen_margin;
  return [&input, &plan, record, screen, limits, margin](const study::RunSpec& spec,
                                                         const std::atomic<bool>& cancel) {
    const model::Model m = case_model(input, plan, spec);
    const auto key = study::run_key(m, input.study.seed, spec);
    try {
      if (screen)
        return study::screened_run(m, base_directory(input), spec, key, record, *limits, margin, &cancel);
      const auto result = study::run_model(m, base_directory(input), key, false, &cancel);
      if (result.status == cable::RunStatus::cancelled) return study::RunRow{};  // pending: not done
      return study::make_run_row(spec, key, result, record);
    } catch (const std::exception& e) {
      return study::failed_run_row(spec, key, e.what());
    }
  };
}

cable::RunResult rerun_with_series(const StudyInput& input, const study::Plan& plan,
                                   const study::RunSpec& run) {
  const model::Model m = case_model(input, plan, run);
  return study::run_model(m, base_directory(input), study::run_key(m, input.study.seed, run), true);
}

}  // namespace seacable::io

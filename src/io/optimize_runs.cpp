// SPDX-License-Identifier: MIT
// The optimiser's runs and limits from a study file.
#include "seacable/io/optimize_runs.hpp"

#include <memory>
#include <stdexcept>

#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/study_runs.hpp"
#include "seacable/study/run_case.hpp"

namespace seacable::io {
namespace {

std::vector<std::string> variable_paths(const optimize::Problem& p) {
  std::vector<std::string> paths;
  for (const auto& v : p.variables)
    paths.push_back(v.path);
  return paths;
}

std::vector<study::FactorValue> values_of(const study::Plan& plan, std::int64_t design,
                                          std::span<const double> x) {
  auto values = plan.design_point(design);
  values.insert(values.end(), x.begin(), x.end());
  return values;
}

}  // namespace

optimize::Settings optimize_settings(const StudyInput& input, const study::Plan& plan) {
  if (!input.optimize) throw std::invalid_argument("the study has no [optimize]");
  optimize::Settings s;
  s.problem = *input.optimize;
  s.designs = plan.designs();
  s.sea_state_weights.clear();
  for (const auto& st : study_sea_states(input))
    s.sea_state_weights.push_back(st.probability);
  s.realisations = plan.realisations();
  s.confidence = input.study.confidence;
  s.bootstrap_resamples = static_cast<int>(input.study.bootstrap_resamples);
  s.seed = input.study.seed;
  s.objective_value = criterion_reader(s.problem.objective.criterion);
  const auto models = input.models.with_paths(variable_paths(s.problem));
  for (const auto& c : s.problem.constraints) {
    s.constraint_values.push_back(c.sum.empty() ? criterion_reader(c.criterion) : optimize::RowValue{});
    std::vector<double> limits;
    for (std::int64_t d = 0; d < plan.designs(); ++d) {
      double scale = 1.0;
      if (!c.criterion.of.empty()) {
        std::string error;
        const auto x = input.models.number_at(plan.design_point(d), c.criterion.of, error);
        if (!x) throw std::invalid_argument(error);  // load_study checked the path in the model
        scale = *x;
      }
      limits.push_back(c.criterion.limit * scale);
    }
    s.constraint_limits.push_back(std::move(limits));
  }
  const auto& constraints = input.optimize->constraints;
  s.design_sum = [models, &plan, &constraints](std::size_t k, std::int64_t design,
                                               std::span<const double> x) {
    const auto values = values_of(plan, design, x);
    double sum = 0;
    for (const auto& path : constraints.at(k).sum) {
      std::string error;
      const auto v = models.number_at(values, path, error);
      sum += v ? *v : NAN;
    }
    return sum;
  };
  return s;
}

std::vector<study::ScreenLimit> optimize_screen_limits(const StudyInput& input, const study::Plan& plan) {
  const auto s = optimize_settings(input, plan);
  std::vector<envelope::CriterionRule> rules;
  for (std::size_t k = 0; k < s.problem.constraints.size(); ++k)
    if (s.problem.constraints[k].sum.empty())  // a design sum needs no run
      rules.push_back({s.problem.constraints[k].criterion, s.constraint_limits[k], s.constraint_values[k]});
  return screen_limits(rules);
}

optimize::PointRun optimize_run_function(const StudyInput& input, const study::Plan& plan) {
  const double record = input.base.simulation.duration - input.base.simulation.metrics_start();
  const auto directory = std::filesystem::path(input.path).parent_path();
  const auto models = input.models.with_paths(variable_paths(*input.optimize));
  const bool screen = input.base.simulation.analysis == model::Analysis::screen;
  auto limits = std::make_shared<const std::vector<study::ScreenLimit>>(
      screen ? optimize_screen_limits(input, plan) : std::vector<study::ScreenLimit>{});
  const double margin = input.base.simulation.screen_margin;
  return [&input, &plan, record, directory, models, screen, limits, margin](
             const optimize::Point& p, const study::RunSpec& spec, const std::atomic<bool>& cancel) {
    study::RunRow failed;
    try {
      model::Model m = models.model_for(values_of(plan, p.design, p.x));
      if (!input.study.sea_states.empty())
        apply_sea_state(m, input.study.sea_states[static_cast<std::size_t>(spec.sea_state)]);
      const auto key = study::run_key(m, input.study.seed, spec);
      try {
        if (screen) return study::screened_run(m, directory, spec, key, record, *limits, margin, &cancel);
        const auto result = study::run_model(m, directory, key, false, &cancel);
        if (result.status == cable::RunStatus::cancelled) return study::RunRow{};
        return study::make_run_row(spec, key, result, record);
      } catch (const std::exception& e) {
        return study::failed_run_row(spec, key, e.what());
      }
    } catch (const std::exception& e) {
      // A design the model rejects (a variable out of the model's range) is a failed evaluation.
      return study::failed_run_row(spec, {}, e.what());
    }
  };
}

}  // namespace seacable::io

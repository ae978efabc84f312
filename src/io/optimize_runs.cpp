// SPDX-License-Identifier: MIT
// The optimiser's runs and limits from a study file.
#include "seacable/io/optimize_runs.hpp"

#include <memory>
#include <stdexcept>

#include "optimize_schema.hpp"
#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/study_runs.hpp"
#include "seacable/study/run_case.hpp"

namespace seacable::io {
namespace {

/// The optimiser's designs: its cases (or one, the model as written) x the study's design variants, the
/// case slowest; per case the models with its buoys left out and its keys set, before and after the
/// variables it optimises are added as paths.
struct Designs {
  std::int64_t variants = 1;
  std::vector<optimize::Case> cases;
  std::vector<CaseModels> plain, with_variables;

  Designs(const StudyInput& input, const study::Plan& plan) : variants(plan.designs()) {
    cases = input.optimize->cases;
    if (cases.empty())
      cases.push_back({"", {}, {}, {}, std::vector<char>(input.optimize->variables.size(), 1)});
    for (const auto& c : cases) {
      plain.push_back(input.models.with_changes(c.removed_buoys, c.paths, c.values));
      std::vector<std::string> paths;
      for (std::size_t i = 0; i < c.active.size(); ++i)
        if (c.active[i]) paths.push_back(input.optimize->variables[i].path);
      with_variables.push_back(plain.back().with_paths(paths));
    }
  }
  [[nodiscard]] std::int64_t count() const { return variants * static_cast<std::int64_t>(cases.size()); }
  [[nodiscard]] std::size_t case_of(std::int64_t design) const {
    return static_cast<std::size_t>(design / variants);
  }
  [[nodiscard]] std::int64_t variant_of(std::int64_t design) const { return design % variants; }
  /// A design's values: one per factor, then one per variable its case optimises.
  [[nodiscard]] std::vector<study::FactorValue> values_of(const study::Plan& plan, std::int64_t design,
                                                          std::span<const double> x) const {
    auto values = plan.design_point(variant_of(design));
    const auto& active = cases[case_of(design)].active;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (active.at(i)) values.emplace_back(x[i]);
    return values;
  }
};

}  // namespace

optimize::Settings optimize_settings(const StudyInput& input, const study::Plan& plan) {
  if (!input.optimize) throw std::invalid_argument("the study has no [optimize]");
  const auto designs = std::make_shared<const Designs>(input, plan);
  optimize::Settings s;
  s.problem = *input.optimize;
  s.designs = designs->count();
  for (std::int64_t d = 0; d < s.designs; ++d)
    s.active_variables.push_back(designs->cases[designs->case_of(d)].active);
  s.sea_state_weights.clear();
  for (const auto& st : study_sea_states(input))
    s.sea_state_weights.push_back(st.probability);
  s.realisations = plan.realisations();
  s.confidence = input.study.confidence;
  s.bootstrap_resamples = static_cast<int>(input.study.bootstrap_resamples);
  s.seed = input.study.seed;
  s.objective_value = criterion_reader(s.problem.objective.criterion);
  for (const auto& c : s.problem.constraints) {
    s.constraint_values.push_back(c.sum.empty() ? criterion_reader(c.criterion) : optimize::RowValue{});
    std::vector<double> limits;
    for (std::int64_t d = 0; d < s.designs; ++d) {
      double scale = 1.0;
      if (!c.criterion.of.empty()) {
        std::string error;
        const auto x = designs->plain[designs->case_of(d)].number_at(
            plan.design_point(designs->variant_of(d)), c.criterion.of, error);
        if (!x) throw std::invalid_argument(error);  // load_study checked the path in the model
        scale = *x;
      }
      limits.push_back(c.criterion.limit * scale);
    }
    s.constraint_limits.push_back(std::move(limits));
  }
  const auto& constraints = input.optimize->constraints;
  s.design_sum = [designs, &plan, &constraints](std::size_t k, std::int64_t design,
                                                std::span<const double> x) {
    const auto& c = designs->cases[designs->case_of(design)];
    const auto values = designs->values_of(plan, design, x);
    double sum = 0;
    for (const auto& path : constraints.at(k).sum) {
      if (detail::names_removed_buoy(path, c.removed_buoys)) continue;  // a buoy the case leaves out
      std::string error;
      const auto v = designs->with_variables[designs->case_of(design)].number_at(values, path, error);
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
  const auto designs = std::make_shared<const Designs>(input, plan);
  const bool screen = input.base.simulation.analysis == model::Analysis::screen;
  auto limits = std::make_shared<const std::vector<study::ScreenLimit>>(
      screen ? optimize_screen_limits(input, plan) : std::vector<study::ScreenLimit>{});
  const double margin = input.base.simulation.screen_margin;
  return [&input, &plan, record, directory, designs, screen, limits, margin](
             const optimize::Point& p, const study::RunSpec& spec, const std::atomic<bool>& cancel) {
    study::RunRow failed;
    try {
      model::Model m = designs->with_variables[designs->case_of(p.design)].model_for(
          designs->values_of(plan, p.design, p.x));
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

// SPDX-License-Identifier: MIT
// The envelope's runs and criteria from a study file.
#include "seacable/io/envelope_runs.hpp"

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "seacable/frequency/frequency_run.hpp"
#include "seacable/io/study_results.hpp"
#include "seacable/study/run_case.hpp"

namespace seacable::io {

std::function<double(const study::RunRow&)> run_metric_reader(const std::string& name) {
  const auto type = run_row_type();
  for (const auto& m : type.layout().members()) {
    if (m.name != name) continue;
    const std::size_t offset = m.offset;
    if (m.kind == hdf5::MemberKind::int64)
      return [offset](const study::RunRow& row) {
        std::int64_t v = 0;
        std::memcpy(&v, reinterpret_cast<const unsigned char*>(&row) + offset, sizeof v);
        return static_cast<double>(v);
      };
    return [offset](const study::RunRow& row) {
      double v = 0;
      std::memcpy(&v, reinterpret_cast<const unsigned char*>(&row) + offset, sizeof v);
      return v;
    };
  }
  throw std::invalid_argument("no run metric named '" + name + "'");
}

namespace {

std::function<double(const study::RunRow&)> event_reader(envelope::Event event) {
  switch (event) {
    case envelope::Event::slack:
      return [](const study::RunRow& r) { return r.metrics.slack_time_fraction > 0 ? 1.0 : 0.0; };
    case envelope::Event::snap:
      return [](const study::RunRow& r) { return r.metrics.snap_count > 0 ? 1.0 : 0.0; };
    case envelope::Event::end_stop:
      return [](const study::RunRow& r) { return r.metrics.compensator_end_stop_hits > 0 ? 1.0 : 0.0; };
  }
  throw std::logic_error("unknown event");
}

}  // namespace

std::function<double(const study::RunRow&)> criterion_reader(const envelope::Criterion& c) {
  return c.statistic == envelope::Statistic::probability ? event_reader(c.event)
                                                         : run_metric_reader(c.metric);
}

envelope::SearchSettings envelope_settings(const StudyInput& input, const study::Plan& plan) {
  if (!input.envelope) throw std::invalid_argument("the study has no [envelope]");
  envelope::SearchSettings s;
  s.envelope = *input.envelope;
  s.designs = plan.designs();
  s.confidence = input.study.confidence;
  s.bootstrap_resamples = static_cast<int>(input.study.bootstrap_resamples);
  s.seed = input.study.seed;
  for (const auto& c : s.envelope.criteria) {
    envelope::CriterionRule rule;
    rule.criterion = c;
    rule.value = criterion_reader(c);
    for (std::int64_t d = 0; d < plan.designs(); ++d) {
      double scale = 1.0;
      if (!c.of.empty()) {
        std::string error;
        const auto x = input.models.number_at(plan.design_point(d), c.of, error);
        if (!x) throw std::invalid_argument(error);  // load_study checked every variant already
        scale = *x;
      }
      rule.limits.push_back(c.limit * scale);
    }
    s.rules.push_back(std::move(rule));
  }
  return s;
}

std::vector<study::ScreenLimit> screen_limits(std::span<const envelope::CriterionRule> rules) {
  std::vector<study::ScreenLimit> out;
  for (const auto& rule : rules)
    out.push_back({rule.value, rule.limits,
                   rule.criterion.statistic != envelope::Statistic::probability &&
                       frequency::estimates_metric(rule.criterion.metric)});
  return out;
}

envelope::SeaStateRun envelope_run_function(const StudyInput& input, const study::Plan& plan) {
  const double record = input.base.simulation.duration - input.base.simulation.metrics_start();
  const auto directory = std::filesystem::path(input.path).parent_path();
  const bool screen = input.base.simulation.analysis == model::Analysis::screen;
  auto limits = std::make_shared<const std::vector<study::ScreenLimit>>(
      screen ? screen_limits(envelope_settings(input, plan).rules) : std::vector<study::ScreenLimit>{});
  const double margin = input.base.simulation.screen_margin;
  return [&input, &plan, record, directory, screen, limits, margin](
             const envelope::SeaStateQuery& q, const study::RunSpec& spec, const std::atomic<bool>& cancel) {
    model::Model m = input.models.model_for(plan.design_point(q.design));
    apply_sea_state(m, {q.hs, q.tp, q.heading, 1.0});
    // spec.sea_state is the cell, not the Hs level: every Hs of a cell meets the same seas.
    const auto key = study::run_key(m, input.study.seed, spec);
    try {
      if (screen) return study::screened_run(m, directory, spec, key, record, *limits, margin, &cancel);
      const auto result = study::run_model(m, directory, key, false, &cancel);
      if (result.status == cable::RunStatus::cancelled) return study::RunRow{};
      return study::make_run_row(spec, key, result, record);
    } catch (const std::exception& e) {
      return study::failed_run_row(spec, key, e.what());
    }
  };
}

}  // namespace seacable::io

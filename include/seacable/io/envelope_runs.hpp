// SPDX-License-Identifier: MIT
// What the envelope search needs from a study file: the run of one realisation of one sea state of a
// design variant, and the criteria with their limits resolved per variant. Shared by `seacable envelope`
// and the tests.
#pragma once

#include <vector>

#include "seacable/envelope/search.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/study/plan.hpp"
#include "seacable/study/screen.hpp"

namespace seacable::io {

/// The value of a run-table metric column of a row, by name (as in study_metric_names()).
[[nodiscard]] std::function<double(const study::RunRow&)> run_metric_reader(const std::string& name);

/// The figure of a run row that a criterion judges: its metric, or 1/0 for whether its event happened
/// (the envelope's criteria and the optimiser's objective and constraints alike).
[[nodiscard]] std::function<double(const study::RunRow&)> criterion_reader(const envelope::Criterion& c);

/// The search settings of the study's [envelope]: criteria with absolute limits per design variant (a
/// limit `of` a model value is that fraction of each variant's value), the study's confidence, resamples
/// and seed. The input must have an envelope.
[[nodiscard]] envelope::SearchSettings envelope_settings(const StudyInput& input, const study::Plan& plan);

/// The criteria as analysis = "screen" checks a frequency-domain row against them: a probability (of an
/// event the frequency domain cannot count) and a metric it does not estimate always go to the time
/// domain.
[[nodiscard]] std::vector<study::ScreenLimit> screen_limits(std::span<const envelope::CriterionRule> rules);

/// One realisation of a sea state: the design variant's model with the sea state set, its sea keyed by
/// (study seed, cell, realisation) through the run spec, simulated (screened against the envelope's
/// criteria with analysis = "screen"). `input` and `plan` must outlive it.
[[nodiscard]] envelope::SeaStateRun envelope_run_function(const StudyInput& input, const study::Plan& plan);

}  // namespace seacable::io

// SPDX-License-Identifier: MIT
// What one run of a study is, given the study file: its case model, its sea, and the function the
// scheduler calls for it. Shared by `seacable run`, the results file and bench/bench_study.
#pragma once

#include <vector>

#include "seacable/cable/simulation.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/study/executor.hpp"
#include "seacable/study/plan.hpp"
#include "seacable/study/screen.hpp"

namespace seacable::io {

/// The study's sea states as run: its own, or the base model's sea as the one sea state (NaN where the
/// base model has no spectrum).
[[nodiscard]] std::vector<study::SeaState> study_sea_states(const StudyInput& input);

/// The model of a run's case: its design variant's model with its sea state set.
[[nodiscard]] model::Model case_model(const StudyInput& input, const study::Plan& plan,
                                      const study::RunSpec& run);

/// The criteria a screened study's runs are checked against: its [envelope]'s, else its [optimize]
/// constraints, else none (every run then stays in the frequency domain).
[[nodiscard]] std::vector<study::ScreenLimit> study_screen_limits(const StudyInput& input,
                                                                  const study::Plan& plan);

/// The run function for study::execute: case model, realisation key, simulation (screened with
/// analysis = "screen"), run row. A cancelled
/// run comes back pending (not done), one that throws comes back failed with the reason. `input` and
/// `plan` must outlive it.
[[nodiscard]] study::RunFunction study_run_function(const StudyInput& input, const study::Plan& plan);

/// A run once more with its time series recorded: runs are deterministic, so this is the run of its row.
[[nodiscard]] cable::RunResult rerun_with_series(const StudyInput& input, const study::Plan& plan,
                                                 const study::RunSpec& run);

}  // namespace seacable::io

// SPDX-License-Identifier: MIT
// What the optimiser needs from a study file: the settings of its [optimize] (limits per design variant,
// sea-state weights, metric readers) and the run of one realisation of one sea state of a design. Shared
// by `seacable optimize` and the tests.
#pragma once

#include "seacable/io/load_study.hpp"
#include "seacable/optimize/optimizer.hpp"
#include "seacable/study/plan.hpp"
#include "seacable/study/screen.hpp"

namespace seacable::io {

/// The optimiser's settings for the study's [optimize] (which the input must have): the study's design
/// variants as the outer cases, its sea states' probabilities as weights, its realisations, confidence,
/// resamples and seed. `input` and `plan` must outlive them.
[[nodiscard]] optimize::Settings optimize_settings(const StudyInput& input, const study::Plan& plan);

/// The [optimize] constraints on run statistics (not the design sums) as analysis = "screen" checks
/// a frequency-domain row against them.
[[nodiscard]] std::vector<study::ScreenLimit> optimize_screen_limits(const StudyInput& input,
                                                                     const study::Plan& plan);

/// One realisation of one sea state of a design: the design variant's model with the variables written at
/// their key paths and the sea state set, its sea keyed by (study seed, sea state, realisation), so that
/// every design meets the same seas. `input` and `plan` must outlive it.
[[nodiscard]] optimize::PointRun optimize_run_function(const StudyInput& input, const study::Plan& plan);

}  // namespace seacable::io

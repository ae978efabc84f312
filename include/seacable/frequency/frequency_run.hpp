// SPDX-License-Identifier: MIT
// A run of a model evaluated in the frequency domain (simulation.analysis = "frequency"): the run metrics
// that have a frequency-domain estimate, from the response spectra or the harmonic response.
#pragma once

#include <filesystem>
#include <string_view>

#include "seacable/cable/simulation.hpp"
#include "seacable/model/model.hpp"

namespace seacable::frequency {

/// Linearises the model about statics and evaluates its excitation: an irregular sea through the vessel's
/// RAOs (spectral response; every realisation gives the same result), a regular wave through them, or the
/// prescribed points' regular motion (harmonic response). The metrics without an estimate (snaps, winch and
/// compensator) are 0 (docs/frequency-domain.md). A model with
/// nothing that moves gives its statics. Never throws for a failed evaluation: status diverged and a
/// message, as the time domain's simulate().
[[nodiscard]] cable::RunResult evaluate_frequency_run(const model::Model& model,
                                                      const std::filesystem::path& base_directory);

/// Whether evaluate_frequency_run estimates the run-table metric `name` (the table of
/// docs/frequency-domain.md): tensions, the top tension's statistics and the payload's motion. Not the
/// slack time (a Gaussian tail, wrong exactly where slack matters), snaps, winch, compensator and body
/// metrics.
[[nodiscard]] bool estimates_metric(std::string_view name) noexcept;

}  // namespace seacable::frequency

// SPDX-License-Identifier: MIT
// One run of a case model in its random sea: the water, the vessel's motion and the simulation, from the
// model and a realisation key. Shared by `seacable simulate` and every run of a study.
#pragma once

#include <atomic>
#include <filesystem>

#include "seacable/cable/simulation.hpp"
#include "seacable/model/model.hpp"
#include "seacable/study/plan.hpp"
#include "seacable/study/run_row.hpp"
#include "seacable/waves/random_stream.hpp"

namespace seacable::study {

/// Realises the model's sea for `key` (none: still water and current), moves the vessel's point by its
/// RAOs or motion file (relative names from `base_directory`), and simulates. A run that diverges comes
/// back with its status (statics and solver failures included); other failures (an unreadable motion file)
/// throw.
[[nodiscard]] cable::RunResult run_model(const model::Model& model,
                                         const std::filesystem::path& base_directory,
                                         const waves::RealisationKey& key, bool record_series,
                                         const std::atomic<bool>* cancel = nullptr);
/// The same, with the time series streamed to `series` as they are recorded (none kept in the result).
[[nodiscard]] cable::RunResult run_model(const model::Model& model,
                                         const std::filesystem::path& base_directory,
                                         const waves::RealisationKey& key, cable::SeriesSink* series);

/// The realisation key of a run: study seed, sea state, realisation, and the design only when the model
/// asks for decorrelated designs.
[[nodiscard]] waves::RealisationKey run_key(const model::Model& model, std::int64_t study_seed,
                                            const RunSpec& run);

/// The run-table row of a finished run (ids, status, derived metrics); `message` is cut to fit.
[[nodiscard]] RunRow make_run_row(const RunSpec& run, const waves::RealisationKey& key,
                                  const cable::RunResult& result, double duration);
/// The row of a run that threw: failed, with the reason.
[[nodiscard]] RunRow failed_run_row(const RunSpec& run, const waves::RealisationKey& key,
                                    const std::string& message);

/// A rough wall time of one run on one core [s], from its node-steps (implicit ~0.9 us, explicit ~0.12 us
/// per node and step, plus ~4 ns per wave component and node-step: bench/bench_cable's and bench_sea's
/// figures on the development machine), for the plan's cost estimate.
[[nodiscard]] double estimated_run_seconds(const model::Model& model);

}  // namespace seacable::study

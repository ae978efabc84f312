// SPDX-License-Identifier: MIT
// Writing one run (statics, metrics, time series) into a results file group.
#pragma once

#include "seacable/cable/simulation.hpp"
#include "seacable/io/hdf5/group.hpp"

namespace seacable::io {

/// The run metrics as a compound row type, shared by the single-run file and the study's run table.
[[nodiscard]] hdf5::CompoundType<cable::RunMetrics> run_metrics_type();

/// Writes `run` of `model` under `group`: attributes (status, message, integrator, time step, steps,
/// wall time), /statics, /metrics (one row) and, if recorded, /time_series (docs/results-format.md).
void write_run(hdf5::Group& group, const model::Model& model, const cable::RunResult& run);

}  // namespace seacable::io

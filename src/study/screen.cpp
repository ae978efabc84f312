// SPDX-License-Identifier: MIT
// The frequency domain first, the time domain near a limit.
#include "seacable/study/screen.hpp"

#include <cmath>

#include "seacable/study/run_case.hpp"

namespace seacable::study {

bool needs_time_domain(const RunRow& row, std::span<const ScreenLimit> limits, double margin) {
  if (row.status != static_cast<std::int32_t>(RunState::ok)) return true;
  for (const auto& l : limits) {
    if (!l.estimated) return true;
    const double limit = l.limits.at(static_cast<std::size_t>(row.design));
    const double value = l.value(row);
    // A zero limit has no relative distance: only the time domain can say which side a run is on.
    if (!std::isfinite(value) || !std::isfinite(limit) || limit == 0.0) return true;
    if (std::abs(value / limit - 1.0) <= margin) return true;
  }
  return false;
}

RunRow screened_run(const model::Model& model, const std::filesystem::path& base_directory,
                    const RunSpec& spec, const waves::RealisationKey& key, double record,
                    std::span<const ScreenLimit> limits, double margin, const std::atomic<bool>* cancel) {
  model::Model m = model;
  m.simulation.analysis = model::Analysis::frequency;
  const RunRow fd = make_run_row(spec, key, run_model(m, base_directory, key, false, cancel), record);
  if (!needs_time_domain(fd, limits, margin)) return fd;
  m.simulation.analysis = model::Analysis::time;
  const auto td = run_model(m, base_directory, key, false, cancel);
  if (td.status == cable::RunStatus::cancelled) return RunRow{};
  return make_run_row(spec, key, td, record);
}

}  // namespace seacable::study

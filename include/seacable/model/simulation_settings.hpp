// SPDX-License-Identifier: MIT
// How long and how finely a time-domain run is simulated and recorded.
#pragma once

#include <optional>

namespace seacable::model {

enum class Integrator { explicit_, implicit };

/// How a run is evaluated: in the time domain, linearised about statics in the frequency domain, or
/// screened (the frequency domain first, the time domain where a criterion's limit is near).
enum class Analysis { time, frequency, screen };

struct SimulationSettings {
  double duration = 0.0;              ///< s: simulated time after statics
  std::optional<double> time_step{};  ///< s: none = chosen from the stiffest segment (explicit) or accuracy
  Integrator integrator = Integrator::implicit;
  Analysis analysis = Analysis::time;
  /// -: with analysis = screen, a run is repeated in the time domain where a criterion's frequency-domain
  /// figure is within this share of its limit, |value / limit - 1| <= margin (docs/frequency-domain.md).
  double screen_margin = 0.25;
  double ramp = 0.0;             ///< s: time over which the excitation is ramped in
  double output_interval = 0.1;  ///< s: sampling interval of recorded time series
  /// -: spectral radius at infinite frequency of the implicit scheme (generalised-alpha): 0 removes the
  /// unresolved axial frequencies of a long step in one step, 1 keeps everything (no numerical damping).
  double rho_infinity = 0.0;
  /// s: run metrics (extremes, statistics, slack, snaps) are taken from this time on, leaving out the
  /// ramp and the start-up transient; none = the end of the ramp.
  std::optional<double> statistics_start{};
  [[nodiscard]] double metrics_start() const { return statistics_start.value_or(ramp); }
  /// Also run the model without heave compensation (active control and passive compensator) in the same
  /// water, for the heave_reduction_factor metric: twice the cost.
  bool heave_reference = false;
};

}  // namespace seacable::model

// SPDX-License-Identifier: MIT
// A run function whose criteria are analytic in Hs with known limits per cell, for the search's tests
// (shared by the Catch2 tests and the MPI check).
#pragma once

#include <cmath>

#include "seacable/envelope/search.hpp"

namespace seacable::envelope::testing {

/// Tension-like value per unit Hs in a cell: differs by design, heading and Tp so that every cell has its
/// own limit.
inline double gain(const SeaStateQuery& q) {
  return 1.0 + 0.3 * static_cast<double>(q.design) + 0.17 * static_cast<double>(q.tp_index) +
         0.11 * std::cos(q.heading);
}
/// The Hs above which the event happens in a cell.
inline double event_hs(const SeaStateQuery& q) {
  return 2.2 + 0.4 * static_cast<double>(q.tp_index);
}

inline constexpr double tension_limit = 3.0;  ///< of `top_tension_max max`: the limit Hs is 3 / gain

/// top_tension_max = Hs x gain (the same in every realisation); slack in every run above event_hs;
/// payload_max_velocity noisy (from the realisation, as a sea would be) for the Gumbel criterion.
inline study::RunRow analytic_run(const SeaStateQuery& q, const study::RunSpec& spec,
                                  const std::atomic<bool>&) {
  study::RunRow row;
  row.status = static_cast<std::int32_t>(study::RunState::ok);
  row.run_id = spec.run_id, row.case_id = spec.case_id, row.design = spec.design;
  row.sea_state = spec.sea_state, row.realisation = spec.realisation;
  row.metrics.top_tension_max = q.hs * gain(q);
  row.metrics.slack_time_fraction = q.hs > event_hs(q) ? 0.1 : 0.0;
  // A noise that depends on the cell and realisation only (common random numbers), never on Hs.
  const double u = std::fmod(
      std::sin(static_cast<double>(spec.sea_state * 977 + spec.realisation * 131 + 7)) * 43758.5453, 1.0);
  row.metrics.payload_max_velocity = 0.1 * q.hs * (1.0 + 0.2 * std::abs(u));
  return row;
}

inline SearchSettings analytic_settings() {
  SearchSettings s;
  s.envelope.tp = {6.0, 8.0, 10.0};
  s.envelope.headings = {0.0, 1.5707963267948966};
  s.envelope.hs_min = 0.5, s.envelope.hs_max = 4.0, s.envelope.hs_step = 0.1;
  s.envelope.realisations_first = 8, s.envelope.realisations_max = 32;
  s.designs = 2;
  s.confidence = 0.9;
  s.bootstrap_resamples = 200;
  s.seed = 7;
  Criterion tension;
  tension.metric = "top_tension_max", tension.statistic = Statistic::max, tension.limit = tension_limit;
  Criterion slack;
  slack.statistic = Statistic::probability, slack.event = Event::slack, slack.limit = 0.5;
  Criterion speed;  // never governs: 0.1 x 4 x 1.2 < 1
  speed.metric = "payload_max_velocity", speed.statistic = Statistic::mpm, speed.limit = 1.0;
  s.envelope.criteria = {tension, slack, speed};
  s.rules = {{tension,
              {tension_limit, tension_limit},
              [](const study::RunRow& r) { return r.metrics.top_tension_max; }},
             {slack,
              {0.5, 0.5},
              [](const study::RunRow& r) { return r.metrics.slack_time_fraction > 0 ? 1.0 : 0.0; }},
             {speed, {1.0, 1.0}, [](const study::RunRow& r) { return r.metrics.payload_max_velocity; }}};
  return s;
}

}  // namespace seacable::envelope::testing

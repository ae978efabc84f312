// SPDX-License-Identifier: MIT
// The keys that name a statistic of a run metric over a sea state's realisations (metric, statistic, level,
// event), declared once for the envelope's criteria and the optimiser's objective and constraints.
#pragma once

#include "schema.hpp"
#include "seacable/envelope/envelope.hpp"

namespace seacable::io::detail {

/// What each table says of the statistic in its own terms.
struct StatisticDocs {
  const char* statistic;          ///< the `statistic` key's documentation
  const char* statistic_example;  ///< and its example
  const char* level;              ///< the `level` key's documentation
  const char* event_example;      ///< the `event` key's example
};

/// Declares `metric`, `statistic`, `level` and `event` on a table whose row type has those members.
template <class Row>
void statistic_keys(TableSchema<Row>& s, const StatisticDocs& docs) {
  using envelope::Statistic;
  s.key("metric", &Row::metric)
      .doc("Run metric (names as in the run table); not used by probability")
      .example("\"top_tension_max\"");
  s.choice("statistic", &Row::statistic,
           {{"mpm", Statistic::mpm},
            {"p90", Statistic::p90},
            {"mean", Statistic::mean},
            {"max", Statistic::max},
            {"percentile", Statistic::percentile},
            {"probability", Statistic::probability}})
      .doc(docs.statistic)
      .example(docs.statistic_example);
  s.key("level", &Row::level).at_least(0).at_most(100).doc(docs.level).example("95.0");
  s.choice("event", &Row::event,
           {{"slack", envelope::Event::slack},
            {"snap", envelope::Event::snap},
            {"end_stop", envelope::Event::end_stop}})
      .doc("For probability: some segment slack, a snap load, or a compensator end-stop hit")
      .example(docs.event_example);
}

}  // namespace seacable::io::detail

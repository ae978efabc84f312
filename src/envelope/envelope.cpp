// SPDX-License-Identifier: MIT
// The Hs levels of a search and the names of criteria.
#include "seacable/envelope/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace seacable::envelope {

std::vector<double> hs_levels(const Envelope& e) {
  std::vector<double> out;
  if (!(e.hs_step > 0) || !(e.hs_max >= e.hs_min)) return out;
  // A level within a millionth of a step of hs_max is hs_max: 0.5 + 7 x 0.5 must not add a level 4.0000001.
  const auto steps = static_cast<std::int64_t>(std::ceil((e.hs_max - e.hs_min) / e.hs_step - 1e-6));
  for (std::int64_t k = 0; k <= steps; ++k)
    out.push_back(std::min(e.hs_min + static_cast<double>(k) * e.hs_step, e.hs_max));
  return out;
}

const char* statistic_name(Statistic s) noexcept {
  switch (s) {
    case Statistic::mpm:
      return "mpm";
    case Statistic::p90:
      return "p90";
    case Statistic::mean:
      return "mean";
    case Statistic::max:
      return "max";
    case Statistic::percentile:
      return "percentile";
    case Statistic::probability:
      return "probability";
  }
  return "?";
}

const char* event_name(Event e) noexcept {
  switch (e) {
    case Event::slack:
      return "slack";
    case Event::snap:
      return "snap";
    case Event::end_stop:
      return "end_stop";
  }
  return "?";
}

std::string describe(const Criterion& c) {
  char limit[48];
  std::snprintf(limit, sizeof limit, "%.6g", c.limit);
  std::string what;
  if (c.statistic == Statistic::probability) {
    what = std::string("P(") + event_name(c.event) + ")";
  } else {
    what = c.metric + " " + statistic_name(c.statistic);
    if (c.statistic == Statistic::percentile) {
      char level[24];
      std::snprintf(level, sizeof level, " %g", c.level);
      what += level;
    }
  }
  what += c.requirement == Requirement::at_most ? " <= " : " >= ";
  what += limit;
  if (!c.of.empty()) what += " x " + c.of;
  return what;
}

}  // namespace seacable::envelope

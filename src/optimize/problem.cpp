// SPDX-License-Identifier: MIT
// Names and short texts of objectives and constraints.
#include "seacable/optimize/problem.hpp"

namespace seacable::optimize {

const char* aggregate_name(Aggregate a) noexcept {
  return a == Aggregate::weighted ? "weighted" : "worst";
}

namespace {

std::string figure(const envelope::Criterion& c) {
  if (c.statistic == envelope::Statistic::probability)
    return std::string("P(") + envelope::event_name(c.event) + ")";
  std::string what = c.metric + " " + envelope::statistic_name(c.statistic);
  if (c.statistic == envelope::Statistic::percentile) what += " " + std::to_string(c.level);
  return what;
}

}  // namespace

std::string describe(const Objective& o) {
  return std::string(o.goal == Goal::minimise ? "minimise " : "maximise ") + figure(o.criterion) + " (" +
         aggregate_name(o.over) + " over sea states)";
}

std::string describe(const Constraint& c) {
  if (!c.sum.empty()) {
    std::string what = "sum(";
    for (std::size_t i = 0; i < c.sum.size(); ++i)
      what += (i ? ", " : "") + c.sum[i];
    envelope::Criterion shown = c.criterion;
    shown.statistic = envelope::Statistic::max;
    shown.metric = "";
    const std::string rest = envelope::describe(shown);  // " max <= limit [x of]"
    return what + ")" + rest.substr(rest.find(' ', 1));
  }
  std::string text = envelope::describe(c.criterion);
  if (c.bound == Bound::confident) text += " (on the confidence bound)";
  return text + " (" + aggregate_name(c.over) + " over sea states)";
}

}  // namespace seacable::optimize

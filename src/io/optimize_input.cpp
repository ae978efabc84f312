// SPDX-License-Identifier: MIT
// [optimize] as read into the problem the optimiser runs, every fault reported with its key.
#include <algorithm>
#include <cmath>

#include "model_override.hpp"
#include "optimize_schema.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/model/spelling.hpp"
#include "seacable/optimize/optimizer.hpp"

namespace seacable::io::detail {
namespace {

envelope::Criterion criterion(const std::string& key, const std::string& metric,
                              envelope::Statistic statistic, std::optional<double> level,
                              envelope::Event event, const Error& error) {
  envelope::Criterion c;
  c.metric = metric, c.statistic = statistic, c.level = level.value_or(NAN), c.event = event;
  if (statistic != envelope::Statistic::probability) {
    const auto names = study_metric_names();
    if (metric.empty()) {
      error(key + ".metric", "",
            "expected a run metric for statistic " + std::string(envelope::statistic_name(statistic)));
    } else if (std::find(names.begin(), names.end(), metric) == names.end()) {
      std::string message = "unknown metric";
      if (const auto guess = model::nearest(metric, names)) message += "; did you mean \"" + *guess + "\"?";
      error(key + ".metric", "\"" + metric + "\"", message);
    }
  }
  if (statistic == envelope::Statistic::percentile && !level)
    error(key + ".level", "", "expected a level in [0, 100] for statistic percentile");
  return c;
}

/// A key path that must lead to a number of the model.
void check_number(const toml::table& root, const std::string& key, const std::string& path,
                  const Error& error) {
  if (const auto problem = check_key_path(root, path)) return error(key, "\"" + path + "\"", *problem);
  std::string why;
  if (const auto x = number_at(root, path, why); !x || !std::isfinite(*x))
    error(key, "\"" + path + "\"", x ? "not a finite number" : why);
}

}  // namespace

optimize::Problem make_optimize(const OptimizeTable& in, const toml::table& root, const Error& error,
                                const std::function<std::size_t(const std::string&)>& line) {
  optimize::Problem p;
  p.algorithm = in.algorithm, p.local_algorithm = in.local_algorithm, p.starts = in.starts;
  p.stopping = {in.max_evaluations, in.xtol_rel, in.ftol_rel, in.max_time};
  p.validation_realisations = in.validation_realisations;
  for (std::size_t i = 0; i < in.variables.size(); ++i) {
    const auto& v = in.variables[i];
    const std::string key = index_key("optimize.variables", i);
    optimize::Variable out;
    out.path = v.path, out.line = line(key + ".path");
    if (v.bounds.size() != 2 || !(v.bounds[0] < v.bounds[1])) {
      error(key + ".bounds", "", "expected [lowest, highest] with lowest < highest");
    } else {
      out.low = v.bounds[0], out.high = v.bounds[1];
      if (v.start && !(*v.start >= out.low && *v.start <= out.high))
        error(key + ".start", number_text(*v.start), "expected a value within bounds");
    }
    out.start = v.start.value_or(NAN), out.scale = v.scale.value_or(NAN);
    check_number(root, key + ".path", v.path, error);
    for (std::size_t j = 0; j < i; ++j)
      if (in.variables[j].path == v.path) error(key + ".path", "\"" + v.path + "\"", "a variable already");
    p.variables.push_back(out);
  }
  const auto& o = in.objective;
  p.objective.criterion = criterion("optimize.objective", o.metric, o.statistic, o.level, o.event, error);
  p.objective.over = o.over, p.objective.goal = o.goal;
  for (std::size_t i = 0; i < in.constraints.size(); ++i) {
    const auto& c = in.constraints[i];
    const std::string key = index_key("optimize.constraints", i);
    optimize::Constraint out;
    if (c.sum.empty()) {
      out.criterion = criterion(key, c.metric, c.statistic, c.level, c.event, error);
    } else {
      if (!c.metric.empty())
        error(key + ".metric", "\"" + c.metric + "\"", "expected a metric or a sum, not both");
      for (std::size_t k = 0; k < c.sum.size(); ++k)
        check_number(root, index_key(key + ".sum", k), c.sum[k], error);
    }
    if (!c.limit) error(key + ".limit", "", "missing required key: expected a number");
    out.criterion.requirement = c.requirement, out.criterion.limit = c.limit.value_or(NAN);
    out.criterion.of = c.of, out.criterion.line = line(key + ".limit");
    if (!c.of.empty()) check_number(root, key + ".of", c.of, error);
    out.over = c.over, out.bound = c.bound, out.sum = c.sum;
    p.constraints.push_back(out);
  }
  p.cases = make_cases(in, p.variables, root, error);
  if (const auto why = optimize::check_algorithm(p); !why.empty())
    error("optimize.algorithm", "\"" + p.algorithm + "\"", why);
  return p;
}

}  // namespace seacable::io::detail

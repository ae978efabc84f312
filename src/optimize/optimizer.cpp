// SPDX-License-Identifier: MIT
// Rounds: every start waiting on a point has it evaluated in one batch through study::submit; then the
// starts are stepped to their next points. After the last round, the starting and best designs of every
// start are evaluated again on fresh realisations.
#include "seacable/optimize/optimizer.hpp"

#include <nlopt.h>

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <set>

#include "nlopt_setup.hpp"
#include "score.hpp"
#include "stepped_starts.hpp"

namespace seacable::optimize {

std::vector<std::vector<double>> start_points(const Problem& p) {
  const std::size_t n = p.variables.size();
  std::vector<std::vector<double>> out;
  std::vector<double> x0(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = p.variables[i];
    x0[i] = std::isfinite(v.start) ? v.start : 0.5 * (v.low + v.high);
  }
  out.push_back(x0);
  if (p.starts <= 1 || n == 0) return out;
  boost::random::sobol engine(n);
  // The Sobol sequence's point 0 is the corner u = 0: skip it, the bounds are a poor start.
  engine.discard(n);
  for (std::int64_t k = 1; k < p.starts; ++k) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = (static_cast<double>(engine()) + 0.5) * 0x1.0p-64;
      x[i] = p.variables[i].low + u * (p.variables[i].high - p.variables[i].low);
    }
    out.push_back(std::move(x));
  }
  return out;
}

std::string check_algorithm(const Problem& p) {
  static const std::set<std::string> constrained{"LN_COBYLA",      "GN_ISRES",        "AUGLAG",
                                                 "AUGLAG_EQ",      "LN_AUGLAG",       "LN_AUGLAG_EQ",
                                                 "GN_ORIG_DIRECT", "GN_ORIG_DIRECT_L"};
  static const std::set<std::string> with_local{"AUGLAG",     "AUGLAG_EQ", "G_MLSL",
                                                "G_MLSL_LDS", "GN_MLSL",   "GN_MLSL_LDS"};
  const auto known = [](const std::string& name) {
    return static_cast<int>(nlopt_algorithm_from_string(name.c_str())) >= 0;
  };
  if (!known(p.algorithm)) return "unknown NLopt algorithm (e.g. LN_COBYLA, LN_BOBYQA, GN_DIRECT_L)";
  if (p.algorithm[1] == 'D' || p.algorithm.rfind("GD_", 0) == 0 || p.algorithm.rfind("LD_", 0) == 0)
    return "a gradient-based algorithm: the objective has no gradient; use an LN_ or GN_ one";
  const bool needs_local = with_local.contains(p.algorithm);
  if (needs_local && p.local_algorithm.empty())
    return p.algorithm + " needs a local_algorithm (e.g. LN_BOBYQA, or LN_COBYLA)";
  if (!needs_local && !p.local_algorithm.empty())
    return p.algorithm + " takes no local_algorithm (only AUGLAG and MLSL do)";
  if (!p.local_algorithm.empty()) {
    if (!known(p.local_algorithm)) return "unknown NLopt local_algorithm";
    if (p.local_algorithm.rfind("LN_", 0) != 0 && p.local_algorithm.rfind("GN_", 0) != 0)
      return "local_algorithm must be derivative-free (LN_ or GN_)";
  }
  if (!p.constraints.empty() && !constrained.contains(p.algorithm))
    return p.algorithm +
           " takes no constraints: use LN_COBYLA or GN_ISRES, or AUGLAG with it as local_algorithm";
  return {};
}

namespace {

class Optimisation {
 public:
  Optimisation(const study::MpiSession& mpi, const Settings& s, const PointRun& run,
               const study::ExecutorOptions& options, const RowsReport& rows_report)
      : mpi_(mpi), s_(s), run_(run), options_(options), rows_report_(rows_report) {}

  Result run(const RoundReport& report) {
    const auto x0 = start_points(s_.problem);
    // Each design's problem in the variables it optimises (a case without some buoy has fewer).
    designs_.clear();
    for (std::int64_t d = 0; d < s_.designs; ++d) {
      DesignProblem dp;
      dp.problem = s_.problem;
      dp.problem.variables.clear();
      const auto* active = static_cast<std::size_t>(d) < s_.active_variables.size()
                               ? &s_.active_variables[static_cast<std::size_t>(d)]
                               : nullptr;
      for (std::size_t i = 0; i < s_.problem.variables.size(); ++i)
        if (active == nullptr || active->empty() || (*active)[i]) {
          dp.problem.variables.push_back(s_.problem.variables[i]);
          dp.variables.push_back(i);
        }
      designs_.push_back(std::move(dp));
    }
    std::vector<detail::Optimise> tasks;
    for (std::int64_t d = 0; d < s_.designs; ++d)
      for (std::size_t k = 0; k < x0.size(); ++k) {
        const auto& dp = designs_[static_cast<std::size_t>(d)];
        StartResult sr;
        sr.design = d, sr.start = static_cast<std::int64_t>(k), sr.x0 = dp.full(x0.front(), dp.pick(x0[k]));
        result_.starts.push_back(sr);
        const auto seed = static_cast<unsigned long>(s_.seed) * 1000003UL + result_.starts.size();
        tasks.push_back([&dp, x = dp.pick(x0[k]), base = x0.front(), seed](const detail::Ask& ask) {
          const detail::Ask ask_full = [&](const std::vector<double>& y) { return ask(dp.full(base, y)); };
          if (dp.variables.empty()) {  // nothing to vary: the case is evaluated once, as a yardstick
            (void)ask_full(x);
            return std::string("NO_VARIABLES");
          }
          return detail::optimise_from(dp.problem, x, seed, ask_full);
        });
      }
    {
      detail::SteppedStarts starts(std::move(tasks));
      for (;;) {
        const auto waiting = starts.step();
        if (waiting.empty()) break;
        std::vector<Evaluation> batch;
        for (const auto k : waiting) {
          Evaluation e;
          e.start = static_cast<std::int64_t>(k), e.design = result_.starts[k].design;
          e.x = starts.point(k);
          e.index = static_cast<std::int64_t>(result_.history.size() + batch.size());
          batch.push_back(std::move(e));
        }
        ++result_.rounds;
        if (!evaluate(batch, 0, s_.realisations)) {
          result_.stopped = true;
          for (const auto k : waiting)
            starts.answer(k, detail::Answer{0.0, {}, true});
          continue;  // the starts are stepped once more, to their ends
        }
        for (std::size_t i = 0; i < batch.size(); ++i) {
          auto& e = batch[i];
          e.round = result_.rounds;
          starts.answer(waiting[i], answer(e));
          auto& sr = result_.starts[waiting[i]];
          if (sr.first < 0) sr.first = e.index;
          if (sr.best < 0 || detail::better(s_, e, result_.history[static_cast<std::size_t>(sr.best)]))
            sr.best = e.index;
          ++sr.evaluations;
          result_.history.push_back(std::move(e));
        }
        if (report) report(result_, result_.rounds, static_cast<std::int64_t>(waiting.size()));
      }
      for (std::size_t k = 0; k < result_.starts.size(); ++k)
        result_.starts[k].outcome = starts.outcome(k);
    }
    result_.design_best.assign(static_cast<std::size_t>(s_.designs), -1);
    for (const auto& sr : result_.starts) {
      auto& b = result_.design_best[static_cast<std::size_t>(sr.design)];
      if (sr.best >= 0 && (b < 0 || detail::better(s_, result_.history[static_cast<std::size_t>(sr.best)],
                                                   result_.history[static_cast<std::size_t>(b)])))
        b = sr.best;
    }
    for (const auto& sr : result_.starts)
      if (sr.best >= 0 &&
          (result_.best < 0 || detail::better(s_, result_.history[static_cast<std::size_t>(sr.best)],
                                              result_.history[static_cast<std::size_t>(result_.best)])))
        result_.best = sr.best;
    if (!result_.stopped) validate();
    return std::move(result_);
  }

 private:
  /// Runs the batch's designs on realisations [first, first + count) of every sea state; false when a
  /// stop cut it short.
  bool evaluate(std::vector<Evaluation>& batch, std::int64_t first, std::int64_t count) {
    const auto states = static_cast<std::int64_t>(s_.sea_state_weights.size());
    std::vector<study::RunSpec> specs;
    std::vector<Point> points;
    const std::int64_t case0 = batch.empty() ? 0 : batch.front().index;
    for (const auto& e : batch) {
      points.push_back({e.design, e.x});
      for (std::int64_t st = 0; st < states; ++st)
        for (std::int64_t r = 0; r < count; ++r) {
          study::RunSpec spec;
          spec.run_id = result_.runs++;
          spec.case_id = e.index, spec.design = e.design, spec.sea_state = st, spec.realisation = first + r;
          specs.push_back(spec);
        }
    }
    const study::RunFunction wrapped = [&](const study::RunSpec& spec, const std::atomic<bool>& cancel) {
      return run_(points[static_cast<std::size_t>(spec.case_id - case0)], spec, cancel);
    };
    const auto rows = study::submit(mpi_, specs, wrapped, options_);
    if (rows_report_) rows_report_(rows);
    if (std::any_of(rows.begin(), rows.end(), [](const study::RunRow& r) {
          return r.status == static_cast<std::int32_t>(study::RunState::pending);
        }))
      return false;
    const auto per = static_cast<std::size_t>(states * count);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      batch[i].runs.assign(rows.begin() + static_cast<std::ptrdiff_t>(i * per),
                           rows.begin() + static_cast<std::ptrdiff_t>((i + 1) * per));
      detail::score(s_, batch[i]);
    }
    return true;
  }

  /// What NLopt sees: the objective to minimise and the constraints relative to their limits.
  detail::Answer answer(const Evaluation& e) const {
    detail::Answer a;
    const bool maximise = s_.problem.objective.goal == Goal::maximise;
    a.objective = e.failed ? HUGE_VAL : maximise ? -e.objective : e.objective;
    for (std::size_t k = 0; k < e.violation.size(); ++k) {
      const double limit = s_.constraint_limits[k].at(static_cast<std::size_t>(e.design));
      a.constraints.push_back(e.failed ? HUGE_VAL : e.violation[k] / (limit != 0 ? std::abs(limit) : 1.0));
    }
    return a;
  }

  /// The starting and best designs of every start on realisations the optimiser never saw, numbered
  /// after the fitted ones: independent seas from the same counter-based streams.
  void validate() {
    const std::int64_t count =
        s_.problem.validation_realisations > 0 ? s_.problem.validation_realisations : s_.realisations;
    std::vector<Evaluation> batch;
    for (auto& sr : result_.starts) {
      if (sr.first < 0) continue;
      for (const auto which : {sr.first, sr.best}) {
        Evaluation e;
        const auto& h = result_.history[static_cast<std::size_t>(which)];
        e.start = h.start, e.design = h.design, e.x = h.x, e.validation = true;
        e.index = static_cast<std::int64_t>(result_.history.size() + batch.size());
        (which == sr.first ? sr.validation_first : sr.validation_best) =
            static_cast<std::int64_t>(batch.size());
        batch.push_back(std::move(e));
      }
    }
    if (batch.empty()) return;
    ++result_.rounds;
    if (!evaluate(batch, s_.realisations, count)) {
      result_.stopped = true;
      return;
    }
    for (auto& e : batch)
      e.round = result_.rounds;
    result_.validation = std::move(batch);
  }

  /// A design's problem in the variables it optimises, and where they sit in the full vector.
  struct DesignProblem {
    Problem problem;
    std::vector<std::size_t> variables;
    [[nodiscard]] std::vector<double> pick(const std::vector<double>& x) const {
      std::vector<double> y;
      for (const auto i : variables)
        y.push_back(x[i]);
      return y;
    }
    /// The full vector: `base` (the variables' start values) with the optimised ones from `y`.
    [[nodiscard]] std::vector<double> full(std::vector<double> base, const std::vector<double>& y) const {
      for (std::size_t j = 0; j < variables.size(); ++j)
        base[variables[j]] = y[j];
      return base;
    }
  };

  const study::MpiSession& mpi_;
  const Settings& s_;
  const PointRun& run_;
  const study::ExecutorOptions& options_;
  const RowsReport& rows_report_;
  std::vector<DesignProblem> designs_;
  Result result_;
};

}  // namespace

Result run(const study::MpiSession& mpi, const Settings& settings, const PointRun& point_run,
           const study::ExecutorOptions& options, const RoundReport& report, const RowsReport& rows_report) {
  Optimisation o(mpi, settings, point_run, options, rows_report);
  return o.run(report);
}

}  // namespace seacable::optimize

// SPDX-License-Identifier: MIT
// Bisection of Hs in every cell at once, one batch per round, realisations added where a criterion is
// undecided.
#include "seacable/envelope/search.hpp"

#include <algorithm>
#include <cmath>

namespace seacable::envelope {
namespace {

/// SplitMix64's finaliser: independent bootstrap seeds from (seed, cell, level, criterion).
std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 30, h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27, h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

struct Cell {
  std::int64_t design = 0, heading_index = 0, tp_index = 0;
  std::int64_t lo = -1, hi = 0;     ///< bisection: last level known to pass, first known not to (level count)
  std::vector<std::int64_t> level;  ///< per Hs level: its evaluated sea state, or -1
  std::vector<std::int64_t> open;   ///< sea states still being evaluated
  std::vector<std::int64_t> target;  ///< realisations wanted, per open sea state
  bool started = false;
};

/// How far a criterion's estimate is on the wrong side of its limit, relative to the limit.
double excess(const CriterionRule& rule, const CriterionOutcome& o) {
  const double scale = o.limit != 0 ? std::abs(o.limit) : 1.0;
  const double d =
      rule.criterion.requirement == Requirement::at_most ? o.estimate - o.limit : o.limit - o.estimate;
  return std::isfinite(d) ? d / scale : -HUGE_VAL;
}

class Search {
 public:
  Search(const SearchSettings& s) : s_(s), levels_(hs_levels(s.envelope)) {
    const auto& e = s.envelope;
    const auto tps = static_cast<std::int64_t>(e.tp.size()),
               headings = static_cast<std::int64_t>(e.headings.size());
    for (std::int64_t d = 0; d < s.designs; ++d)
      for (std::int64_t h = 0; h < headings; ++h)
        for (std::int64_t t = 0; t < tps; ++t) {
          Cell c;
          c.design = d, c.heading_index = h, c.tp_index = t;
          c.hi = static_cast<std::int64_t>(levels_.size());
          c.level.assign(levels_.size(), -1);
          cells_.push_back(std::move(c));
        }
  }

  SearchResult run(const study::MpiSession& mpi, const SeaStateRun& run,
                   const study::ExecutorOptions& options, const RoundReport& report,
                   const RowsReport& rows_report) {
    for (;;) {
      std::int64_t open_cells = 0;
      for (std::size_t c = 0; c < cells_.size(); ++c)
        open_cells += advance(static_cast<std::int64_t>(c)) ? 1 : 0;
      if (open_cells == 0) break;
      std::vector<study::RunSpec> specs;
      for (auto& cell : cells_)
        for (std::size_t k = 0; k < cell.open.size(); ++k) {
          const auto& st = result_.sea_states[static_cast<std::size_t>(cell.open[k])];
          for (auto r = static_cast<std::int64_t>(st.runs.size()); r < cell.target[k]; ++r) {
            study::RunSpec spec;
            spec.run_id = result_.runs++;
            spec.case_id = cell.open[k];
            spec.design = cell.design;
            spec.sea_state =
                cell.heading_index * static_cast<std::int64_t>(s_.envelope.tp.size()) + cell.tp_index;
            spec.realisation = r;
            specs.push_back(spec);
          }
        }
      ++result_.rounds;
      // The sea states are not touched while the batch runs, so workers may read them.
      const auto& states = result_.sea_states;
      const study::RunFunction wrapped = [&](const study::RunSpec& spec, const std::atomic<bool>& cancel) {
        return run(states[static_cast<std::size_t>(spec.case_id)].query, spec, cancel);
      };
      const auto rows = study::submit(mpi, specs, wrapped, options);
      if (rows_report) rows_report(rows);
      if (std::any_of(rows.begin(), rows.end(), [](const study::RunRow& r) {
            return r.status == static_cast<std::int32_t>(study::RunState::pending);
          })) {
        result_.stopped = true;
        break;
      }
      for (std::size_t i = 0; i < rows.size(); ++i) {
        auto& st = result_.sea_states[static_cast<std::size_t>(specs[i].case_id)];
        st.runs.push_back(rows[i]);  // specs of a sea state are consecutive and in realisation order
        st.last_round = result_.rounds;
      }
      for (auto& cell : cells_)
        judge_open(cell);
      if (report) report(result_.rounds, static_cast<std::int64_t>(specs.size()), open_cells);
    }
    finish();
    return std::move(result_);
  }

 private:
  /// Opens the cell's next sea state if it has none open; false once the cell is finished.
  bool advance(std::int64_t c) {
    Cell& cell = cells_[static_cast<std::size_t>(c)];
    if (!cell.open.empty()) return true;
    const auto n = static_cast<std::int64_t>(levels_.size());
    if (s_.full_grid) {
      if (cell.started) return false;
      for (std::int64_t k = 0; k < n; ++k)
        open(cell, c, k);
    } else {
      if (cell.hi - cell.lo <= 1) return false;
      open(cell, c, cell.lo + (cell.hi - cell.lo) / 2);
    }
    cell.started = true;
    return true;
  }

  void open(Cell& cell, std::int64_t c, std::int64_t k) {
    EvaluatedSeaState st;
    st.query.design = cell.design, st.query.heading_index = cell.heading_index,
    st.query.tp_index = cell.tp_index;
    st.query.hs_index = k;
    st.query.hs = levels_[static_cast<std::size_t>(k)];
    st.query.tp = s_.envelope.tp[static_cast<std::size_t>(cell.tp_index)];
    st.query.heading = s_.envelope.headings[static_cast<std::size_t>(cell.heading_index)];
    st.cell = c;
    st.first_round = result_.rounds + 1;
    const auto index = static_cast<std::int64_t>(result_.sea_states.size());
    result_.sea_states.push_back(std::move(st));
    cell.level[static_cast<std::size_t>(k)] = index;
    cell.open.push_back(index);
    cell.target.push_back(s_.envelope.realisations_first);
  }

  void judge(EvaluatedSeaState& st) {
    st.realisations = static_cast<std::int64_t>(st.runs.size());
    st.runs_ok = st.runs_failed = 0;
    for (const auto& r : st.runs) {
      st.runs_ok += r.status == static_cast<std::int32_t>(study::RunState::ok);
      st.runs_failed += r.status == static_cast<std::int32_t>(study::RunState::failed);
    }
    st.criteria.clear();
    bool fail = false, undecided = st.runs_ok == 0;
    // Rows of the frequency domain are the same expectation at every realisation: judged on that value.
    bool exact = st.runs_ok > 0;
    for (const auto& r : st.runs)
      if (r.status == static_cast<std::int32_t>(study::RunState::ok))
        exact = exact && r.analysis == static_cast<std::int32_t>(study::RunAnalysis::frequency);
    std::vector<double> values;
    for (std::size_t k = 0; k < s_.rules.size(); ++k) {
      const auto& rule = s_.rules[k];
      values.clear();
      for (const auto& r : st.runs)
        if (r.status == static_cast<std::int32_t>(study::RunState::ok)) values.push_back(rule.value(r));
      const std::uint64_t seed =
          mix(mix(mix(static_cast<std::uint64_t>(s_.seed), static_cast<std::uint64_t>(st.cell)),
                  static_cast<std::uint64_t>(st.query.hs_index)),
              k);
      const double limit = rule.limits.at(static_cast<std::size_t>(st.query.design));
      const auto o =
          exact ? envelope::judge_value(rule.criterion, limit, values.front())
                : envelope::judge(rule.criterion, limit, values, s_.confidence, s_.bootstrap_resamples, seed);
      fail = fail || o.decision == Decision::fail;
      undecided = undecided || o.decision == Decision::undecided;
      st.criteria.push_back(o);
    }
    st.decision = fail ? Decision::fail : undecided ? Decision::undecided : Decision::pass;
  }

  void judge_open(Cell& cell) {
    std::vector<std::int64_t> open, target;
    for (std::size_t k = 0; k < cell.open.size(); ++k) {
      auto& st = result_.sea_states[static_cast<std::size_t>(cell.open[k])];
      judge(st);
      if (st.decision == Decision::undecided && cell.target[k] < s_.envelope.realisations_max) {
        open.push_back(cell.open[k]);
        target.push_back(std::min(s_.envelope.realisations_max, 2 * cell.target[k]));
        continue;
      }
      // Undecided at the maximum counts as not passing: a limit is only claimed where it is shown.
      if (st.decision == Decision::pass)
        cell.lo = std::max(cell.lo, st.query.hs_index);
      else
        cell.hi = std::min(cell.hi, st.query.hs_index);
    }
    cell.open = std::move(open);
    cell.target = std::move(target);
  }

  void finish() {
    for (const auto& cell : cells_) {
      CellLimit out;
      out.design = cell.design, out.heading_index = cell.heading_index, out.tp_index = cell.tp_index;
      std::vector<const EvaluatedSeaState*> seen;
      for (const auto index : cell.level)
        if (index >= 0) seen.push_back(&result_.sea_states[static_cast<std::size_t>(index)]);
      out.evaluations = static_cast<std::int64_t>(seen.size());
      for (const auto* st : seen)
        out.runs += static_cast<std::int64_t>(st->runs.size());
      // The limit: the levels below the first that does not pass (the search's bracket, or the grid's
      // first failure from below).
      std::int64_t first_fail = static_cast<std::int64_t>(levels_.size());
      for (const auto* st : seen)
        if (st->decision != Decision::pass && st->runs.size() > 0)
          first_fail = std::min(first_fail, st->query.hs_index);
      if (!s_.full_grid) first_fail = std::min(first_fail, cell.hi);
      const std::int64_t last_pass = s_.full_grid ? first_fail - 1 : cell.lo;
      if (last_pass >= 0 && last_pass < first_fail)
        out.last_pass = levels_[static_cast<std::size_t>(last_pass)];
      if (first_fail < static_cast<std::int64_t>(levels_.size())) {
        out.first_fail = levels_[static_cast<std::size_t>(first_fail)];
        const auto& st =
            result_.sea_states[static_cast<std::size_t>(cell.level[static_cast<std::size_t>(first_fail)])];
        out.undecided = st.decision == Decision::undecided;
        const Decision wanted = out.undecided ? Decision::undecided : Decision::fail;
        double worst = -HUGE_VAL;
        for (std::size_t k = 0; k < st.criteria.size(); ++k)
          if (st.criteria[k].decision == wanted &&
              (out.governing < 0 || excess(s_.rules[k], st.criteria[k]) > worst)) {
            out.governing = static_cast<int>(k);
            worst = excess(s_.rules[k], st.criteria[k]);
          }
      }
      out.non_monotone = non_monotone(seen);
      result_.cells.push_back(out);
    }
  }

  /// A failure below a pass, or a statistic whose interval at a higher Hs lies wholly on the safe side
  /// of its interval at a lower Hs: the criteria are then not monotone in Hs, and the bracket may mislead.
  /// Bisection sees only the levels it evaluates; the full grid sees every one.
  bool non_monotone(const std::vector<const EvaluatedSeaState*>& seen) const {
    for (std::size_t i = 0; i < seen.size(); ++i)
      for (std::size_t j = i + 1; j < seen.size(); ++j) {
        const auto& a = *seen[i];  // lower Hs (levels are in order)
        const auto& b = *seen[j];
        if (a.decision == Decision::fail && b.decision == Decision::pass) return true;
        for (std::size_t k = 0; k < s_.rules.size() && k < a.criteria.size() && k < b.criteria.size(); ++k) {
          const bool at_most = s_.rules[k].criterion.requirement == Requirement::at_most;
          const auto& x = a.criteria[k];
          const auto& y = b.criteria[k];
          // Only statistics with an interval: a maximum or a percentile of a few runs wobbles by a little
          // between levels even with the same seas, and without an interval a wobble cannot be told apart.
          if (!(x.low < x.high) || !(y.low < y.high)) continue;
          if (at_most ? y.high < x.low : y.low > x.high) return true;
        }
      }
    return false;
  }

  const SearchSettings& s_;
  std::vector<double> levels_;
  std::vector<Cell> cells_;
  SearchResult result_;
};

}  // namespace

SearchResult search(const study::MpiSession& mpi, const SearchSettings& settings, const SeaStateRun& run,
                    const study::ExecutorOptions& options, const RoundReport& report,
                    const RowsReport& rows_report) {
  Search s(settings);
  return s.run(mpi, run, options, report, rows_report);
}

}  // namespace seacable::envelope

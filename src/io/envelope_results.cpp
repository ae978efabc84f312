// SPDX-License-Identifier: MIT
// The /envelope group: written once the search is done, read back for the table.
#include "seacable/io/envelope_results.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seacable/envelope/weather_windows.hpp"
#include "seacable/envelope/workability.hpp"
#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/study_results.hpp"

namespace seacable::io {
namespace {

struct SeaStateRow {
  std::int64_t sea_state, cell, design, heading_index, tp_index, hs_index;
  double hs, tp, heading;
  std::int64_t realisations, runs_ok, runs_failed, first_round, last_round;
  std::int32_t decision;  ///< 1 pass, 2 fail, 3 undecided (at max_realisations)
};

struct CriterionRow {
  std::int64_t sea_state, criterion;
  double estimate, low, high, limit;
  std::int32_t decision;
};

struct WindowRow {
  std::int64_t design, month, starts, censored;
  double share_with_window, mean_wait, p90_wait;
};

hdf5::CompoundType<WindowRow> window_type() {
  using R = WindowRow;
  return hdf5::CompoundType<R>{}
      .add("design", &R::design)
      .add("month", &R::month)
      .add("starts", &R::starts)
      .add("censored", &R::censored)
      .add("share_with_window", &R::share_with_window, "1")
      .add("mean_wait", &R::mean_wait, "s")
      .add("p90_wait", &R::p90_wait, "s");
}

struct LimitRow {
  std::int64_t cell, design, heading_index, tp_index;
  double tp, heading, limit_hs, last_pass, first_fail;
  std::int32_t governing, undecided, non_monotone;
  std::int64_t evaluations, runs;
};

hdf5::CompoundType<SeaStateRow> sea_state_type() {
  using R = SeaStateRow;
  return hdf5::CompoundType<R>{}
      .add("sea_state", &R::sea_state)
      .add("cell", &R::cell)
      .add("design", &R::design)
      .add("heading_index", &R::heading_index)
      .add("tp_index", &R::tp_index)
      .add("hs_index", &R::hs_index)
      .add("hs", &R::hs, "m")
      .add("tp", &R::tp, "s")
      .add("heading", &R::heading, "rad")
      .add("realisations", &R::realisations)
      .add("runs_ok", &R::runs_ok)
      .add("runs_failed", &R::runs_failed)
      .add("first_round", &R::first_round)
      .add("last_round", &R::last_round)
      .add("decision", &R::decision);
}

hdf5::CompoundType<CriterionRow> criterion_type() {
  using R = CriterionRow;
  return hdf5::CompoundType<R>{}
      .add("sea_state", &R::sea_state)
      .add("criterion", &R::criterion)
      .add("estimate", &R::estimate)
      .add("low", &R::low)
      .add("high", &R::high)
      .add("limit", &R::limit)
      .add("decision", &R::decision);
}

hdf5::CompoundType<LimitRow> limit_type() {
  using R = LimitRow;
  return hdf5::CompoundType<R>{}
      .add("cell", &R::cell)
      .add("design", &R::design)
      .add("heading_index", &R::heading_index)
      .add("tp_index", &R::tp_index)
      .add("tp", &R::tp, "s")
      .add("heading", &R::heading, "rad")
      .add("limit_hs", &R::limit_hs, "m")
      .add("last_pass", &R::last_pass, "m")
      .add("first_fail", &R::first_fail, "m")
      .add("governing", &R::governing)
      .add("undecided", &R::undecided)
      .add("non_monotone", &R::non_monotone)
      .add("evaluations", &R::evaluations)
      .add("runs", &R::runs);
}

std::string number(double x, const char* spec) {
  char text[48];
  std::snprintf(text, sizeof text, spec, x);
  return text;
}

}  // namespace

void write_envelope_results(const std::filesystem::path& output, const Provenance& provenance,
                            const StudyInput& input, const study::Plan& plan,
                            const envelope::SearchSettings& settings, const envelope::SearchResult& result) {
  ResultsFile file(output, provenance);
  auto group = file.root().create_group("envelope");
  const auto& e = settings.envelope;
  group.set_attribute("name", input.study.name);
  group.set_attribute("seed", settings.seed);
  group.set_attribute("confidence", settings.confidence);
  group.set_attribute("bootstrap_resamples", static_cast<std::int64_t>(settings.bootstrap_resamples));
  group.set_attribute("designs", settings.designs);
  group.set_attribute("tp", std::span<const double>(e.tp));
  group.set_attribute("headings", std::span<const double>(e.headings));
  const auto levels = envelope::hs_levels(e);
  group.set_attribute("hs_levels", std::span<const double>(levels));
  group.set_attribute("hs_min", e.hs_min);
  group.set_attribute("hs_max", e.hs_max);
  group.set_attribute("hs_step", e.hs_step);
  group.set_attribute("realisations", e.realisations_first);
  group.set_attribute("max_realisations", e.realisations_max);
  std::vector<std::string> criteria, paths;
  for (const auto& c : e.criteria)
    criteria.push_back(envelope::describe(c));
  group.set_attribute("criteria", std::span<const std::string>(criteria));
  for (const auto& f : input.study.factors)
    paths.push_back(f.path);
  if (!paths.empty())
    group.set_attribute("factors", std::span<const std::string>(paths));  // none: no attribute
  group.set_attribute("rounds", result.rounds);
  group.set_attribute("runs", result.runs);
  group.set_attribute("complete", std::int64_t{result.stopped ? 0 : 1});

  const auto designs = static_cast<std::size_t>(plan.designs());
  const std::size_t factors = input.study.factors.size();
  std::vector<double> values(designs * factors);
  for (std::size_t d = 0; d < designs; ++d)
    for (std::size_t k = 0; k < factors; ++k) {
      const auto& v = plan.design_point(static_cast<std::int64_t>(d))[k];
      values[d * factors + k] = std::holds_alternative<double>(v) ? std::get<double>(v) : NAN;
    }
  group.write_dataset("design_values", values, {designs, factors});

  std::vector<SeaStateRow> seas;
  std::vector<CriterionRow> outcomes;
  std::vector<study::RunRow> runs;
  for (std::size_t i = 0; i < result.sea_states.size(); ++i) {
    const auto& st = result.sea_states[i];
    const auto& q = st.query;
    seas.push_back({static_cast<std::int64_t>(i), st.cell, q.design, q.heading_index, q.tp_index, q.hs_index,
                    q.hs, q.tp, q.heading, st.realisations, st.runs_ok, st.runs_failed, st.first_round,
                    st.last_round, static_cast<std::int32_t>(st.decision)});
    for (std::size_t k = 0; k < st.criteria.size(); ++k) {
      const auto& o = st.criteria[k];
      outcomes.push_back({static_cast<std::int64_t>(i), static_cast<std::int64_t>(k), o.estimate, o.low,
                          o.high, o.limit, static_cast<std::int32_t>(o.decision)});
    }
    runs.insert(runs.end(), st.runs.begin(), st.runs.end());
  }
  group.write_table("sea_states", sea_state_type(), std::span<const SeaStateRow>(seas));
  group.write_table("criteria", criterion_type(), std::span<const CriterionRow>(outcomes));
  group.write_table("runs", run_row_type(), std::span<const study::RunRow>(runs));
  std::vector<LimitRow> limits;
  for (std::size_t c = 0; c < result.cells.size(); ++c) {
    const auto& l = result.cells[c];
    const double tp = e.tp[static_cast<std::size_t>(l.tp_index)];
    const double heading = e.headings[static_cast<std::size_t>(l.heading_index)];
    limits.push_back({static_cast<std::int64_t>(c), l.design, l.heading_index, l.tp_index, tp, heading,
                      l.last_pass, l.last_pass, l.first_fail, l.governing, l.undecided ? 1 : 0,
                      l.non_monotone ? 1 : 0, l.evaluations, l.runs});
  }
  group.write_table("limits", limit_type(), std::span<const LimitRow>(limits));
  if (e.scatter) {
    std::vector<double> share, rows;
    for (std::int64_t d = 0; d < settings.designs; ++d)
      share.push_back(envelope::workability(e, result.cells, d, *e.scatter));
    for (const auto& r : e.scatter->rows)
      rows.insert(rows.end(), {r.hs, r.tp, r.probability});
    group.write_dataset("workability", share, {share.size(), 1});
    group.set_attribute("workability_heading", e.headings[e.scatter->heading_index]);
    group.write_dataset("scatter", rows, {e.scatter->rows.size(), 3});
  }
  if (e.hindcast) {
    const auto& h = *e.hindcast;
    std::vector<envelope::SeaRecord> series;
    for (std::size_t i = 0; i < h.time.size(); ++i)
      series.push_back({h.time[i], h.month[i], h.hs[i], h.tp[i], h.heading[i]});
    std::vector<WindowRow> windows;
    for (std::int64_t d = 0; d < settings.designs; ++d) {
      const auto stats =
          envelope::weather_windows(series, h.operation + h.contingency, [&](const envelope::SeaRecord& r) {
            return envelope::limit_for_heading(e, result.cells, d, r.heading, r.tp);
          });
      for (const auto& w : stats)
        windows.push_back({d, w.month, w.starts, w.censored, w.share_with_window, w.mean_wait, w.p90_wait});
    }
    (void)group.write_table("windows", window_type(), std::span<const WindowRow>(windows));
    group.set_attribute("hindcast", h.file);
    group.set_attribute("operation", h.operation);
    group.set_attribute("contingency", h.contingency);
    group.set_attribute("hindcast_records", static_cast<std::int64_t>(h.time.size()));
  }
  file.commit();
}

bool has_envelope(const std::filesystem::path& results) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  return file.contains("envelope");
}

void print_envelope_table(const std::filesystem::path& results, std::ostream& out) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  const auto g = file.open_group("envelope");
  const auto tp = g.doubles_attribute("tp");
  const auto headings = g.doubles_attribute("headings");
  const auto criteria = g.strings_attribute("criteria");
  const auto factors =
      g.has_attribute("factors") ? g.strings_attribute("factors") : std::vector<std::string>{};
  const std::int64_t designs = g.int_attribute("designs");
  const double hs_min = g.double_attribute("hs_min"), hs_max = g.double_attribute("hs_max");
  const auto limits = g.open_row_table("limits", limit_type()).read_all();
  const auto design_values = g.open_row_matrix("design_values");
  std::vector<double> workability;
  double workability_heading = NAN;
  if (g.contains("workability")) {
    const auto w = g.open_row_matrix("workability");
    workability = w.read(0, w.rows());
    workability_heading = g.double_attribute("workability_heading") * 180.0 / std::numbers::pi;
  }
  std::vector<WindowRow> windows;
  std::string hindcast;
  double operation = 0, contingency = 0;
  if (g.contains("windows")) {
    windows = g.open_row_table("windows", window_type()).read_all();
    hindcast = g.string_attribute("hindcast");
    operation = g.double_attribute("operation");
    contingency = g.double_attribute("contingency");
  }
  out << "envelope \"" << g.string_attribute("name") << "\" (" << results.string() << "): limiting Hs [m] at "
      << number(100 * g.double_attribute("confidence"), "%g") << " % confidence, Hs " << number(hs_min, "%g")
      << " to " << number(hs_max, "%g") << " m in steps of " << number(g.double_attribute("hs_step"), "%g")
      << " m; " << g.int_attribute("runs") << " runs in " << g.int_attribute("rounds") << " rounds"
      << (g.int_attribute("complete") ? "" : " (INCOMPLETE: stopped)") << "\n";
  bool any_undecided = false, any_non_monotone = false;
  for (std::int64_t d = 0; d < designs; ++d) {
    out << "\n  design " << d;
    if (!factors.empty()) {
      const auto v = design_values.read(static_cast<std::uint64_t>(d), 1);
      out << " (";
      for (std::size_t k = 0; k < factors.size(); ++k)
        out << (k ? ", " : "") << factors[k] << " = " << number(v[k], "%g");
      out << ")";
    }
    out << "\n  Tp s \\ heading deg";
    for (double h : headings)
      out << number(h * 180.0 / std::numbers::pi, "%12.0f");
    out << "\n";
    for (std::size_t t = 0; t < tp.size(); ++t) {
      out << number(tp[t], "  %17.1f");
      for (std::size_t h = 0; h < headings.size(); ++h) {
        std::string cellText = "?";
        for (const auto& l : limits)
          if (l.design == d && l.tp_index == static_cast<std::int64_t>(t) &&
              l.heading_index == static_cast<std::int64_t>(h)) {
            if (std::isnan(l.last_pass))
              cellText = "<" + number(hs_min, "%.2f");
            else if (std::isnan(l.first_fail))
              cellText = ">=" + number(l.last_pass, "%.2f");
            else
              cellText = number(l.last_pass, "%.2f");
            if (l.governing >= 0) cellText += " " + std::string(1, static_cast<char>('a' + l.governing));
            if (l.undecided) cellText += "?", any_undecided = true;
            if (l.non_monotone) cellText += "!", any_non_monotone = true;
          }
        char text[32];
        std::snprintf(text, sizeof text, "%12s", cellText.c_str());
        out << text;
      }
      out << "\n";
    }
    for (const auto& w : windows)
      if (w.design == d && w.month == 0)
        out << "  weather windows (" << hindcast << ", " << number(operation / 3600, "%g") << " h + "
            << number(contingency / 3600, "%g")
            << " h contingency): " << number(100 * w.share_with_window, "%.1f")
            << " % of start times have one; wait mean " << number(w.mean_wait / 3600, "%.1f") << " h, P90 "
            << number(w.p90_wait / 3600, "%.1f") << " h" << (w.censored ? " (some starts see none)" : "")
            << "\n";
    if (!workability.empty())
      out << "  workable at the site (scatter diagram, waves heading " << number(workability_heading, "%.0f")
          << " deg): " << number(100 * workability[static_cast<std::size_t>(d)], "%.1f")
          << " % of the time\n";
  }
  out << "\n  governing criterion (the one failing at the first failing Hs):\n";
  for (std::size_t k = 0; k < criteria.size(); ++k)
    out << "    " << static_cast<char>('a' + k) << "  " << criteria[k] << "\n";
  out << "  each limit is the last passing Hs level; /envelope/limits has it with the first failing one\n";
  if (any_undecided)
    out << "  ? the first failing Hs was still undecided at max_realisations (not shown to pass)\n";
  if (any_non_monotone)
    out << "  ! not monotone in Hs: a lower Hs failed, or a statistic clearly fell, where a higher Hs "
           "passed\n";
}

}  // namespace seacable::io

namespace seacable::io {

void write_envelope_csv(const std::filesystem::path& results, std::ostream& out) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  const auto g = file.open_group("envelope");
  const auto criteria = g.strings_attribute("criteria");
  const auto factors =
      g.has_attribute("factors") ? g.strings_attribute("factors") : std::vector<std::string>{};
  const auto limits = g.open_row_table("limits", limit_type()).read_all();
  const auto design_values = g.open_row_matrix("design_values");
  const auto csv = [](double x) { return std::isfinite(x) ? number(x, "%.10g") : std::string(); };
  out << "cell,design";
  for (const auto& f : factors)
    out << "," << f;
  out << ",tp,heading_deg,limit_hs,last_pass,first_fail,governing,undecided,non_monotone,evaluations,runs\n";
  for (const auto& l : limits) {
    out << l.cell << "," << l.design;
    if (!factors.empty())
      for (double x : design_values.read(static_cast<std::uint64_t>(l.design), 1))
        out << "," << csv(x);
    out << "," << csv(l.tp) << "," << csv(l.heading * 180.0 / std::numbers::pi) << "," << csv(l.limit_hs)
        << "," << csv(l.last_pass) << "," << csv(l.first_fail) << ","
        << (l.governing >= 0 ? "\"" + criteria.at(static_cast<std::size_t>(l.governing)) + "\""
                             : std::string())
        << "," << l.undecided << "," << l.non_monotone << "," << l.evaluations << "," << l.runs << "\n";
  }
}

}  // namespace seacable::io

// SPDX-License-Identifier: MIT
// The /envelope group, written once the search is done (read back in envelope_table.cpp).
#include "seacable/io/envelope_results.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "envelope_rows.hpp"
#include "seacable/envelope/alpha_factor.hpp"
#include "seacable/envelope/weather_windows.hpp"
#include "seacable/envelope/workability.hpp"
#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/study_results.hpp"

namespace seacable::io {

using detail::criterion_type;
using detail::CriterionRow;
using detail::limit_type;
using detail::LimitRow;
using detail::sea_state_type;
using detail::SeaStateRow;
using detail::window_type;
using detail::WindowRow;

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
    const double alpha =
        e.alpha ? envelope::alpha_factor(*e.alpha, envelope::reference_period(*e.alpha), l.last_pass) : NAN;
    limits.push_back({static_cast<std::int64_t>(c), l.design, l.heading_index, l.tp_index, tp, heading,
                      l.last_pass, l.last_pass, l.first_fail, alpha, alpha * l.last_pass, l.governing,
                      l.undecided ? 1 : 0, l.non_monotone ? 1 : 0, l.evaluations, l.runs});
  }
  group.write_table("limits", limit_type(), std::span<const LimitRow>(limits));
  if (e.alpha) {
    const auto& a = *e.alpha;
    group.set_attribute("alpha_operation", a.operation);
    group.set_attribute("alpha_contingency", a.contingency);
    group.set_attribute("alpha_reference_periods", std::span<const double>(a.reference_periods));
    group.set_attribute("alpha_hs_bands", std::span<const double>(a.hs_bands));
    std::vector<double> table;
    for (const auto& row : a.alpha)
      table.insert(table.end(), row.begin(), row.end());
    group.write_dataset("alpha_table", table, {a.alpha.size(), a.hs_bands.size()});
  }
  if (e.scatter) {
    std::vector<double> share, rows;
    for (std::int64_t d = 0; d < settings.designs; ++d)
      share.push_back(envelope::workability(e, result.cells, d, *e.scatter));
    for (const auto& r : e.scatter->rows)
      rows.insert(rows.end(), {r.hs, r.tp, r.probability});
    group.write_dataset("workability", share, {share.size(), 1});
    if (e.scatter->heading_distribution.empty()) {
      group.set_attribute("workability_heading", e.headings[e.scatter->heading_index]);
    } else {
      std::vector<double> headings;
      for (const auto& h : e.scatter->heading_distribution)
        headings.insert(headings.end(), {h.heading, h.probability});
      group.write_dataset("heading_distribution", headings, {e.scatter->heading_distribution.size(), 2});
    }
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

}  // namespace seacable::io

// SPDX-License-Identifier: MIT
// The study results file, read back for the terminal and for spreadsheets.
#include "study_summary.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/study_results.hpp"
#include "seacable/io/text_format.hpp"

namespace seacable::cli {
namespace {

/// A figure of the summary; "-" where a statistic has no value (no runs, no finite sample).
std::string shown(double x, const char* spec = "%.4g") {
  return std::isfinite(x) ? io::format_number(x, spec) : "-";
}

struct StudyView {
  io::hdf5::File file;
  io::hdf5::Group study;
  std::vector<io::CaseRow> cases;
  std::vector<std::string> factors;
  std::vector<std::string> metrics;
};

StudyView open_view(const std::filesystem::path& path) {
  auto file = io::hdf5::File::open(path, io::hdf5::File::Access::read_only);
  auto study = file.open_group("study");
  StudyView v{std::move(file), std::move(study), {}, {}, {}};
  v.cases = v.study.open_row_table("cases", io::case_row_type()).read_all();
  v.factors = v.study.strings_attribute("factors");
  const auto names = io::study_metric_names();
  const auto statistics = v.study.open_group("statistics");
  for (const auto& n : names)
    if (statistics.contains(n)) v.metrics.push_back(n);
  return v;
}

}  // namespace

bool is_study_results(const std::filesystem::path& results) {
  // By the HDF5 signature, not by opening: a file a running study holds open (and locked) is still one.
  std::ifstream in(results, std::ios::binary);
  char signature[8] = {};
  in.read(signature, sizeof signature);
  return in.gcount() == 8 && std::memcmp(signature, "\x89HDF\r\n\x1a\n", 8) == 0;
}

void print_study_summary(const std::filesystem::path& results, std::ostream& out) {
  {
    const auto file = io::hdf5::File::open(results, io::hdf5::File::Access::read_only);
    if (!file.contains("study")) {  // a single run (simulate) or a model description (info -o)
      out << results.string() << ": seacable results (" << file.string_attribute("command_line") << ")\n";
      if (file.contains("run")) {
        const auto run = file.open_group("run");
        out << "  one run: " << run.string_attribute("status") << "; " << run.int_attribute("steps")
            << " steps of " << run.double_attribute("time_step") << " s\n";
      }
      if (file.contains("model")) out << "  a model description (/model/lines)\n";
      return;
    }
  }
  auto v = open_view(results);
  const auto& s = v.study;
  const std::int64_t runs = s.int_attribute("runs");
  const bool complete = s.int_attribute("complete") != 0;
  out << "study \"" << s.string_attribute("name") << "\" (" << results.string() << ")\n";
  out << "  " << s.int_attribute("designs") << " design variants x " << s.int_attribute("sea_states")
      << " sea states x " << s.int_attribute("realisations") << " realisations = " << runs << " runs; seed "
      << s.int_attribute("seed") << "\n";
  if (!v.factors.empty()) {
    out << "  factors:";
    for (const auto& f : v.factors)
      out << " " << f;
    out << "\n";
  }
  std::int64_t ok = 0, failed = 0;
  for (const auto& c : v.cases)
    ok += c.runs_ok, failed += c.runs_failed;
  if (!complete) {
    const auto rows = s.open_row_table("runs", io::run_row_type()).read_all();
    ok = failed = 0;
    for (const auto& r : rows) {
      ok += r.status == static_cast<std::int32_t>(study::RunState::ok);
      failed += r.status == static_cast<std::int32_t>(study::RunState::failed);
    }
  }
  if (s.has_attribute("slice_count")) {  // one job's share of a job array: runs only, no statistics yet
    const std::int64_t first = s.int_attribute("slice_first"), end = s.int_attribute("slice_end");
    out << "  slice " << s.int_attribute("slice_index") << "/" << s.int_attribute("slice_count") << ", runs "
        << first << " to " << end - 1 << ", "
        << (s.int_attribute("slice_complete") != 0 ? "complete" : "INCOMPLETE (resume with --resume)") << ": "
        << ok << " ok, " << failed << " failed, " << end - first - ok - failed
        << " not run; the case statistics come with `seacable merge`\n";
    return;
  }
  out << "  " << (complete ? "complete" : "INCOMPLETE (resume with --resume)") << ": " << ok << " ok, "
      << failed << " failed, " << runs - ok - failed << " not run\n";
  if (!complete) return;
  if (failed > 0) {
    const auto rows = s.open_row_table("runs", io::run_row_type()).read_all();
    int shown = 0;
    for (const auto& r : rows)
      if (r.status == static_cast<std::int32_t>(study::RunState::failed) && shown++ < 5)
        out << "  failed run " << r.run_id << " (case " << r.case_id << ", realisation " << r.realisation
            << "): " << r.message << "\n";
  }
  const auto statistics = s.open_group("statistics");
  const auto read_summary = [&](const std::string& name) {
    std::vector<io::StatisticsRow> rows;
    if (statistics.contains(name))
      rows = statistics.open_group(name).open_row_table("summary", io::statistics_row_type()).read_all();
    return rows;
  };
  const auto top = read_summary("top_tension_max");
  const auto payload = read_summary("payload_max_velocity");
  const auto design_values = s.open_row_matrix("design_values");
  const std::size_t nf = v.factors.size();
  out << "\n"
      << "  case  design        Hs m   Tp s  dir deg   ok/runs   Tmax mean kN  Tmax MPM kN [interval]      "
         "payload vmax m/s  P(slack)  P(snap)\n";
  for (std::size_t i = 0; i < v.cases.size(); ++i) {
    const auto& c = v.cases[i];
    std::string design = std::to_string(c.design);
    if (nf > 0) {
      const auto values = design_values.read(static_cast<std::uint64_t>(c.design), 1);
      design += " (";
      for (std::size_t k = 0; k < nf; ++k)
        design += (k ? ", " : "") + shown(values[k]);
      design += ")";
    }
    char line[512];
    const auto t = i < top.size() ? top[i] : io::StatisticsRow{};
    const auto p = i < payload.size() ? payload[i] : io::StatisticsRow{};
    std::snprintf(line, sizeof line,
                  "  %4lld  %-12s %5s  %5s  %7s   %3lld/%-4lld  %12s  %11s [%s, %s]  %13s   %8s  %7s\n",
                  static_cast<long long>(c.case_id), design.c_str(), shown(c.hs, "%.3g").c_str(),
                  shown(c.tp, "%.3g").c_str(), shown(c.heading * 180.0 / std::numbers::pi, "%.0f").c_str(),
                  static_cast<long long>(c.runs_ok), static_cast<long long>(c.runs),
                  shown(t.mean / 1e3).c_str(), shown(t.mpm / 1e3).c_str(), shown(t.mpm_low / 1e3).c_str(),
                  shown(t.mpm_high / 1e3).c_str(), shown(p.mean, "%.3g").c_str(),
                  shown(c.slack_probability, "%.2f").c_str(), shown(c.snap_probability, "%.2f").c_str());
    out << line;
  }
}

void write_case_csv(const std::filesystem::path& results, std::ostream& out) {
  auto v = open_view(results);
  const auto& s = v.study;
  if (s.int_attribute("complete") == 0)
    throw std::runtime_error("'" + results.string() + "' is not complete: resume the study first");
  const auto levels = s.doubles_attribute("percentiles");
  const auto design_values = s.open_row_matrix("design_values");
  const auto statistics = s.open_group("statistics");
  std::vector<std::vector<io::StatisticsRow>> summaries;
  std::vector<std::vector<double>> percentiles;
  for (const auto& m : v.metrics) {
    const auto g = statistics.open_group(m);
    summaries.push_back(g.open_row_table("summary", io::statistics_row_type()).read_all());
    const auto p = g.open_row_matrix("percentiles");
    percentiles.push_back(p.read(0, p.rows()));
  }
  out << "case_id,design,sea_state";
  for (const auto& f : v.factors)
    out << "," << f;
  out << ",hs,tp,heading_deg,probability,runs,runs_ok,runs_failed,slack_probability,snap_probability";
  const char* fields[] = {"count", "mean",    "std",      "min", "max",     "gumbel_location", "gumbel_scale",
                          "mpm",   "mpm_low", "mpm_high", "p90", "p90_low", "p90_high"};
  for (const auto& m : v.metrics) {
    for (const char* f : fields)
      out << "," << m << "." << f;
    for (double l : levels)
      out << "," << m << ".p" << shown(l, "%g");
  }
  out << "\n";
  const auto csv = [](double x) { return std::isfinite(x) ? shown(x, "%.10g") : std::string(); };
  for (std::size_t i = 0; i < v.cases.size(); ++i) {
    const auto& c = v.cases[i];
    out << c.case_id << "," << c.design << "," << c.sea_state;
    const auto values = design_values.read(static_cast<std::uint64_t>(c.design), 1);
    for (double x : values)
      out << "," << csv(x);
    out << "," << csv(c.hs) << "," << csv(c.tp) << "," << csv(c.heading * 180.0 / std::numbers::pi) << ","
        << csv(c.probability) << "," << c.runs << "," << c.runs_ok << "," << c.runs_failed << ","
        << csv(c.slack_probability) << "," << csv(c.snap_probability);
    for (std::size_t k = 0; k < v.metrics.size(); ++k) {
      const auto& st = summaries[k][i];
      for (double x : {static_cast<double>(st.count), st.mean, st.std, st.min, st.max, st.gumbel_location,
                       st.gumbel_scale, st.mpm, st.mpm_low, st.mpm_high, st.p90, st.p90_low, st.p90_high})
        out << "," << csv(x);
      for (std::size_t l = 0; l < levels.size(); ++l)
        out << "," << csv(percentiles[k][i * levels.size() + l]);
    }
    out << "\n";
  }
}

}  // namespace seacable::cli

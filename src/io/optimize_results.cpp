// SPDX-License-Identifier: MIT
// The /optimization group: written once the optimisation is done, read back for the table.
#include "seacable/io/optimize_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/study_results.hpp"
#include "seacable/io/text_format.hpp"

namespace seacable::io {
namespace {

struct EvaluationRow {
  std::int64_t evaluation, start, design, round;
  double objective;
  std::int32_t feasible, failed;
  std::int64_t runs_failed, first_run, runs;
};

hdf5::CompoundType<EvaluationRow> evaluation_type() {
  using R = EvaluationRow;
  return hdf5::CompoundType<R>{}
      .add("evaluation", &R::evaluation)
      .add("start", &R::start)
      .add("design", &R::design)
      .add("round", &R::round)
      .add("objective", &R::objective)
      .add("feasible", &R::feasible)
      .add("failed", &R::failed)
      .add("runs_failed", &R::runs_failed)
      .add("first_run", &R::first_run)
      .add("runs", &R::runs);
}

struct StartRow {
  std::int64_t start, design, first, best, evaluations, validation_first, validation_best;
};

hdf5::CompoundType<StartRow> start_type() {
  using R = StartRow;
  return hdf5::CompoundType<R>{}
      .add("start", &R::start)
      .add("design", &R::design)
      .add("first", &R::first)
      .add("best", &R::best)
      .add("evaluations", &R::evaluations)
      .add("validation_first", &R::validation_first)
      .add("validation_best", &R::validation_best);
}

struct DesignRow {
  std::int64_t design, case_index, variant, best;
};

hdf5::CompoundType<DesignRow> design_type() {
  using R = DesignRow;
  return hdf5::CompoundType<R>{}
      .add("design", &R::design)
      .add("case", &R::case_index)
      .add("variant", &R::variant)
      .add("best", &R::best);
}

/// One table of evaluations with its matrices (x, constraint figures), and the runs appended to `runs`.
void write_evaluations(hdf5::Group& g, const std::string& name, const std::vector<optimize::Evaluation>& list,
                       std::size_t variables, std::size_t constraints, std::vector<study::RunRow>& runs) {
  std::vector<EvaluationRow> rows;
  std::vector<double> x, c;
  for (const auto& e : list) {
    rows.push_back({e.index, e.start, e.design, e.round, e.objective, e.feasible ? 1 : 0, e.failed ? 1 : 0,
                    e.runs_failed, static_cast<std::int64_t>(runs.size()),
                    static_cast<std::int64_t>(e.runs.size())});
    x.insert(x.end(), e.x.begin(), e.x.end());
    c.insert(c.end(), e.constraints.begin(), e.constraints.end());
    runs.insert(runs.end(), e.runs.begin(), e.runs.end());
  }
  g.write_table(name, evaluation_type(), std::span<const EvaluationRow>(rows));
  g.write_dataset(name + "_x", x, {list.size(), variables});
  if (constraints > 0) g.write_dataset(name + "_constraints", c, {list.size(), constraints});
}

}  // namespace

void write_optimize_results(const std::filesystem::path& output, const Provenance& provenance,
                            const StudyInput& input, const optimize::Settings& s, const optimize::Result& r) {
  ResultsFile file(output, provenance);
  auto g = file.root().create_group("optimization");
  const auto& p = s.problem;
  g.set_attribute("name", input.study.name);
  g.set_attribute("algorithm", p.algorithm);
  g.set_attribute("local_algorithm", p.local_algorithm);
  g.set_attribute("starts", p.starts);
  g.set_attribute("designs", s.designs);
  g.set_attribute("seed", s.seed);
  g.set_attribute("confidence", s.confidence);
  g.set_attribute("realisations", s.realisations);
  const std::int64_t validation = p.validation_realisations > 0 ? p.validation_realisations : s.realisations;
  g.set_attribute("validation_realisations", validation);
  g.set_attribute("validation_first_realisation", s.realisations);
  g.set_attribute("sea_state_weights", std::span<const double>(s.sea_state_weights));
  std::vector<std::string> paths, constraints, factors;
  std::vector<double> low, high;
  for (const auto& v : p.variables)
    paths.push_back(v.path), low.push_back(v.low), high.push_back(v.high);
  for (const auto& c : p.constraints)
    constraints.push_back(optimize::describe(c));
  for (const auto& f : input.study.factors)
    factors.push_back(f.path);
  g.set_attribute("variables", std::span<const std::string>(paths));
  g.set_attribute("lower_bounds", std::span<const double>(low));
  g.set_attribute("upper_bounds", std::span<const double>(high));
  g.set_attribute("objective", optimize::describe(p.objective));
  g.set_attribute("goal", p.objective.goal == optimize::Goal::minimise ? "minimise" : "maximise");
  if (!constraints.empty()) g.set_attribute("constraints", std::span<const std::string>(constraints));
  if (!factors.empty()) g.set_attribute("factors", std::span<const std::string>(factors));
  if (!p.cases.empty()) {
    std::vector<std::string> cases;
    for (const auto& c : p.cases)
      cases.push_back(c.name);
    g.set_attribute("cases", std::span<const std::string>(cases));
  }
  g.set_attribute("rounds", r.rounds);
  g.set_attribute("runs", r.runs);
  g.set_attribute("best", r.best);
  g.set_attribute("complete", std::int64_t{r.stopped ? 0 : 1});
  std::vector<study::RunRow> runs;
  write_evaluations(g, "history", r.history, paths.size(), constraints.size(), runs);
  write_evaluations(g, "validation", r.validation, paths.size(), constraints.size(), runs);
  g.write_table("runs", run_row_type(), std::span<const study::RunRow>(runs));
  std::vector<StartRow> starts;
  std::vector<std::string> outcomes;
  std::vector<double> x0;
  for (const auto& st : r.starts) {
    starts.push_back(
        {st.start, st.design, st.first, st.best, st.evaluations, st.validation_first, st.validation_best});
    outcomes.push_back(st.outcome);
    x0.insert(x0.end(), st.x0.begin(), st.x0.end());
  }
  g.write_table("starts", start_type(), std::span<const StartRow>(starts));
  // Designs are the cases (or one) x the study's design variants, the case slowest.
  const std::int64_t cases = std::max<std::int64_t>(1, static_cast<std::int64_t>(p.cases.size()));
  const std::int64_t variants = s.designs / cases;
  std::vector<DesignRow> designs;
  for (std::int64_t d = 0; d < s.designs; ++d)
    designs.push_back({d, d / variants, d % variants,
                       static_cast<std::size_t>(d) < r.design_best.size()
                           ? r.design_best[static_cast<std::size_t>(d)]
                           : -1});
  g.write_table("designs", design_type(), std::span<const DesignRow>(designs));
  g.write_strings("start_outcomes", outcomes);
  g.write_dataset("start_x", x0, {starts.size(), paths.size()});
  file.commit();
}

bool has_optimization(const std::filesystem::path& results) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  return file.contains("optimization");
}

void print_optimization_table(const std::filesystem::path& results, std::ostream& out) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  const auto g = file.open_group("optimization");
  const auto paths = g.strings_attribute("variables");
  const auto constraints =
      g.has_attribute("constraints") ? g.strings_attribute("constraints") : std::vector<std::string>{};
  const auto history = g.open_row_table("history", evaluation_type()).read_all();
  const auto validation = g.open_row_table("validation", evaluation_type()).read_all();
  const auto starts = g.open_row_table("starts", start_type()).read_all();
  const auto hx = g.open_row_matrix("history_x");
  const bool constrained = !constraints.empty();
  const auto best = g.int_attribute("best");
  out << "optimization \"" << g.string_attribute("name") << "\" (" << results.string()
      << "): " << g.string_attribute("objective") << "\n  " << g.string_attribute("algorithm");
  if (!g.string_attribute("local_algorithm").empty()) out << " + " << g.string_attribute("local_algorithm");
  out << ", " << starts.size() << " start(s), " << history.size() << " evaluations, "
      << g.int_attribute("runs") << " runs in " << g.int_attribute("rounds")
      << " rounds; fitted on realisations 0.." << g.int_attribute("realisations") - 1 << ", validated on "
      << g.int_attribute("validation_first_realisation") << ".."
      << g.int_attribute("validation_first_realisation") + g.int_attribute("validation_realisations") - 1
      << (g.int_attribute("complete") ? "" : " (INCOMPLETE: stopped)") << "\n";
  for (std::size_t k = 0; k < constraints.size(); ++k)
    out << "  constraint " << static_cast<char>('a' + k) << ": " << constraints[k] << "\n";
  // Designs are the cases x the study's design variants, the case slowest.
  const auto cases = g.has_attribute("cases") ? g.strings_attribute("cases") : std::vector<std::string>{};
  const std::int64_t designs = g.int_attribute("designs");
  const std::int64_t variants =
      cases.empty() ? designs : std::max<std::int64_t>(1, designs / static_cast<std::int64_t>(cases.size()));
  const auto design_text = [&](std::int64_t d) {
    std::string text = "design " + std::to_string(d);
    if (!cases.empty())
      text += " (case \"" + cases[static_cast<std::size_t>(d / variants)] + "\"" +
              (variants > 1 ? ", variant " + std::to_string(d % variants) : "") + ")";
    return text;
  };
  out << "\n  "
      << "start design  which    ";
  for (const auto& p : paths)
    out << "  " << p;
  out << "  objective(fit)  objective(validation)";
  for (std::size_t k = 0; k < constraints.size(); ++k)
    out << "  " << static_cast<char>('a' + k) << "(fit) " << static_cast<char>('a' + k) << "(val)";
  out << "  feasible\n";
  const auto row = [&](const StartRow& st, std::int64_t h, std::int64_t v, const char* which) {
    if (h < 0) return;
    const auto& e = history[static_cast<std::size_t>(h)];
    std::string line = format_number(static_cast<double>(st.start), "  %5.0f") +
                       format_number(static_cast<double>(st.design), " %6.0f") + "  " + which;
    for (double x : hx.read(static_cast<std::uint64_t>(h), 1))
      line += "  " + format_number(x, "%.6g");
    line += "  " + format_number(e.objective, "%14.6g");
    line += "  " + (v >= 0 ? format_number(validation[static_cast<std::size_t>(v)].objective, "%21.6g")
                           : std::string(21, '-'));
    if (constrained) {
      const auto hc = g.open_row_matrix("history_constraints").read(static_cast<std::uint64_t>(h), 1);
      std::vector<double> vc(hc.size(), NAN);
      if (v >= 0) vc = g.open_row_matrix("validation_constraints").read(static_cast<std::uint64_t>(v), 1);
      for (std::size_t k = 0; k < hc.size(); ++k)
        line += "  " + format_number(hc[k], "%.4g") + " " + format_number(vc[k], "%.4g");
    }
    line += e.feasible ? "  yes" : e.failed ? "  FAILED" : "  no";
    out << line << "\n";
  };
  for (const auto& st : starts) {
    row(st, st.first, st.validation_first, "start");
    row(st, st.best, st.validation_best, "best ");
  }
  // The best of each design (over its starts) when there are several: a discrete case's figure.
  if (designs > 1 && g.contains("designs")) {
    out << "\n";
    for (const auto& dr : g.open_row_table("designs", design_type()).read_all()) {
      if (dr.best < 0) continue;
      const auto& e = history[static_cast<std::size_t>(dr.best)];
      out << "  best of " << design_text(dr.design) << ": evaluation " << dr.best << ", objective "
          << format_number(e.objective) << (e.feasible ? "" : " (INFEASIBLE)") << "\n";
    }
  }
  if (best >= 0) {
    const auto& e = history[static_cast<std::size_t>(best)];
    out << "\n  best overall: evaluation " << best << " (start " << e.start << ", " << design_text(e.design)
        << "):";
    const auto x = hx.read(static_cast<std::uint64_t>(best), 1);
    for (std::size_t i = 0; i < paths.size(); ++i)
      out << " " << paths[i] << " = " << format_number(x[i]);
    out << "; objective " << format_number(e.objective) << (e.feasible ? "" : " (INFEASIBLE)") << "\n";
  }
  out << "  fit: the realisations the optimiser saw (common random numbers); validation: fresh ones\n";
}

}  // namespace seacable::io

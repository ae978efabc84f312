// SPDX-License-Identifier: MIT
// The input keys of a study file's [study] table, each declared once (reading, validation, docs).
#include "study_schema.hpp"

namespace seacable::io::detail {
namespace {

using study::DesignRule;
using study::Distribution;

TableSchema<FactorInput> factor_schema() {
  TableSchema<FactorInput> s(
      "A design factor: a key of the model and the values it takes. Give `values`, or `range` and "
      "`count` (grid and cases designs), or a distribution (latin_hypercube and sobol designs).");
  s.key("path", &FactorInput::path)
      .required()
      .nonempty()
      .doc("Key path in this file's model; array elements by index or by name")
      .example("\"points[subsea_unit].mass\"");
  s.key("values", &FactorInput::values)
      .doc("The levels, numbers or words (each is written into the model as if typed there)")
      .example("[4000.0, 5000.0, 6000.0]");
  s.key("range", &FactorInput::range).doc("[first, last] of evenly spaced levels").example("[20.0, 60.0]");
  s.key("count", &FactorInput::count).at_least(1).doc("Number of levels over `range`").example("5");
  s.choice("distribution", &FactorInput::distribution,
           {{"uniform", Distribution::uniform},
            {"normal", Distribution::normal},
            {"lognormal", Distribution::lognormal}})
      .doc("Distribution sampled by latin_hypercube and sobol designs")
      .example("\"normal\"");
  s.key("low", &FactorInput::low).doc("Lower end of a uniform distribution").example("4000.0");
  s.key("high", &FactorInput::high).doc("Upper end of a uniform distribution").example("6000.0");
  s.key("mean", &FactorInput::mean).doc("Mean of a normal or lognormal distribution").example("5000.0");
  s.key("std", &FactorInput::std)
      .greater_than(0)
      .doc("Standard deviation of a normal or lognormal distribution")
      .example("250.0");
  return s;
}

TableSchema<SeaStatesInput> sea_states_schema() {
  TableSchema<SeaStatesInput> s(
      "The sea states of the study: every combination of `hs`, `tp` and `heading_deg`, or the rows of a "
      "scatter diagram, each at every heading. Each sets hs, tp and heading of the model's [sea.spectrum], "
      "which keeps its kind, gamma and spreading.");
  s.key("hs", &SeaStatesInput::hs)
      .greater_than(0)
      .unit("m")
      .doc("Significant wave heights")
      .example("[1.0, 2.0]");
  s.key("tp", &SeaStatesInput::tp).greater_than(0).unit("s").doc("Peak periods").example("[8.0, 10.0, 12.0]");
  s.key("heading_deg", &SeaStatesInput::heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .default_text("the model's [sea.spectrum] heading")
      .doc("Mean directions the waves travel towards, from +x towards +y")
      .example("[0.0, 45.0, 90.0]");
  s.key("scatter", &SeaStatesInput::scatter)
      .at_least(0)
      .doc("Scatter diagram rows [hs m, tp s, probability]; instead of hs and tp")
      .example("[[1.5, 8.0, 0.2], [2.5, 9.5, 0.1]]");
  return s;
}

TableSchema<StudyTable> make_study_schema(const TableSchema<FactorInput>& factors,
                                          const TableSchema<SeaStatesInput>& sea_states) {
  TableSchema<StudyTable> s(
      "A study: the model of this file is the base case; design factors vary its keys, sea states its "
      "waves, and each case is run for several random realisations (docs/input-format.md, Studies).");
  s.key("name", &StudyTable::name).doc("Name of the study, kept in the results file").example("\"lowering\"");
  s.key("seed", &StudyTable::seed)
      .at_least(0)
      .doc("Study seed: with the sea state and realisation index it fixes every random sea")
      .example("2026");
  s.key("realisations", &StudyTable::realisations)
      .at_least(1)
      .doc("Random sea realisations of each case (design variant x sea state)")
      .example("10");
  s.choice("design", &StudyTable::design,
           {{"grid", DesignRule::grid},
            {"cases", DesignRule::cases},
            {"latin_hypercube", DesignRule::latin_hypercube},
            {"sobol", DesignRule::sobol}})
      .doc("How factor values combine: every combination, listed cases, or sampled")
      .example("\"latin_hypercube\"");
  s.key("samples", &StudyTable::samples)
      .at_least(1)
      .doc("Design points of latin_hypercube and sobol designs")
      .example("64");
  s.key("cases", &StudyTable::cases)
      .doc("For design = \"cases\": one row of values per design variant, one value per factor")
      .example("[[4000.0, 20], [6000.0, 40]]");
  s.key("metrics", &StudyTable::metrics)
      .doc("Run metrics whose statistics the case table keeps (names as in the run table)")
      .example("[\"top_tension_max\", \"payload_max_displacement\"]");
  s.key("percentiles", &StudyTable::percentiles)
      .at_least(0)
      .at_most(100)
      .doc("Percentile levels of the case statistics")
      .example("[50.0, 90.0]");
  s.key("confidence", &StudyTable::confidence)
      .greater_than(0)
      .below(1)
      .doc("Level of the bootstrap confidence intervals of the Gumbel estimates")
      .example("0.95");
  s.key("bootstrap_resamples", &StudyTable::bootstrap_resamples)
      .at_least(10)
      .doc("Bootstrap resamples of each Gumbel fit")
      .example("2000");
  s.key("time_series_runs", &StudyTable::time_series_runs)
      .at_least(0)
      .doc("Run ids whose time series the results file keeps")
      .example("[0, 1]");
  s.array("factors", &StudyTable::factors, factors, 0);
  s.optional_table("sea_states", &StudyTable::sea_states, sea_states);
  return s;
}

/// Nested schemas are held by reference by their parents, so all live together for the program's life.
struct StudySchemas {
  TableSchema<FactorInput> factor = factor_schema();
  TableSchema<SeaStatesInput> sea_states = sea_states_schema();
  TableSchema<StudyTable> study = make_study_schema(factor, sea_states);
};

}  // namespace

const TableSchema<StudyTable>& study_schema() {
  static const StudySchemas schemas;
  return schemas.study;
}

}  // namespace seacable::io::detail

// SPDX-License-Identifier: MIT
// The input keys of a study file's [optimize] table, each declared once (reading, validation, docs).
#include "optimize_schema.hpp"

#include "statistic_schema.hpp"

namespace seacable::io::detail {
namespace {

/// The keys an objective and a constraint share: what is measured, and over which sea states.
template <class M>
void measure_keys(TableSchema<M>& s) {
  statistic_keys(s, {"Of the realisations of each sea state, as in the envelope's criteria: Gumbel MPM or "
                     "P90, mean, max, percentile at `level`, or the probability of `event`",
                     "\"mean\"", "Level of a percentile", "\"end_stop\""});
  s.choice("over", &M::over,
           {{"weighted", optimize::Aggregate::weighted}, {"worst", optimize::Aggregate::worst}})
      .doc(
          "Over the study's sea states: the probability-weighted mean (a scatter diagram's probabilities; "
          "equal weights otherwise) or the worst sea state")
      .example("\"worst\"");
}

TableSchema<ObjectiveInput> objective_schema() {
  TableSchema<ObjectiveInput> s(
      "What is optimised: a statistic of a run metric over each sea state's realisations, aggregated over "
      "the sea states. Every evaluation meets the same realisations (common random numbers).");
  measure_keys(s);
  s.choice("goal", &ObjectiveInput::goal,
           {{"minimise", optimize::Goal::minimise}, {"maximise", optimize::Goal::maximise}})
      .doc("Whether the figure is minimised or maximised")
      .example("\"maximise\"");
  return s;
}

TableSchema<ConstraintInput> constraint_schema() {
  TableSchema<ConstraintInput> s(
      "A constraint: a statistic as for the objective (or, with `sum`, the sum of model numbers of the "
      "design), held at most (or at least) a limit.");
  measure_keys(s);
  s.choice("require", &ConstraintInput::requirement,
           {{"at_most", envelope::Requirement::at_most}, {"at_least", envelope::Requirement::at_least}})
      .doc("Whether the figure must stay at most or at least the limit")
      .example("\"at_least\"");
  s.key("limit", &ConstraintInput::limit)
      .doc("The limit, in the metric's unit, or with `of` a fraction of that model value (required)")
      .example("0.01");
  s.key("of", &ConstraintInput::of)
      .doc("Key path of a model number the limit is a fraction of (of each design variant's model)")
      .example("\"line_types[chain].mbl\"");
  s.choice("bound", &ConstraintInput::bound,
           {{"estimate", optimize::Bound::estimate}, {"confident", optimize::Bound::confident}})
      .doc(
          "Hold the statistic itself, or the end of its interval at the study's confidence that faces the "
          "limit (the upper bound for at_most), to the limit")
      .example("\"confident\"");
  s.key("sum", &ConstraintInput::sum)
      .doc("Key paths of model numbers whose sum is constrained (a design constraint: no statistic, no run)")
      .example("[\"points[buoy1].volume\", \"points[buoy2].volume\"]");
  return s;
}

TableSchema<VariableInput> variable_schema() {
  TableSchema<VariableInput> s(
      "A continuous design variable: a number of the model at a key path, within bounds. A discrete "
      "choice (a number of buoys, a line type) is an [[optimize.cases]] entry or a [study] factor: each "
      "case and design variant is optimised on its own.");
  s.key("path", &VariableInput::path)
      .required()
      .doc("Key path of a number in the model, as for a study factor")
      .example("\"points[buoy].volume\"");
  s.key("bounds", &VariableInput::bounds).required().doc("[lowest, highest]").example("[0.5, 4.0]");
  s.key("start", &VariableInput::start)
      .default_text("the middle of the bounds")
      .doc("Starting value of the first start")
      .example("1.0");
  s.key("scale", &VariableInput::scale)
      .greater_than(0)
      .default_text("the bounds' width")
      .doc(
          "Typical change: the optimiser works in (value - lowest) / scale; local algorithms first step a "
          "tenth")
      .example("0.5");
  return s;
}

TableSchema<CaseInput> case_schema() {
  TableSchema<CaseInput> s(
      "A discrete case (a number of buoys, a line type), optimised on its own in the continuous variables: "
      "the buoys it keeps and the model keys it sets. The cases are an outer loop around the study's design "
      "variants; the best of each and of all are reported.");
  s.key("name", &CaseInput::name).required().nonempty().doc("Its name in tables").example("\"two buoys\"");
  s.key("buoys", &CaseInput::buoys)
      .default_text("every buoy of the model")
      .doc(
          "Names of the model's buoys the case keeps; the others are left out, and the variables that are "
          "their numbers are not optimised in this case (an empty list: no buoy)")
      .example("[\"buoy_1\", \"buoy_3\"]");
  s.key("paths", &CaseInput::paths)
      .doc("Key paths of model values the case sets, as for a study factor")
      .example("[\"buoys[buoy_1].arc_length\", \"lines[mooring].line_type\"]");
  s.key("values", &CaseInput::values)
      .doc("One value per path, a number or a word (written into the model as if typed there)")
      .example("[2450.0, \"chain\"]");
  return s;
}

TableSchema<OptimizeTable> make_schema(const TableSchema<VariableInput>& variables,
                                       const TableSchema<ObjectiveInput>& objective,
                                       const TableSchema<ConstraintInput>& constraints,
                                       const TableSchema<CaseInput>& cases) {
  TableSchema<OptimizeTable> s(
      "A design optimisation, run by `seacable optimize`: NLopt over the variables, each evaluation all "
      "the study's sea states x realisations as one batch, several starts at once; the starting and best "
      "designs evaluated again on fresh realisations (docs/optimization.md).");
  s.key("algorithm", &OptimizeTable::algorithm)
      .doc(
          "NLopt algorithm by name: LN_COBYLA, LN_BOBYQA, LN_SBPLX, LN_NELDERMEAD, GN_DIRECT_L, GN_CRS2_LM, "
          "GN_ISRES, GN_MLSL_LDS (with local_algorithm), AUGLAG (with local_algorithm) ...")
      .example("\"AUGLAG\"");
  s.key("local_algorithm", &OptimizeTable::local_algorithm)
      .doc("The local algorithm of AUGLAG or MLSL (derivative-free: LN_ or GN_)")
      .example("\"LN_BOBYQA\"");
  s.key("starts", &OptimizeTable::starts)
      .at_least(1)
      .at_most(1024)
      .doc("Starts run at once: the first from the variables' start values, the rest from a Sobol set")
      .example("4");
  s.key("max_evaluations", &OptimizeTable::max_evaluations)
      .at_least(1)
      .doc("Evaluations per start at most")
      .example("200");
  s.key("xtol_rel", &OptimizeTable::xtol_rel)
      .at_least(0)
      .doc("Stop when a step changes the scaled variables by less than this, relatively; 0: not used")
      .example("1e-3");
  s.key("ftol_rel", &OptimizeTable::ftol_rel)
      .at_least(0)
      .doc("Stop when a step changes the objective by less than this, relatively; 0: not used")
      .example("1e-4");
  s.key("max_time", &OptimizeTable::max_time)
      .at_least(0)
      .unit("s")
      .doc("Stop a start after this wall time; 0: none. Not reproducible: a resumed run may differ")
      .example("3600.0");
  s.key("validation_realisations", &OptimizeTable::validation_realisations)
      .at_least(0)
      .default_text("the study's realisations")
      .doc("Fresh realisations per sea state on which the starting and best designs are evaluated again")
      .example("40");
  s.array("variables", &OptimizeTable::variables, variables, 1);
  s.table("objective", &OptimizeTable::objective, objective, true);
  s.array("constraints", &OptimizeTable::constraints, constraints, 0);
  s.array("cases", &OptimizeTable::cases, cases, 0);
  return s;
}

struct OptimizeSchemas {
  TableSchema<VariableInput> variable = variable_schema();
  TableSchema<ObjectiveInput> objective = objective_schema();
  TableSchema<ConstraintInput> constraint = constraint_schema();
  TableSchema<CaseInput> cases = case_schema();
  TableSchema<OptimizeTable> optimize = make_schema(variable, objective, constraint, cases);
};

}  // namespace

const TableSchema<OptimizeTable>& optimize_schema() {
  static const OptimizeSchemas schemas;
  return schemas.optimize;
}

}  // namespace seacable::io::detail

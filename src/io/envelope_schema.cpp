// SPDX-License-Identifier: MIT
// The input keys of a study file's [envelope] table, each declared once (reading, validation, docs).
#include "envelope_schema.hpp"

#include "statistic_schema.hpp"

namespace seacable::io::detail {
namespace {

using envelope::Requirement;

TableSchema<CriterionInput> criterion_schema() {
  TableSchema<CriterionInput> s(
      "An acceptance criterion: a statistic of a run metric over the realisations of a sea state (or the "
      "probability of an event), against a limit. A sea state passes a criterion when the bound of the "
      "statistic's interval at the study's `confidence` facing the limit is on the safe side of it, fails "
      "when the other bound is beyond it, and is undecided in between (docs/envelope.md).");
  statistic_keys(s, {"Gumbel MPM or P90 (bootstrap interval), mean (Student t), max or percentile (on the "
                     "value), or the probability of `event` (Clopper-Pearson)",
                     "\"p90\"", "Level of a percentile statistic", "\"slack\""});
  s.choice("require", &CriterionInput::requirement,
           {{"at_most", Requirement::at_most}, {"at_least", Requirement::at_least}})
      .doc(
          "Whether the statistic must stay at most (tensions, motions) or at least (a minimum tension) the "
          "limit")
      .example("\"at_least\"");
  s.key("limit", &CriterionInput::limit)
      .required()
      .doc("The limit, in the metric's unit, or with `of` a fraction of that model value")
      .example("0.2");
  s.key("of", &CriterionInput::of)
      .doc("Key path of a model number the limit is a fraction of (of each design variant's model)")
      .example("\"line_types[wire_47mm].mbl\"");
  return s;
}

TableSchema<WorkabilityInput> workability_schema() {
  TableSchema<WorkabilityInput> s(
      "A site's scatter diagram (the share of time the operation is workable is the probability of its rows "
      "inside each design variant's envelope at `heading_deg`) and/or a hindcast series (the weather windows "
      "for an operation of `operation_hours` plus `contingency_hours`); docs/envelope.md, Workability.");
  s.key("scatter", &WorkabilityInput::scatter)
      .at_least(0)
      .doc("Rows [hs m, tp s, probability]; the probabilities need not sum to 1 (they are normalised)")
      .example("[[1.0, 7.0, 0.3], [2.0, 8.5, 0.4], [3.0, 10.0, 0.3]]");
  s.key("heading_deg", &WorkabilityInput::heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .default_text("the envelope's first heading")
      .doc("The wave heading of the scatter diagram: one of the envelope's heading_deg")
      .example("90.0");
  s.key("heading_distribution", &WorkabilityInput::heading_distribution)
      .at_least(-360)
      .doc(
          "The site's wave headings with their probabilities, rows [heading_deg, probability] (normalised), "
          "taken independent of Hs and Tp: the scatter is then the all-heading diagram and each pair counts "
          "with P(row) x P(heading) at the limit for that heading (between two envelope headings the "
          "smaller of their limits); instead of heading_deg")
      .example("[[0.0, 0.2], [45.0, 0.5], [90.0, 0.3]]");
  s.key("hindcast", &WorkabilityInput::hindcast)
      .doc(
          "A series of sea states (CSV: time,hs,tp,direction_deg; relative to this file) for weather windows")
      .example("\"data/hindcast_synthetic.csv\"");
  s.key("operation_hours", &WorkabilityInput::operation_hours)
      .greater_than(0)
      .unit("h")
      .doc("Duration of the operation, for weather windows (required with hindcast)")
      .example("6.0");
  s.key("contingency_hours", &WorkabilityInput::contingency_hours)
      .at_least(0)
      .unit("h")
      .doc("Added to the operation's duration: the window needed is their sum")
      .example("3.0");
  return s;
}

TableSchema<AlphaRowInput> alpha_row_schema() {
  TableSchema<AlphaRowInput> s(
      "One row of the alpha factor table: the reference periods it holds for, and alpha per Hs band.");
  s.key("below_hours", &AlphaRowInput::below_hours)
      .required()
      .greater_than(0)
      .unit("h")
      .doc("The row holds for a reference period T_R below this (and not below the previous row's)")
      .example("12.0");
  s.key("alpha", &AlphaRowInput::alpha)
      .required()
      .nonempty()
      .greater_than(0)
      .at_most(1)
      .doc("alpha in each Hs band of hs_bands, one value per band")
      .example("[0.68, 0.76, 0.80]");
  return s;
}

TableSchema<AlphaInput> alpha_schema(const TableSchema<AlphaRowInput>& rows) {
  TableSchema<AlphaInput> s(
      "DNV-ST-N001's alpha factor for a weather-restricted operation: the forecast limit OP_WF = alpha x "
      "OP_LIM, OP_LIM the envelope's limiting Hs (the design limit), alpha read at the reference period "
      "T_R = T_POP + T_C and at OP_LIM. The table is the user's (the standard's own cannot be shipped: use "
      "the one for the operation's weather forecast level); docs/envelope.md, Alpha factor.");
  s.key("operation_hours", &AlphaInput::operation_hours)
      .required()
      .greater_than(0)
      .unit("h")
      .doc("The planned operation period T_POP")
      .example("6.0");
  s.key("contingency_hours", &AlphaInput::contingency_hours)
      .at_least(0)
      .unit("h")
      .default_text("operation_hours (T_R = 2 T_POP)")
      .doc("The contingency time T_C")
      .example("3.0");
  s.key("hs_bands", &AlphaInput::hs_bands)
      .required()
      .nonempty()
      .at_least(0)
      .unit("m")
      .doc(
          "Lower ends of the table's Hs bands, increasing: band j holds from hs_bands[j] to the next; an Hs "
          "below the first takes the first band")
      .example("[1.0, 2.0, 4.0]");
  s.array("rows", &AlphaInput::rows, rows, 1);
  return s;
}

TableSchema<EnvelopeTable> make_envelope_schema(const TableSchema<CriterionInput>& criteria,
                                                const TableSchema<WorkabilityInput>& workability,
                                                const TableSchema<AlphaInput>& alpha) {
  TableSchema<EnvelopeTable> s(
      "An operability envelope, searched by `seacable envelope`: for every design variant, wave heading "
      "and peak period, the largest Hs on the levels hs_range[0] + k hs_step at which every criterion "
      "holds. The model's [sea.spectrum] keeps its kind, gamma and spreading (docs/envelope.md).");
  s.key("tp", &EnvelopeTable::tp)
      .required()
      .nonempty()
      .greater_than(0)
      .unit("s")
      .doc("Peak periods: the rows of the table")
      .example("[7.0, 9.0, 11.0]");
  s.key("heading_deg", &EnvelopeTable::heading)
      .degrees()
      .at_least(-360)
      .at_most(360)
      .default_text("the model's [sea.spectrum] heading")
      .doc("Wave headings (directions the waves travel towards, from +x towards +y): the columns")
      .example("[0.0, 45.0, 90.0]");
  s.key("hs_range", &EnvelopeTable::hs_range)
      .required()
      .greater_than(0)
      .unit("m")
      .doc("[lowest, highest] Hs searched")
      .example("[0.5, 4.0]");
  s.key("hs_step", &EnvelopeTable::hs_step)
      .required()
      .greater_than(0)
      .unit("m")
      .doc("Resolution of the limiting Hs: the spacing of the levels searched")
      .example("0.25");
  s.key("realisations", &EnvelopeTable::realisations)
      .at_least(2)
      .doc("Random sea realisations of a sea state when first evaluated")
      .example("10");
  s.key("max_realisations", &EnvelopeTable::max_realisations)
      .at_least(2)
      .doc("At most this many: realisations are doubled while a criterion's interval straddles its limit")
      .example("40");
  s.array("criteria", &EnvelopeTable::criteria, criteria, 1);
  s.optional_table("workability", &EnvelopeTable::workability, workability);
  s.optional_table("alpha", &EnvelopeTable::alpha, alpha);
  return s;
}

struct EnvelopeSchemas {
  TableSchema<CriterionInput> criterion = criterion_schema();
  TableSchema<WorkabilityInput> workability = workability_schema();
  TableSchema<AlphaRowInput> alpha_row = alpha_row_schema();
  TableSchema<AlphaInput> alpha = alpha_schema(alpha_row);
  TableSchema<EnvelopeTable> envelope = make_envelope_schema(criterion, workability, alpha);
};

}  // namespace

const TableSchema<EnvelopeTable>& envelope_schema() {
  static const EnvelopeSchemas schemas;
  return schemas.envelope;
}

}  // namespace seacable::io::detail

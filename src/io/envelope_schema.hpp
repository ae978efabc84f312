// SPDX-License-Identifier: MIT
// The schema of a study file's [envelope] table (private to io): read into plain values, turned into an
// envelope::Envelope by load_study once the model is known.
#pragma once

#include <array>
#include <optional>

#include "schema.hpp"
#include "seacable/envelope/envelope.hpp"
#include "study_values.hpp"

namespace seacable::io::detail {

struct CriterionInput {
  std::string metric;
  envelope::Statistic statistic = envelope::Statistic::mpm;
  std::optional<double> level;
  envelope::Event event = envelope::Event::slack;
  envelope::Requirement requirement = envelope::Requirement::at_most;
  double limit = 0.0;
  std::string of;
};

struct WorkabilityInput {
  std::vector<std::array<double, 3>> scatter;               ///< [hs m, tp s, probability]
  std::optional<double> heading;                            ///< rad
  std::vector<std::array<double, 2>> heading_distribution;  ///< [heading deg, probability]
  std::string hindcast;                                     ///< CSV file, relative to the study file
  double operation_hours = 0.0;
  double contingency_hours = 0.0;
};

struct AlphaRowInput {
  double below_hours = 0.0;  ///< h: the row holds for T_R below this
  std::vector<double> alpha;
};

struct AlphaInput {
  double operation_hours = 0.0;
  std::optional<double> contingency_hours;  ///< h; default: operation_hours
  std::vector<double> hs_bands;             ///< m
  std::vector<AlphaRowInput> rows;
};

struct EnvelopeTable {
  std::vector<double> tp;
  std::vector<double> heading;  ///< rad
  std::vector<double> hs_range;
  double hs_step = 0.0;
  std::int64_t realisations = 8;
  std::int64_t max_realisations = 32;
  std::vector<CriterionInput> criteria;
  std::optional<WorkabilityInput> workability;
  std::optional<AlphaInput> alpha;
};

/// Every key of [envelope]; built once, on first use.
const TableSchema<EnvelopeTable>& envelope_schema();

}  // namespace seacable::io::detail

// SPDX-License-Identifier: MIT
// The schema of a study file's [study] table, read into plain values first and turned into a
// study::Study by load_study once the whole table is known (private to io).
#pragma once

#include <array>
#include <optional>

#include "schema.hpp"
#include "seacable/study/study.hpp"
#include "study_values.hpp"

namespace seacable::io::detail {

struct FactorInput {
  std::string path;
  std::vector<study::FactorValue> values;
  std::vector<double> range;
  std::optional<std::int64_t> count;
  study::Distribution distribution = study::Distribution::uniform;
  std::optional<double> low, high, mean, std;
};

struct SeaStatesInput {
  std::vector<double> hs, tp;
  std::vector<double> heading;                 ///< rad
  std::vector<std::array<double, 3>> scatter;  ///< [hs m, tp s, probability]
};

struct StudyTable {
  std::string name;
  std::int64_t seed = 1;
  std::int64_t realisations = 1;
  study::DesignRule design = study::DesignRule::grid;
  std::int64_t samples = 0;
  std::vector<std::vector<study::FactorValue>> cases;
  std::vector<std::string> metrics;
  std::vector<double> percentiles{50.0, 90.0, 99.0};
  double confidence = 0.9;
  std::int64_t bootstrap_resamples = 1000;
  std::vector<std::int64_t> time_series_runs;
  std::vector<FactorInput> factors;
  std::optional<SeaStatesInput> sea_states;
};

/// Every key of [study]; built once, on first use.
const TableSchema<StudyTable>& study_schema();

}  // namespace seacable::io::detail

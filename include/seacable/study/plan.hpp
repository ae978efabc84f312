// SPDX-License-Identifier: MIT
// The plan of a study: a pure function from the study to its design points, cases and runs. Nothing is
// stored per run; run r is computed from its id, so a plan of a million runs costs nothing to hold.
#pragma once

#include <cstdint>
#include <vector>

#include "seacable/study/study.hpp"

namespace seacable::study {

/// One run: a case (design variant x sea state) and a realisation of its sea. run_id = case_id *
/// realisations + realisation, case_id = design * sea_states + sea_state: the runs of a case are
/// consecutive, and so are the cases of a design.
struct RunSpec {
  std::int64_t run_id = 0;
  std::int64_t case_id = 0;
  std::int64_t design = 0;
  std::int64_t sea_state = 0;
  std::int64_t realisation = 0;
};

/// The design points of a study, one value per factor each. Grid: every combination, the first factor
/// varying slowest. Latin hypercube and Sobol: deterministic in the study seed (a study re-planned on
/// another machine gets the same points). No factors: one design point, the base model.
[[nodiscard]] std::vector<std::vector<FactorValue>> design_points(const Study& study);

class Plan {
 public:
  explicit Plan(const Study& study);

  [[nodiscard]] std::int64_t designs() const noexcept { return static_cast<std::int64_t>(points_.size()); }
  /// At least 1: a study without sea states has the base model's sea as its one sea state.
  [[nodiscard]] std::int64_t sea_states() const noexcept { return sea_state_count_; }
  [[nodiscard]] std::int64_t realisations() const noexcept { return realisations_; }
  [[nodiscard]] std::int64_t cases() const noexcept { return designs() * sea_states(); }
  [[nodiscard]] std::int64_t runs() const noexcept { return cases() * realisations(); }

  [[nodiscard]] const std::vector<FactorValue>& design_point(std::int64_t design) const {
    return points_.at(static_cast<std::size_t>(design));
  }
  [[nodiscard]] RunSpec run(std::int64_t run_id) const;
  /// The runs [first, first + count), in order.
  [[nodiscard]] std::vector<RunSpec> runs(std::int64_t first, std::int64_t count) const;

 private:
  std::vector<std::vector<FactorValue>> points_;
  std::int64_t sea_state_count_;
  std::int64_t realisations_;
};

}  // namespace seacable::study

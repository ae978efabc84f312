// SPDX-License-Identifier: MIT
// The rows of the /envelope group's tables (private to io): written by envelope_results.cpp, read back by
// envelope_table.cpp (docs/results-format.md).
#pragma once

#include <cstdint>

#include "seacable/io/hdf5/compound.hpp"

namespace seacable::io::detail {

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

inline hdf5::CompoundType<WindowRow> window_type() {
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
  double alpha, forecast_hs;  ///< DNV-ST-N001: OP_WF = alpha x OP_LIM (NaN without an alpha table)
  std::int32_t governing, undecided, non_monotone;
  std::int64_t evaluations, runs;
};

inline hdf5::CompoundType<SeaStateRow> sea_state_type() {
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

inline hdf5::CompoundType<CriterionRow> criterion_type() {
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

inline hdf5::CompoundType<LimitRow> limit_type() {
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
      .add("alpha", &R::alpha, "1")
      .add("forecast_hs", &R::forecast_hs, "m")
      .add("governing", &R::governing)
      .add("undecided", &R::undecided)
      .add("non_monotone", &R::non_monotone)
      .add("evaluations", &R::evaluations)
      .add("runs", &R::runs);
}

}  // namespace seacable::io::detail

// SPDX-License-Identifier: MIT
// What the winch tests share: a checked model run in still water.
#pragma once

#include <catch2/catch.hpp>
#include <string>

#include "seacable/cable/simulation.hpp"
#include "seacable/model/check.hpp"
#include "seacable/waves/water_kinematics.hpp"

namespace seacable::testing {

/// The run of a model that must pass model::check (the first finding is reported otherwise) and finish.
inline cable::RunResult run_in_still_water(const model::Model& m) {
  const auto findings = model::check(m);
  INFO((findings.empty() ? std::string() : findings.front().key + ": " + findings.front().expected));
  REQUIRE(findings.empty());
  const waves::StillWater water;
  auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);
  return r;
}

}  // namespace seacable::testing

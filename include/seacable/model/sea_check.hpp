// SPDX-License-Identifier: MIT
// Consistency checks of the sea and vessel input, apart from sea.hpp so that model.hpp can include that.
#pragma once

#include <string>
#include <vector>

#include "seacable/model/check.hpp"
#include "seacable/model/sea.hpp"

namespace seacable::model {

/// What the input schema cannot see key by key: exclusive alternatives and required companions
/// (one period for a spectrum, a table for kind = table, one vessel motion source). Key paths start with
/// `prefix` ("sea", "vessel").
[[nodiscard]] std::vector<Finding> check(const Sea& sea, const std::string& prefix = "sea");
[[nodiscard]] std::vector<Finding> check(const Vessel& vessel, const std::string& prefix = "vessel");

}  // namespace seacable::model

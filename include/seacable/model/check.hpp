// SPDX-License-Identifier: MIT
// Physical consistency of a whole model: what no single key's range can tell.
#pragma once

#include <string>
#include <vector>

#include "seacable/model/model.hpp"

namespace seacable::model {

/// One inconsistency, addressed by the key path of the offending value (e.g. "lines[0].length").
struct Finding {
  std::string key{};       ///< key path of the value at fault
  std::string value{};     ///< that value, as text
  std::string expected{};  ///< what would have been acceptable, and why
};

/// Cross-key checks: unique names, references that resolve, points above the seabed, lines able to span
/// their end points at breaking strain, time step and ramp within the duration, exclusive alternatives.
/// Per-key ranges (a positive mass, a diameter) are the input schema's job (io/model_schema). Returns every
/// finding, not only the first, in the order of the model's lists.
[[nodiscard]] std::vector<Finding> check(const Model& model);

}  // namespace seacable::model

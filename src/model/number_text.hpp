// SPDX-License-Identifier: MIT
// How the model's range checks quote a number in their findings.
#pragma once

#include <cstdio>
#include <string>

namespace seacable::model::detail {

/// Six significant digits, with -0 written as 0 (+ 0.0 turns it into 0).
inline std::string number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x + 0.0);
  return buffer;
}

}  // namespace seacable::model::detail

// SPDX-License-Identifier: MIT
// One number in printf notation, for the tables and summaries the commands print.
#pragma once

#include <cstdio>
#include <string>

namespace seacable::io {

/// x formatted by spec, a printf conversion of one double ("%.6g", "%8.2f"); at most 47 characters.
inline std::string format_number(double x, const char* spec = "%.6g") {
  char text[48];
  std::snprintf(text, sizeof text, spec, x);
  return text;
}

}  // namespace seacable::io

// SPDX-License-Identifier: MIT
// A hindcast or measured series of sea states as CSV (docs/envelope.md, Weather windows):
//   time,hs,tp,direction_deg
//   2025-01-01T00:00Z,1.25,7.8,85.0
// time in ISO 8601 UTC (YYYY-MM-DDTHH:MM, optional :SS and Z), evenly spaced; hs in m, tp in s, the
// direction the waves travel towards in degrees, relative to the vessel's heading like heading_deg.
#pragma once

#include <filesystem>
#include <vector>

#include "seacable/envelope/weather_windows.hpp"

namespace seacable::io {

/// Reads the series. Throws std::runtime_error "file:line: ..." for a missing file, a wrong header, a
/// malformed time or number, Hs or Tp not > 0, or times not increasing.
[[nodiscard]] std::vector<envelope::SeaRecord> read_hindcast_csv(const std::filesystem::path& file);

}  // namespace seacable::io

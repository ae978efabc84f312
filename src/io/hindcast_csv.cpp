// SPDX-License-Identifier: MIT
// The hindcast CSV reader.
#include "seacable/io/hindcast_csv.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace seacable::io {
namespace {

/// Days from 1970-01-01 to a civil date (Howard Hinnant's days_from_civil, proleptic Gregorian).
std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

std::vector<envelope::SeaRecord> read_hindcast_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the hindcast file");
  const auto fail = [&](std::size_t line, const std::string& message) {
    throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + message);
  };
  std::vector<envelope::SeaRecord> out;
  std::string text;
  std::size_t line = 0;
  bool header = false;
  while (std::getline(in, text)) {
    ++line;
    const auto t = trim(text);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream s(t);
    for (std::string f; std::getline(s, f, ',');)
      fields.push_back(trim(f));
    if (!header) {
      if (fields != std::vector<std::string>{"time", "hs", "tp", "direction_deg"})
        fail(line, "expected the header time,hs,tp,direction_deg");
      header = true;
      continue;
    }
    if (fields.size() != 4)
      fail(line, "expected 4 fields (time,hs,tp,direction_deg), found " + std::to_string(fields.size()));
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, se = 0, used = 0;
    const char* time = fields[0].c_str();
    const int n = std::sscanf(time, "%4d-%2d-%2dT%2d:%2d%n", &y, &mo, &d, &h, &mi, &used);
    std::string rest = n == 5 ? std::string(time + used) : std::string("?");
    if (rest.size() >= 3 && rest[0] == ':') {
      if (std::sscanf(rest.c_str(), ":%2d%n", &se, &used) != 1)
        rest = "?";
      else
        rest = rest.substr(static_cast<std::size_t>(used));
    }
    if (rest == "Z") rest.clear();
    if (n != 5 || !rest.empty() || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || se > 60)
      fail(line, "time '" + fields[0] + "': expected ISO 8601 UTC, YYYY-MM-DDTHH:MM[:SS][Z]");
    double values[3];
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      values[k] = std::strtod(fields[static_cast<std::size_t>(k + 1)].c_str(), &end);
      if (end == fields[static_cast<std::size_t>(k + 1)].c_str() || *end != '\0' || !std::isfinite(values[k]))
        fail(line, "'" + fields[static_cast<std::size_t>(k + 1)] + "' is not a number");
    }
    if (!(values[0] > 0 && values[1] > 0)) fail(line, "expected hs > 0 and tp > 0");
    envelope::SeaRecord r;
    r.time =
        static_cast<double>(days_from_civil(y, static_cast<unsigned>(mo), static_cast<unsigned>(d)) * 86400 +
                            h * 3600 + mi * 60 + se);
    r.month = mo;
    r.hs = values[0], r.tp = values[1], r.heading = values[2] * std::numbers::pi / 180.0;
    if (!out.empty() && !(r.time > out.back().time)) fail(line, "times must increase");
    out.push_back(r);
  }
  if (!header) fail(line, "expected the header time,hs,tp,direction_deg");
  return out;
}

}  // namespace seacable::io

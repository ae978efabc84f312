// SPDX-License-Identifier: MIT
// Reading an RAO table from CSV and converting other tools' conventions to this program's.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "csv_rows.hpp"
#include "seacable/vessel/rao_table.hpp"

namespace seacable::vessel {

RaoTable read_rao_csv(const std::filesystem::path& file, model::RaoPhase phase, model::RaoHeading heading,
                      model::RaoRotationUnit rotation_unit) {
  const std::vector<std::string> columns = {
      "omega",       "heading",  "surge_amp",  "surge_phase", "sway_amp",    "sway_phase", "heave_amp",
      "heave_phase", "roll_amp", "roll_phase", "pitch_amp",   "pitch_phase", "yaw_amp",    "yaw_phase"};
  const auto rows = detail::read_numeric_csv(file, columns);
  const double degree = std::numbers::pi / 180.0;
  const double rotation_scale = rotation_unit == model::RaoRotationUnit::degrees ? degree : 1.0;
  const double phase_sign = phase == model::RaoPhase::lead ? 1.0 : -1.0;
  // Keyed by heading in whole micro-degrees so that 0 and 360, or -90 and 270, are one heading.
  std::map<std::int64_t, std::map<double, std::pair<std::size_t, Rao6>>> grid;
  for (const auto& r : rows) {
    const double omega = r.values[0];
    if (!(omega > 0.0)) throw std::runtime_error(detail::at_line(file, r.line, "omega must be > 0 rad/s"));
    double h = r.values[1] + (heading == model::RaoHeading::from ? 180.0 : 0.0);
    h = std::fmod(h, 360.0);
    if (h < 0.0) h += 360.0;
    auto key = static_cast<std::int64_t>(std::llround(h * 1e6));
    if (key == 360'000'000) key = 0;
    Rao6 rao;
    for (std::size_t k = 0; k < 6; ++k) {
      const double amplitude = r.values[2 + 2 * k] * (k >= 3 ? rotation_scale : 1.0);
      if (amplitude < 0.0)
        throw std::runtime_error(detail::at_line(file, r.line, columns[2 + 2 * k] + " must be >= 0"));
      rao[k] = std::polar(amplitude, phase_sign * r.values[3 + 2 * k] * degree);
    }
    auto& row = grid[key];
    if (!row.emplace(omega, std::make_pair(r.line, rao)).second)
      throw std::runtime_error(detail::at_line(file, r.line, "a second row for this omega and heading"));
  }
  std::vector<double> omegas;
  for (const auto& [w, v] : grid.begin()->second)
    omegas.push_back(w);
  std::vector<double> headings;
  std::vector<Rao6> values;
  for (const auto& [key, row] : grid) {
    std::vector<double> these;
    for (const auto& [w, v] : row)
      these.push_back(w);
    if (these != omegas)
      throw std::runtime_error(detail::at_line(file, row.begin()->second.first,
                                               "every heading must list the same frequencies (a full grid)"));
    headings.push_back(static_cast<double>(key) * 1e-6 * degree);
    for (const auto& [w, v] : row)
      values.push_back(v.second);
  }
  return RaoTable(std::move(omegas), std::move(headings), std::move(values));
}

}  // namespace seacable::vessel

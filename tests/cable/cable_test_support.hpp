// SPDX-License-Identifier: MIT
// Small builders and probes shared by the cable model's validation tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "seacable/cable/cable_system.hpp"
#include "seacable/cable/integrator.hpp"
#include "seacable/model/model.hpp"

namespace seacable::testing {

/// A steel-like wire line type (seed-000 Ch.3 Ex.5 wire: d 0.047 m, 7.2 kg/m, EA 1.57e7 N), no drag.
inline model::LineType wire(double cd_normal = 0.0, double cd_tangential = 0.0) {
  return {.name = "wire",
          .diameter = 0.047,
          .mass_per_length = 7.2,
          .ea = 1.57e7,
          .mbl = 1.5e6,
          .cd_normal = cd_normal,
          .cd_tangential = cd_tangential,
          .ca_normal = 0.0};
}

/// A horizontal string between two fixed points in air (z = +10 m), weightless, pre-strained by the ratio
/// of its span to its unstretched length.
inline model::Model taut_string(double span, double unstretched, std::int64_t segments) {
  model::Model m;
  m.environment.water_depth = 100.0;
  m.environment.gravity = 0.0;
  m.line_types.push_back(wire());
  m.points.push_back({.name = "a", .kind = model::PointKind::fixed, .position = {0, 0, 10}});
  m.points.push_back({.name = "b", .kind = model::PointKind::fixed, .position = {span, 0, 10}});
  m.lines.push_back({.name = "string",
                     .line_type = "wire",
                     .end_a = "a",
                     .end_b = "b",
                     .length = unstretched,
                     .segments = segments});
  return m;
}

/// Times of upward zero crossings of a sampled signal, by linear interpolation. A crossing counts only
/// after the signal has been below -10 % of its largest magnitude since the last one, so that small
/// high-frequency ripple (axial vibration riding on a transverse mode) is not counted as extra cycles.
inline std::vector<double> upward_crossings(const std::vector<double>& t, const std::vector<double>& y) {
  double peak = 0.0;
  for (const double v : y)
    peak = std::max(peak, std::abs(v));
  std::vector<double> out;
  bool armed = false;
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (y[i] < -0.1 * peak) armed = true;
    if (armed && y[i - 1] < 0.0 && y[i] >= 0.0) {
      out.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]));
      armed = false;
    }
  }
  return out;
}

/// Mean frequency [rad/s] from the first to the last upward crossing.
inline double crossing_frequency(const std::vector<double>& t, const std::vector<double>& y) {
  const auto c = upward_crossings(t, y);
  if (c.size() < 2) return 0.0;
  return 2.0 * 3.14159265358979323846 * static_cast<double>(c.size() - 1) / (c.back() - c.front());
}

}  // namespace seacable::testing

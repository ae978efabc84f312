// SPDX-License-Identifier: MIT
// The buoy variants of Mavrakos & Chatjigeorgiou (1997), Table 2, built from studies/mavrakos_buoys_fd.toml,
// and the frequency-domain sweep of their top tension amplitude per metre of fairlead motion along the static
// tangent (the paper's Figs 3-9). Shared by bench/bench_frequency and tests/frequency/test_mavrakos.cpp.
#pragma once

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "seacable/frequency/harmonic_response.hpp"
#include "seacable/model/model.hpp"

namespace seacable::mavrakos {

/// Table 2: mass, added mass [kg], net buoyancy [% of the line's 2.31 MN wet weight], diameter [m].
struct BuoyType {
  const char* name;
  double mass, added_mass, net_buoyancy_percent, diameter;
};
inline constexpr BuoyType table2[] = {{"I", 29651, 73694, 50.00, 6.50},   {"II", 33508, 57963, 35.00, 6.00},
                                      {"III", 19991, 33543, 20.00, 5.00}, {"IV", 8218, 33543, 25.00, 5.00},
                                      {"V", 25878, 33543, 17.50, 5.00},   {"VI", 43538, 33543, 10.00, 5.00},
                                      {"VII", 27840, 33543, 16.67, 5.00}, {"VIII", 39614, 33543, 11.67, 5.00},
                                      {"IX", 51387, 33543, 6.67, 5.00}};

struct Variant {
  std::string label;
  int type = -1;                    ///< index in table2, -1: no buoy
  std::vector<double> arc_lengths;  ///< m from the anchor
  double total_net_buoyancy = 0.0;  ///< %
};

/// No buoy; one buoy at 2450 m (Fig. 3); two at 2100 and 2850 m (Figs 6b, 11); three at 2100, 2450, 2850 m
/// (Fig. 9); each at 20, 35 and 50 % total net buoyancy.
inline std::vector<Variant> variants() {
  std::vector<Variant> v{{"no buoy", -1, {}, 0.0}};
  const std::vector<std::vector<double>> places{{2450}, {2100, 2850}, {2100, 2450, 2850}};
  const int types[3][3] = {{2, 1, 0}, {5, 4, 3}, {8, 7, 6}};  // 20, 35, 50 % for 1, 2, 3 buoys
  for (int n = 0; n < 3; ++n)
    for (int k = 0; k < 3; ++k) {
      const BuoyType& b = table2[types[n][k]];
      v.push_back({std::to_string(n + 1) + " x " + b.name, types[n][k], places[static_cast<std::size_t>(n)],
                   b.net_buoyancy_percent * (n + 1)});
    }
  return v;
}

/// The model of `variant`: the study file's line with the variant's buoys in place of its own.
inline model::Model with_buoys(model::Model m, const Variant& variant) {
  m.buoys.clear();
  if (variant.type < 0) return m;
  const BuoyType& b = table2[variant.type];
  const double r = 0.5 * b.diameter;
  for (const double s : variant.arc_lengths)
    m.buoys.push_back({.name = "buoy_" + std::to_string(static_cast<int>(s)),
                       .line = m.lines.front().name,
                       .arc_length = s,
                       .mass = b.mass,
                       .volume = 4.0 / 3.0 * std::numbers::pi * r * r * r,
                       .added_mass = b.added_mass,
                       .drag_area = std::numbers::pi * r * r,
                       .cd = 0.8});
  return m;
}

/// |top tension amplitude| per metre of fairlead (point `fairlead`) motion along the static top tangent
/// [N/m], at each omega [rad/s].
inline std::vector<double> top_tension_sweep(const frequency::LinearModel& lm, int fairlead,
                                             const std::vector<double>& omega, double amplitude = 1.0) {
  const auto& d = lm.discretisation;
  const cable::Segment& top = d.segments[static_cast<std::size_t>(d.line_segments.front().back())];
  const Eigen::Vector3d tangent = (lm.positions.col(top.b) - lm.positions.col(top.a)).normalized();
  frequency::HarmonicSolver solver(lm);
  std::vector<double> out;
  for (const double w : omega) {
    const auto r = solver.solve(w, {{fairlead, (amplitude * tangent).cast<std::complex<double>>()}});
    out.push_back(std::abs(r.top_tension) / amplitude);
  }
  return out;
}

}  // namespace seacable::mavrakos

// SPDX-License-Identifier: MIT
// Reference solution: static tension and elongation of a vertical line hanging a payload in still water.
#pragma once

// A line of unstretched length L and wet weight w per unstretched metre hangs a payload of wet weight W_p.
// With s the unstretched arc length up from the payload, vertical equilibrium of the part below s gives
//   T(s) = W_p + w s,
// and the stretched distance from the payload up to s is the integral of 1 + strain(T) over [0, s]; the
// weight per unstretched metre is unchanged by the stretch. For a linear line, strain = T / EA and
//   elongation = (W_p L + w L^2 / 2) / EA,
// S. Timoshenko, "Strength of Materials", Part I, 3rd ed., Van Nostrand (1955), the bar in tension under
// its own weight and an end load.
// For a tabulated (strain, tension) curve the strain is piecewise linear in T, hence in s: the integral
// is the trapezoidal rule on the pieces between the curve's breakpoints, exactly. The curve follows
// seacable's line type: from (0, 0), strain and tension increasing, extrapolated with its last slope.
// A lumped chain whose bottom node carries half a segment's weight has segment tensions T at the segment
// midpoints, so its static elongation is exact for a linear line (midpoint rule on a linear integrand).

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

namespace seacable::reference {

/// A point (strain, tension [N]) of a tabulated axial stiffness curve.
using StrainTensionPoint = std::array<double, 2>;

/// Tension T(s) = W_p + w s [N] at unstretched height s [m] above the payload.
[[nodiscard]] inline double hanging_tension(double s, double payload_wet_weight, double weight_per_length) {
  return payload_wet_weight + weight_per_length * s;
}

/// Elongation [m] of the linear line: (W_p L + w L^2 / 2) / EA. Needs T >= 0 along the line.
[[nodiscard]] inline double hanging_elongation(double length, double payload_wet_weight,
                                               double weight_per_length, double ea) {
  if (!(length > 0.0 && ea > 0.0 && payload_wet_weight >= 0.0 &&
        hanging_tension(length, payload_wet_weight, weight_per_length) >= 0.0))
    throw std::domain_error("hanging_elongation: need L, EA > 0 and a tension >= 0 along the line");
  return (payload_wet_weight * length + 0.5 * weight_per_length * length * length) / ea;
}

/// Strain of the tabulated curve at tension >= 0 [N], by linear interpolation (last slope beyond the end).
[[nodiscard]] inline double strain_at_tension(std::span<const StrainTensionPoint> curve, double tension) {
  if (curve.size() < 2 || curve[0][0] != 0.0 || curve[0][1] != 0.0 || tension < 0.0)
    throw std::domain_error("strain_at_tension: need a curve of >= 2 points from (0, 0) and tension >= 0");
  std::size_t i = 1;
  while (i + 1 < curve.size() && curve[i][1] < tension)
    ++i;
  const auto [e0, t0] = curve[i - 1];
  const auto [e1, t1] = curve[i];
  return e0 + (tension - t0) * (e1 - e0) / (t1 - t0);
}

/// Elongation [m] of a line with the tabulated curve: the exact integral of strain(W_p + w s) over [0, L].
[[nodiscard]] inline double hanging_elongation_tabulated(std::span<const StrainTensionPoint> curve,
                                                         double length, double payload_wet_weight,
                                                         double weight_per_length) {
  const double w = weight_per_length, tp = payload_wet_weight;
  if (!(length > 0.0 && tp >= 0.0 && hanging_tension(length, tp, w) >= 0.0))
    throw std::domain_error("hanging_elongation_tabulated: need L > 0 and a tension >= 0 along the line");
  std::vector<double> s{0.0, length};  // the pieces: where T(s) crosses a breakpoint of the curve
  if (w != 0.0)
    for (const auto& point : curve) {
      const double sk = (point[1] - tp) / w;
      if (sk > 0.0 && sk < length) s.push_back(sk);
    }
  std::sort(s.begin(), s.end());
  double elongation = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k)
    elongation += 0.5 * (s[k] - s[k - 1]) *
                  (strain_at_tension(curve, hanging_tension(s[k - 1], tp, w)) +
                   strain_at_tension(curve, hanging_tension(s[k], tp, w)));
  return elongation;
}

}  // namespace seacable::reference

// SPDX-License-Identifier: MIT
// Workability from a scatter diagram.
#include "seacable/envelope/workability.hpp"

#include <algorithm>
#include <cmath>

namespace seacable::envelope {
namespace {

double cell_limit(std::span<const CellLimit> cells, std::int64_t design, std::size_t heading,
                  std::size_t tp) {
  for (const auto& c : cells)
    if (c.design == design && c.heading_index == static_cast<std::int64_t>(heading) &&
        c.tp_index == static_cast<std::int64_t>(tp))
      return std::isfinite(c.last_pass) ? c.last_pass : 0.0;
  return 0.0;
}

}  // namespace

double limit_at(const Envelope& e, std::span<const CellLimit> cells, std::int64_t design, std::size_t heading,
                double tp) {
  // The envelope's periods in order, with their indices.
  std::vector<std::pair<double, std::size_t>> periods;
  for (std::size_t i = 0; i < e.tp.size(); ++i)
    periods.emplace_back(e.tp[i], i);
  std::sort(periods.begin(), periods.end());
  constexpr double same = 1e-9;  // s: a scatter period written as the envelope's
  if (periods.empty() || tp < periods.front().first - same || tp > periods.back().first + same) return 0.0;
  for (std::size_t k = 0; k < periods.size(); ++k) {
    if (std::abs(tp - periods[k].first) <= same) return cell_limit(cells, design, heading, periods[k].second);
    if (k + 1 < periods.size() && tp < periods[k + 1].first)
      return std::min(cell_limit(cells, design, heading, periods[k].second),
                      cell_limit(cells, design, heading, periods[k + 1].second));
  }
  return 0.0;
}

double limit_for_heading(const Envelope& e, std::span<const CellLimit> cells, std::int64_t design,
                         double heading, double tp) {
  constexpr double turn = 2 * 3.14159265358979323846;
  const auto wrap = [](double a) { return a - turn * std::floor(a / turn); };
  const double h = wrap(heading);
  std::vector<std::pair<double, std::size_t>> around;
  for (std::size_t i = 0; i < e.headings.size(); ++i)
    around.emplace_back(wrap(e.headings[i]), i);
  if (around.empty()) return 0.0;
  std::sort(around.begin(), around.end());
  for (const auto& [a, i] : around)
    if (std::abs(a - h) < 1e-9 || std::abs(std::abs(a - h) - turn) < 1e-9)
      return limit_at(e, cells, design, i, tp);
  // The neighbours on either side, the last and the first joined around the circle.
  std::size_t above = 0;
  while (above < around.size() && around[above].first < h)
    ++above;
  const auto& next = around[above % around.size()];
  const auto& previous = around[(above + around.size() - 1) % around.size()];
  return std::min(limit_at(e, cells, design, previous.second, tp),
                  limit_at(e, cells, design, next.second, tp));
}

double workability(const Envelope& e, std::span<const CellLimit> cells, std::int64_t design,
                   const ScatterDiagram& scatter) {
  // A limit is a level of the search: Hs written as that level counts as inside.
  constexpr double level = 1e-9;
  double total = 0.0, workable = 0.0;
  if (scatter.heading_distribution.empty()) {
    for (const auto& r : scatter.rows) {
      total += r.probability;
      if (r.hs <= limit_at(e, cells, design, scatter.heading_index, r.tp) + level) workable += r.probability;
    }
  } else {
    // Heading independent of (Hs, Tp): P(Hs, Tp, heading) = P(Hs, Tp) x P(heading).
    for (const auto& h : scatter.heading_distribution)
      for (const auto& r : scatter.rows) {
        const double p = h.probability * r.probability;
        total += p;
        if (r.hs <= limit_for_heading(e, cells, design, h.heading, r.tp) + level) workable += p;
      }
  }
  return total > 0 ? workable / total : statistics_detail::nan;
}

}  // namespace seacable::envelope

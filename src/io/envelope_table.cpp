// SPDX-License-Identifier: MIT
// The /envelope group read back: the limiting-Hs table an engineer hands to a warranty surveyor, and CSV.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "envelope_rows.hpp"
#include "seacable/io/envelope_results.hpp"
#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/text_format.hpp"

namespace seacable::io {
namespace {

using detail::limit_type;
using detail::LimitRow;
using detail::window_type;
using detail::WindowRow;

std::string right(const std::string& text, int width) {
  char out[64];
  std::snprintf(out, sizeof out, "%*s", width, text.c_str());
  return out;
}

const LimitRow* find_limit(const std::vector<LimitRow>& limits, std::int64_t design, std::size_t tp,
                           std::size_t heading) {
  for (const auto& l : limits)
    if (l.design == design && l.tp_index == static_cast<std::int64_t>(tp) &&
        l.heading_index == static_cast<std::int64_t>(heading))
      return &l;
  return nullptr;
}

/// What the file holds besides the limits: read once, printed per design.
struct TableContext {
  std::vector<double> tp, headings;
  double hs_min = 0, hs_max = 0;
  std::vector<LimitRow> limits;
  std::vector<double> workability;
  double workability_heading = NAN;  ///< deg; NaN with a heading distribution
  std::size_t distribution_headings = 0;
  std::vector<WindowRow> windows;
  std::string hindcast;
  double operation = 0, contingency = 0;  ///< s, of the weather windows
  bool alpha = false;
  double reference_period = NAN;  ///< s, of the alpha factor
};

/// The header row of a grid: Tp rows x heading columns of `width` characters.
void print_grid_header(const TableContext& c, int width, std::ostream& out) {
  out << "  Tp s \\ heading deg";
  for (double h : c.headings)
    out << right(format_number(h * 180.0 / std::numbers::pi, "%.0f"), width);
  out << "\n";
}

/// The design limits OP_LIM with their governing criteria and marks; sets the flags of the marks seen.
void print_design_grid(const TableContext& c, std::int64_t d, bool& undecided, bool& non_monotone,
                       std::ostream& out) {
  print_grid_header(c, 12, out);
  for (std::size_t t = 0; t < c.tp.size(); ++t) {
    out << format_number(c.tp[t], "  %17.1f");
    for (std::size_t h = 0; h < c.headings.size(); ++h) {
      std::string text = "?";
      if (const auto* l = find_limit(c.limits, d, t, h)) {
        if (std::isnan(l->last_pass))
          text = "<" + format_number(c.hs_min, "%.2f");
        else if (std::isnan(l->first_fail))
          text = ">=" + format_number(l->last_pass, "%.2f");
        else
          text = format_number(l->last_pass, "%.2f");
        if (l->governing >= 0) text += " " + std::string(1, static_cast<char>('a' + l->governing));
        if (l->undecided) text += "?", undecided = true;
        if (l->non_monotone) text += "!", non_monotone = true;
      }
      out << right(text, 12);
    }
    out << "\n";
  }
}

/// The forecast limits OP_WF = alpha x OP_LIM, each with its alpha.
void print_forecast_grid(const TableContext& c, std::int64_t d, std::ostream& out) {
  out << "  forecast limit OP_WF = alpha x OP_LIM [m] (DNV-ST-N001, T_R = "
      << format_number(c.reference_period / 3600, "%g") << " h; alpha in brackets):\n";
  print_grid_header(c, 15, out);
  for (std::size_t t = 0; t < c.tp.size(); ++t) {
    out << format_number(c.tp[t], "  %17.1f");
    for (std::size_t h = 0; h < c.headings.size(); ++h) {
      std::string text = "?";
      if (const auto* l = find_limit(c.limits, d, t, h)) {
        if (std::isnan(l->forecast_hs))
          text = "-";
        else
          text = (std::isnan(l->first_fail) ? ">=" : "") + format_number(l->forecast_hs, "%.2f") + " (" +
                 format_number(l->alpha, "%.2f") + ")";
      }
      out << right(text, 15);
    }
    out << "\n";
  }
}

/// The weather windows by the month of the start: one row per month, per design its share of start
/// times with a window and the mean and P90 wait.
void print_windows_by_month(const TableContext& c, std::int64_t designs, std::ostream& out) {
  static const char* const names[] = {"all", "Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                      "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  out << "\n  weather windows by month of the start (" << c.hindcast << ", "
      << format_number(c.operation / 3600, "%g") << " h + " << format_number(c.contingency / 3600, "%g")
      << " h contingency): per design, the start times, the share with a window, the mean and P90 wait\n"
      << "       ";
  for (std::int64_t d = 0; d < designs; ++d) {
    std::string name = "  design " + std::to_string(d);
    if (d + 1 < designs) name.resize(34, ' ');
    out << name;
  }
  out << "\n  month";
  for (std::int64_t d = 0; d < designs; ++d)
    out << right("starts", 8) << right("window %", 10) << right("mean h", 8) << right("P90 h", 8);
  out << "\n";
  for (int month = 0; month <= 12; ++month) {
    bool any = false;
    std::string line = "  " + right(names[month], 5);
    for (std::int64_t d = 0; d < designs; ++d) {
      const WindowRow* w = nullptr;
      for (const auto& row : c.windows)
        if (row.design == d && row.month == month) w = &row;
      if (w == nullptr) {
        line += right("-", 8) + right("", 26);
        continue;
      }
      any = true;
      line += right(std::to_string(w->starts), 8) +
              right(format_number(100 * w->share_with_window, "%.1f"), 10) +
              right(std::isnan(w->mean_wait) ? "-" : format_number(w->mean_wait / 3600, "%.1f"), 8) +
              right(std::isnan(w->p90_wait) ? "-" : format_number(w->p90_wait / 3600, "%.1f"), 8);
    }
    if (any) out << line << "\n";
  }
}

TableContext read_context(const hdf5::Group& g) {
  TableContext c;
  c.tp = g.doubles_attribute("tp");
  c.headings = g.doubles_attribute("headings");
  c.hs_min = g.double_attribute("hs_min"), c.hs_max = g.double_attribute("hs_max");
  c.limits = g.open_row_table("limits", limit_type()).read_all();
  if (g.contains("workability")) {
    const auto w = g.open_row_matrix("workability");
    c.workability = w.read(0, w.rows());
    if (g.contains("heading_distribution"))
      c.distribution_headings = static_cast<std::size_t>(g.open_row_matrix("heading_distribution").rows());
    else
      c.workability_heading = g.double_attribute("workability_heading") * 180.0 / std::numbers::pi;
  }
  if (g.contains("windows")) {
    c.windows = g.open_row_table("windows", window_type()).read_all();
    c.hindcast = g.string_attribute("hindcast");
    c.operation = g.double_attribute("operation");
    c.contingency = g.double_attribute("contingency");
  }
  c.alpha = g.has_attribute("alpha_operation");
  if (c.alpha)
    c.reference_period = g.double_attribute("alpha_operation") + g.double_attribute("alpha_contingency");
  return c;
}

}  // namespace

void print_envelope_table(const std::filesystem::path& results, std::ostream& out) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  const auto g = file.open_group("envelope");
  const auto c = read_context(g);
  const auto criteria = g.strings_attribute("criteria");
  const auto factors =
      g.has_attribute("factors") ? g.strings_attribute("factors") : std::vector<std::string>{};
  const std::int64_t designs = g.int_attribute("designs");
  const auto design_values = g.open_row_matrix("design_values");
  out << "envelope \"" << g.string_attribute("name") << "\" (" << results.string() << "): limiting Hs [m] at "
      << format_number(100 * g.double_attribute("confidence"), "%g") << " % confidence, Hs "
      << format_number(c.hs_min, "%g") << " to " << format_number(c.hs_max, "%g") << " m in steps of "
      << format_number(g.double_attribute("hs_step"), "%g") << " m; " << g.int_attribute("runs")
      << " runs in " << g.int_attribute("rounds") << " rounds"
      << (g.int_attribute("complete") ? "" : " (INCOMPLETE: stopped)") << "\n";
  bool any_undecided = false, any_non_monotone = false;
  for (std::int64_t d = 0; d < designs; ++d) {
    out << "\n  design " << d;
    if (!factors.empty()) {
      const auto v = design_values.read(static_cast<std::uint64_t>(d), 1);
      out << " (";
      for (std::size_t k = 0; k < factors.size(); ++k)
        out << (k ? ", " : "") << factors[k] << " = " << format_number(v[k], "%g");
      out << ")";
    }
    out << "\n";
    print_design_grid(c, d, any_undecided, any_non_monotone, out);
    if (c.alpha) print_forecast_grid(c, d, out);
    for (const auto& w : c.windows)
      if (w.design == d && w.month == 0)
        out << "  weather windows (" << c.hindcast << ", " << format_number(c.operation / 3600, "%g")
            << " h + " << format_number(c.contingency / 3600, "%g")
            << " h contingency): " << format_number(100 * w.share_with_window, "%.1f")
            << " % of start times have one; wait mean " << format_number(w.mean_wait / 3600, "%.1f")
            << " h, P90 " << format_number(w.p90_wait / 3600, "%.1f") << " h"
            << (w.censored ? " (some starts see none)" : "") << "\n";
    if (!c.workability.empty()) {
      out << "  workable at the site (scatter diagram, ";
      if (c.distribution_headings > 0)
        out << c.distribution_headings << " wave headings by their distribution";
      else
        out << "waves heading " << format_number(c.workability_heading, "%.0f") << " deg";
      out << "): " << format_number(100 * c.workability[static_cast<std::size_t>(d)], "%.1f")
          << " % of the time\n";
    }
  }
  out << "\n  governing criterion (the one failing at the first failing Hs):\n";
  for (std::size_t k = 0; k < criteria.size(); ++k)
    out << "    " << static_cast<char>('a' + k) << "  " << criteria[k] << "\n";
  out << "  each limit is the last passing Hs level; /envelope/limits has it with the first failing one\n";
  if (any_undecided)
    out << "  ? the first failing Hs was still undecided at max_realisations (not shown to pass)\n";
  if (any_non_monotone)
    out << "  ! not monotone in Hs: a lower Hs failed, or a statistic clearly fell, where a higher Hs "
           "passed\n";
  if (c.alpha)
    out << "  OP_LIM: the design limit above; OP_WF: the forecast Hs below which the operation may start "
           "(- where OP_LIM is below the range)\n";
  if (!c.windows.empty()) print_windows_by_month(c, designs, out);
}

void write_envelope_csv(const std::filesystem::path& results, std::ostream& out) {
  const auto file = hdf5::File::open(results, hdf5::File::Access::read_only);
  const auto g = file.open_group("envelope");
  const auto criteria = g.strings_attribute("criteria");
  const auto factors =
      g.has_attribute("factors") ? g.strings_attribute("factors") : std::vector<std::string>{};
  const auto limits = g.open_row_table("limits", limit_type()).read_all();
  const auto design_values = g.open_row_matrix("design_values");
  const auto csv = [](double x) { return std::isfinite(x) ? format_number(x, "%.10g") : std::string(); };
  out << "cell,design";
  for (const auto& f : factors)
    out << "," << f;
  out << ",tp,heading_deg,limit_hs,last_pass,first_fail,alpha,forecast_hs,governing,undecided,non_monotone,"
         "evaluations,runs\n";
  for (const auto& l : limits) {
    out << l.cell << "," << l.design;
    if (!factors.empty())
      for (double x : design_values.read(static_cast<std::uint64_t>(l.design), 1))
        out << "," << csv(x);
    out << "," << csv(l.tp) << "," << csv(l.heading * 180.0 / std::numbers::pi) << "," << csv(l.limit_hs)
        << "," << csv(l.last_pass) << "," << csv(l.first_fail) << "," << csv(l.alpha) << ","
        << csv(l.forecast_hs) << ","
        << (l.governing >= 0 ? "\"" + criteria.at(static_cast<std::size_t>(l.governing)) + "\""
                             : std::string())
        << "," << l.undecided << "," << l.non_monotone << "," << l.evaluations << "," << l.runs << "\n";
  }
}

}  // namespace seacable::io

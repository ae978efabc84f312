// SPDX-License-Identifier: MIT
// An operability envelope as input values: the cells (peak period x wave heading) searched, the Hs range
// and resolution, the acceptance criteria and the realisations per sea state (docs/envelope.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace seacable::envelope {

/// The figure of a criterion, computed over the realisations of one sea state.
enum class Statistic {
  mpm,         ///< Gumbel most probable maximum of the per-run values (bootstrap interval)
  p90,         ///< Gumbel 90 % non-exceedance value (bootstrap interval)
  mean,        ///< sample mean (Student-t interval)
  max,         ///< largest value (no interval: decided on the value)
  percentile,  ///< type-7 percentile at `level` (no interval: decided on the value)
  probability  ///< share of runs with the `event` (Clopper-Pearson interval)
};

/// Events of a run whose probability a criterion bounds.
enum class Event {
  slack,    ///< some segment went slack (slack_time_fraction > 0)
  snap,     ///< a line re-tensioned after slack (snap_count > 0)
  end_stop  ///< the compensator hit an end stop (compensator_end_stop_hits > 0)
};

/// Which side of the limit is acceptable.
enum class Requirement {
  at_most,  ///< the statistic must not exceed the limit (tensions, motions, probabilities)
  at_least  ///< the statistic must not fall below it (a minimum tension: DNV-RP-H103's slack rule)
};

struct Criterion {
  std::string metric{};  ///< a run metric name (not used by probability)
  Statistic statistic = Statistic::mpm;
  double level = std::numeric_limits<double>::quiet_NaN();  ///< percentile level in [0, 100]
  Event event = Event::slack;                               ///< for probability
  Requirement requirement = Requirement::at_most;
  /// The limit; with `of`, a fraction of that model value (per design variant), else in the metric's unit.
  double limit = 0.0;
  std::string of{};      ///< a key path of the model, e.g. "line_types[wire].mbl"; empty: absolute limit
  std::size_t line = 0;  ///< where the criterion is declared, for messages
};

/// A site's scatter diagram, for the share of time the operation is workable.
struct ScatterDiagram {
  struct Row {
    double hs = 0.0, tp = 0.0, probability = 0.0;  ///< m, s, 1
  };
  /// One heading of the site's heading distribution and its probability.
  struct HeadingShare {
    double heading = 0.0, probability = 0.0;  ///< rad (any, not only the envelope's), 1
  };
  std::vector<Row> rows{};
  std::size_t heading_index = 0;  ///< the envelope heading the sea comes from at the site
  /// When not empty, the headings of the seas with their probabilities, taken independent of Hs and Tp
  /// (the rows are the site's all-heading scatter diagram); heading_index is then not used.
  std::vector<HeadingShare> heading_distribution{};
};

/// DNV-ST-N001's alpha factor as a user table (the standard's own cannot be shipped): the forecast
/// limit OP_WF = alpha x OP_LIM, with OP_LIM the design limit (the envelope's limiting Hs) and alpha read
/// at the operation's reference period T_R = T_POP + T_C and at OP_LIM (docs/envelope.md, Alpha factor).
struct AlphaTable {
  std::vector<double> reference_periods{};   ///< s, increasing: row k holds for T_R below periods[k]
  std::vector<double> hs_bands{};            ///< m, increasing: column j holds from hs_bands[j] to the next
  std::vector<std::vector<double>> alpha{};  ///< [row][column], each in (0, 1]
  double operation = 0.0;                    ///< s: the planned operation period T_POP
  double contingency = 0.0;                  ///< s: the contingency time T_C
};

/// A site's series of sea states, for weather windows of an operation.
struct HindcastSeries {
  std::string file{};                         ///< as written in the study file, for reports
  std::vector<double> time{};                 ///< s since 1970-01-01 UTC
  std::vector<int> month{};                   ///< 1 to 12
  std::vector<double> hs{}, tp{}, heading{};  ///< m, s, rad (direction the waves travel towards)
  double operation = 0.0;                     ///< s: the operation's duration
  double contingency = 0.0;                   ///< s: added to it for the window needed
};

struct Envelope {
  std::vector<double> tp{};                          ///< s: peak periods, the table's rows
  std::vector<double> headings{};                    ///< rad: wave headings, the table's columns
  double hs_min = 0.0, hs_max = 0.0, hs_step = 0.0;  ///< m
  std::vector<Criterion> criteria{};
  std::int64_t realisations_first = 8;       ///< realisations of a sea state at its first evaluation
  std::int64_t realisations_max = 32;        ///< at most, where a criterion's interval straddles its limit
  std::optional<ScatterDiagram> scatter{};   ///< workability: with a site's scatter diagram
  std::optional<HindcastSeries> hindcast{};  ///< weather windows: with a site's series
  std::optional<AlphaTable> alpha{};         ///< forecast limits: with an alpha factor table
};

/// The Hs levels searched: hs_min + k hs_step up to hs_max, the last one hs_max itself.
[[nodiscard]] std::vector<double> hs_levels(const Envelope& envelope);

/// A short text of a criterion for tables and messages, e.g. "top_tension_max mpm <= 0.2 x
/// line_types[w].mbl".
[[nodiscard]] std::string describe(const Criterion& criterion);

[[nodiscard]] const char* statistic_name(Statistic s) noexcept;
[[nodiscard]] const char* event_name(Event e) noexcept;

}  // namespace seacable::envelope

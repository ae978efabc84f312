// SPDX-License-Identifier: MIT
// Study file reading: the base model, the [study] table, and every design variant's model, all checked
// before anything runs, all faults reported at once.
#include "seacable/io/load_study.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "envelope_schema.hpp"
#include "model_override.hpp"
#include "model_reader.hpp"
#include "optimize_schema.hpp"
#include "seacable/envelope/alpha_factor.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/hindcast_csv.hpp"
#include "seacable/io/run_output.hpp"
#include "seacable/study/plan.hpp"
#include "study_schema.hpp"

namespace seacable::io {

struct CaseModels::Document {
  toml::table base;  ///< the file without [study]
  std::string file_name;
  std::vector<std::string> paths;  ///< one per factor
};

model::Model CaseModels::model_for(std::span<const study::FactorValue> values) const {
  toml::table document = document_->base;
  for (std::size_t i = 0; i < values.size() && i < document_->paths.size(); ++i)
    if (const auto error = detail::set_key(document, document_->paths[i], values[i])) {
      Diagnostics d;
      d.add({document_->file_name, 0, document_->paths[i], "", *error});
      throw InputError(std::move(d));
    }
  return detail::parse_model_table(document, document_->file_name);
}

std::optional<double> CaseModels::number_at(std::span<const study::FactorValue> values,
                                            const std::string& path, std::string& error) const {
  toml::table document = document_->base;
  for (std::size_t i = 0; i < values.size() && i < document_->paths.size(); ++i)
    if (const auto problem = detail::set_key(document, document_->paths[i], values[i])) {
      error = *problem;
      return std::nullopt;
    }
  return detail::number_at(document, path, error);
}

CaseModels CaseModels::with_paths(const std::vector<std::string>& extra) const {
  auto document = std::make_shared<Document>(*document_);
  document->paths.insert(document->paths.end(), extra.begin(), extra.end());
  return CaseModels(std::move(document));
}

CaseModels CaseModels::with_changes(const std::vector<std::string>& removed_buoys,
                                    const std::vector<std::string>& paths,
                                    const std::vector<study::FactorValue>& values) const {
  auto document = std::make_shared<Document>(*document_);
  detail::remove_buoys(document->base, removed_buoys);
  for (std::size_t i = 0; i < paths.size() && i < values.size(); ++i)
    if (const auto error = detail::set_key(document->base, paths[i], values[i])) {
      Diagnostics d;
      d.add({document_->file_name, 0, paths[i], "", *error});
      throw InputError(std::move(d));
    }
  return CaseModels(std::move(document));
}

std::vector<std::string> study_metric_names() {
  std::vector<std::string> names{"static_top_tension", "dynamic_amplification", "top_tension_rayleigh_mpm"};
  const auto type = run_metrics_type();  // the range below views it: it must outlive the loop
  for (const auto& m : type.layout().members())
    names.push_back(m.name);
  return names;
}

void apply_sea_state(model::Model& model, const study::SeaState& sea_state) {
  auto& spectrum = model.sea.value().spectrum.value();
  spectrum.hs = sea_state.hs;
  spectrum.tp = sea_state.tp;
  spectrum.tz.reset();
  spectrum.t1.reset();
  spectrum.heading = sea_state.heading;
}

namespace {

std::string value_text(const study::FactorValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return "\"" + *s + "\"";
  return detail::number_text(std::get<double>(v));
}

/// Collects the faults of [study] with their lines.
class StudyReader {
 public:
  StudyReader(std::string file, Diagnostics& diagnostics,
              const std::unordered_map<std::string, std::size_t>& lines)
      : file_(std::move(file)), diagnostics_(diagnostics), lines_(lines) {}

  void error(const std::string& key, const std::string& value, const std::string& message) {
    diagnostics_.add({file_, line(key), key, value, message});
  }
  [[nodiscard]] std::size_t line(std::string key) const {
    while (!key.empty()) {
      if (const auto it = lines_.find(key); it != lines_.end()) return it->second;
      const auto cut = key.find_last_of(".[");
      key = cut == std::string::npos ? "" : key.substr(0, cut);
    }
    return 1;
  }

 private:
  std::string file_;
  Diagnostics& diagnostics_;
  const std::unordered_map<std::string, std::size_t>& lines_;
};

study::Factor make_factor(const detail::FactorInput& in, study::DesignRule design, const std::string& key,
                          StudyReader& reader) {
  study::Factor f;
  f.path = in.path;
  f.line = reader.line(key);
  f.distribution = in.distribution;
  const bool sampled = design == study::DesignRule::latin_hypercube || design == study::DesignRule::sobol;
  if (!in.values.empty() && (!in.range.empty() || in.count))
    reader.error(key + ".values", "", "expected either values or range and count, not both");
  if (!in.range.empty() && in.range.size() != 2)
    reader.error(key + ".range", "", "expected [first, last], two numbers");
  if (!in.range.empty() != in.count.has_value())
    reader.error(key + (in.count ? ".count" : ".range"), "", "expected range and count together");
  if (!in.values.empty()) {
    f.values = in.values;
  } else if (in.range.size() == 2 && in.count) {
    const auto n = *in.count;
    for (std::int64_t i = 0; i < n; ++i)
      f.values.emplace_back(n == 1 ? in.range[0]
                                   : in.range[0] + (in.range[1] - in.range[0]) * static_cast<double>(i) /
                                                       static_cast<double>(n - 1));
  }
  if (sampled) {
    using study::Distribution;
    const bool uniform = f.distribution == Distribution::uniform;
    f.low = in.low.value_or(in.range.size() == 2 ? in.range[0] : NAN);
    f.high = in.high.value_or(in.range.size() == 2 ? in.range[1] : NAN);
    f.mean = in.mean.value_or(NAN);
    f.std = in.std.value_or(NAN);
    if (uniform && !(f.low < f.high))
      reader.error(key, "", "expected low < high (or range = [low, high]) for a uniform distribution");
    if (!uniform && !(std::isfinite(f.mean) && f.std > 0))
      reader.error(key, "",
                   "expected mean and std > 0 for a " +
                       std::string(f.distribution == Distribution::normal ? "normal" : "lognormal") +
                       " distribution");
    if (f.distribution == Distribution::lognormal && !(f.mean > 0))
      reader.error(key + ".mean", detail::number_text(f.mean), "expected a mean > 0 for a lognormal");
  } else if (f.values.empty() && design == study::DesignRule::grid) {
    reader.error(key, "", "expected values, or range and count, for a grid design");
  }
  return f;
}

std::vector<study::SeaState> make_sea_states(const detail::SeaStatesInput& in, const model::Model& base,
                                             StudyReader& reader) {
  const std::string key = "study.sea_states";
  std::vector<study::SeaState> out;
  if (!base.sea || !base.sea->spectrum || base.sea->spectrum->kind == model::SpectrumKind::table) {
    reader.error(
        key, "",
        "expected a [sea.spectrum] (JONSWAP, Pierson-Moskowitz or Torsethaugen) in the model for the "
        "sea states to set; its kind, gamma and spreading apply to every sea state");
    return out;
  }
  std::vector<double> headings = in.heading;
  if (headings.empty()) headings.push_back(base.sea->spectrum->heading);
  std::vector<std::array<double, 3>> rows = in.scatter;
  if (!in.scatter.empty() && (!in.hs.empty() || !in.tp.empty()))
    reader.error(key + ".scatter", "", "expected either scatter or hs and tp, not both");
  if (in.scatter.empty()) {
    if (in.hs.empty() || in.tp.empty())
      reader.error(key, "", "expected hs and tp (lists), or a scatter table");
    for (double hs : in.hs)
      for (double tp : in.tp)
        rows.push_back({hs, tp, 1.0});
  }
  for (std::size_t i = 0; i < in.scatter.size(); ++i) {
    const auto& r = in.scatter[i];
    if (!(r[0] > 0 && r[1] > 0 && r[2] >= 0 && r[2] <= 1))
      reader.error(detail::index_key(key + ".scatter", i), "",
                   "expected hs > 0, tp > 0, probability in [0, 1]");
  }
  for (const auto& r : rows)
    for (double heading : headings)
      out.push_back({r[0], r[1], heading, r[2]});
  return out;
}

/// The site of [envelope.workability]: its scatter diagram (at a heading or over a heading distribution)
/// and its hindcast series, into `e`, whose headings are known.
void add_workability(const detail::WorkabilityInput& w, envelope::Envelope& e, const std::string& directory,
                     StudyReader& reader) {
  const std::string key = "envelope.workability";
  if (w.scatter.empty() && w.hindcast.empty())
    reader.error(key, "", "expected a scatter diagram, a hindcast series, or both");
  if (!w.scatter.empty()) {
    envelope::ScatterDiagram scatter;
    for (std::size_t i = 0; i < w.scatter.size(); ++i) {
      const auto& r = w.scatter[i];
      if (!(r[0] > 0 && r[1] > 0 && r[2] >= 0))
        reader.error(detail::index_key(key + ".scatter", i), "", "expected hs > 0, tp > 0, probability >= 0");
      scatter.rows.push_back({r[0], r[1], r[2]});
    }
    if (w.heading && !w.heading_distribution.empty())
      reader.error(key + ".heading_distribution", "",
                   "expected either heading_deg or heading_distribution, not both");
    double heading_total = 0.0;
    for (std::size_t i = 0; i < w.heading_distribution.size(); ++i) {
      const auto& [heading_deg, probability] = w.heading_distribution[i];
      if (!(probability >= 0) || !(heading_deg <= 360))
        reader.error(detail::index_key(key + ".heading_distribution", i), "",
                     "expected [heading_deg in [-360, 360], probability >= 0]");
      heading_total += probability;
      scatter.heading_distribution.push_back({heading_deg * std::numbers::pi / 180.0, probability});
    }
    if (!w.heading_distribution.empty() && !(heading_total > 0))
      reader.error(key + ".heading_distribution", "", "expected probabilities that sum to more than 0");
    if (const auto h = w.heading) {
      const auto at = std::find_if(e.headings.begin(), e.headings.end(),
                                   [&](double x) { return std::abs(x - *h) < 1e-9; });
      if (at == e.headings.end())
        reader.error(key + ".heading_deg", detail::number_text(*h * 180.0 / 3.14159265358979323846),
                     "expected one of the envelope's heading_deg");
      else
        scatter.heading_index = static_cast<std::size_t>(at - e.headings.begin());
    }
    e.scatter = std::move(scatter);
  }
  if (!w.hindcast.empty()) {
    if (!(w.operation_hours > 0))
      reader.error(key + ".operation_hours", "", "expected the operation's duration (> 0 h) with a hindcast");
    envelope::HindcastSeries series;
    series.file = w.hindcast;
    series.operation = 3600.0 * w.operation_hours;
    series.contingency = 3600.0 * w.contingency_hours;
    try {
      const auto records = read_hindcast_csv(std::filesystem::path(directory) / w.hindcast);
      for (const auto& r : records) {
        series.time.push_back(r.time), series.month.push_back(r.month);
        series.hs.push_back(r.hs), series.tp.push_back(r.tp), series.heading.push_back(r.heading);
      }
      if (records.size() < 2)
        reader.error(key + ".hindcast", "\"" + w.hindcast + "\"", "expected at least two records");
    } catch (const std::exception& ex) {
      reader.error(key + ".hindcast", "\"" + w.hindcast + "\"", ex.what());
    }
    e.hindcast = std::move(series);
  }
}

envelope::AlphaTable make_alpha_table(const detail::AlphaInput& in, StudyReader& reader) {
  const std::string key = "envelope.alpha";
  envelope::AlphaTable t;
  t.operation = 3600.0 * in.operation_hours;
  t.contingency = 3600.0 * in.contingency_hours.value_or(in.operation_hours);
  t.hs_bands = in.hs_bands;
  for (std::size_t j = 1; j < t.hs_bands.size(); ++j)
    if (!(t.hs_bands[j] > t.hs_bands[j - 1]))
      reader.error(detail::index_key(key + ".hs_bands", j), detail::number_text(t.hs_bands[j]),
                   "expected Hs bands in increasing order");
  for (std::size_t k = 0; k < in.rows.size(); ++k) {
    const auto& row = in.rows[k];
    const std::string row_key = detail::index_key(key + ".rows", k);
    if (k > 0 && !(row.below_hours > in.rows[k - 1].below_hours))
      reader.error(row_key + ".below_hours", detail::number_text(row.below_hours),
                   "expected rows in increasing order of below_hours");
    if (row.alpha.size() != t.hs_bands.size())
      reader.error(row_key + ".alpha", "",
                   "expected " + std::to_string(t.hs_bands.size()) + " values, one per Hs band of " + key +
                       ".hs_bands, found " + std::to_string(row.alpha.size()));
    t.reference_periods.push_back(3600.0 * row.below_hours);
    t.alpha.push_back(row.alpha);
  }
  // DNV-ST-N001: an operation with T_R of 72 h or more is not weather-restricted; the table's last row
  // says where this one ends. Beyond it no alpha applies, which is an input fault, not a NaN in a table.
  if (!in.rows.empty() && !(envelope::reference_period(t) < t.reference_periods.back()))
    reader.error(key + ".operation_hours", detail::number_text(in.operation_hours),
                 "expected a reference period T_R = operation_hours + contingency_hours (" +
                     detail::number_text(envelope::reference_period(t) / 3600.0) +
                     " h) below the last row's below_hours (" +
                     detail::number_text(in.rows.back().below_hours) +
                     " h): the table gives no alpha for it");
  return t;
}

envelope::Envelope make_envelope(const detail::EnvelopeTable& in, const model::Model& base,
                                 const toml::table& root, const toml::table& table,
                                 const std::string& directory, StudyReader& reader) {
  envelope::Envelope e;
  e.tp = in.tp;
  e.headings = in.heading;
  e.realisations_first = in.realisations;
  e.realisations_max = in.max_realisations;
  e.hs_step = in.hs_step;
  if (in.hs_range.size() != 2 || !(in.hs_range[0] < in.hs_range[1]))
    reader.error("envelope.hs_range", "", "expected [lowest, highest] with lowest < highest");
  else
    e.hs_min = in.hs_range[0], e.hs_max = in.hs_range[1];
  if (in.max_realisations < in.realisations)
    reader.error("envelope.max_realisations", std::to_string(in.max_realisations),
                 "expected at least realisations (" + std::to_string(in.realisations) + ")");
  if (!base.sea || !base.sea->spectrum || base.sea->spectrum->kind == model::SpectrumKind::table)
    reader.error(
        "envelope", "",
        "expected a [sea.spectrum] (JONSWAP, Pierson-Moskowitz or Torsethaugen) in the model for the "
        "envelope's sea states to set; its kind, gamma and spreading apply to every sea state");
  else if (e.headings.empty())
    e.headings.push_back(base.sea->spectrum->heading);
  const auto names = study_metric_names();
  for (std::size_t i = 0; i < in.criteria.size(); ++i) {
    const auto& c = in.criteria[i];
    const std::string key = detail::index_key("envelope.criteria", i);
    envelope::Criterion out;
    out.metric = c.metric, out.statistic = c.statistic, out.level = c.level.value_or(NAN);
    out.event = c.event, out.requirement = c.requirement, out.limit = c.limit, out.of = c.of;
    out.line = reader.line(key);
    if (const auto* limit = table.at_path("criteria[" + std::to_string(i) + "].limit").node())
      out.line = detail::line_of(*limit);
    if (c.statistic != envelope::Statistic::probability) {
      if (c.metric.empty()) {
        reader.error(
            key + ".metric", "",
            "expected a run metric for statistic " + std::string(envelope::statistic_name(c.statistic)));
      } else if (std::find(names.begin(), names.end(), c.metric) == names.end()) {
        std::string message = "unknown metric";
        if (const auto guess = model::nearest(c.metric, names))
          message += "; did you mean \"" + *guess + "\"?";
        reader.error(key + ".metric", "\"" + c.metric + "\"", message);
      }
    }
    if (c.statistic == envelope::Statistic::percentile && !c.level)
      reader.error(key + ".level", "", "expected a level in [0, 100] for statistic percentile");
    if (!c.of.empty())
      if (const auto error = detail::check_key_path(root, c.of))
        reader.error(key + ".of", "\"" + c.of + "\"", *error);
    e.criteria.push_back(out);
  }
  if (in.workability) add_workability(*in.workability, e, directory, reader);
  if (in.alpha) e.alpha = make_alpha_table(*in.alpha, reader);
  return e;
}

}  // namespace

StudyInput parse_study(const std::string& text, const std::string& file_name) {
  toml::table root = detail::parse_toml(text, file_name);
  const toml::node* study_node = root.get("study");
  Diagnostics diagnostics;
  if (study_node == nullptr || !study_node->is_table()) {
    diagnostics.add({file_name, 1, "study", "",
                     "expected a [study] table: the file is a model; run it with `seacable simulate`, or add "
                     "[study] (docs/input-format.md, Studies)"});
    throw InputError(std::move(diagnostics));
  }
  // Moved, not copied: a toml++ copy keeps no source lines, and messages need them.
  const toml::table study_table = std::move(*root.get("study")->as_table());
  root.erase("study");
  std::optional<toml::table> envelope_table;
  if (auto* node = root.get("envelope"); node != nullptr) {
    if (auto* t = node->as_table())
      envelope_table = std::move(*t);
    else
      diagnostics.add({file_name, detail::line_of(*node), "envelope", "", "expected a table [envelope]"});
    root.erase("envelope");
  }
  std::optional<toml::table> optimize_table;
  if (auto* node = root.get("optimize"); node != nullptr) {
    if (auto* t = node->as_table())
      optimize_table = std::move(*t);
    else
      diagnostics.add({file_name, detail::line_of(*node), "optimize", "", "expected a table [optimize]"});
    root.erase("optimize");
  }

  // The base model first: its faults are reported with the study's, in one pass.
  model::Model base;
  bool base_ok = true;
  try {
    base = detail::parse_model_table(root, file_name);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics().sorted())
      diagnostics.add(d);
    base_ok = false;
  }

  std::unordered_map<std::string, std::size_t> lines;
  const detail::Context ctx{file_name, &diagnostics, &lines};
  detail::StudyTable in;
  const std::size_t errors_before = diagnostics.size();
  detail::study_schema().parse(study_table, in, ctx, "study");
  lines.emplace("study", detail::line_of(study_table));
  StudyReader reader(file_name, diagnostics, lines);
  detail::EnvelopeTable envelope_in;
  if (envelope_table) {
    detail::envelope_schema().parse(*envelope_table, envelope_in, ctx, "envelope");
    lines.emplace("envelope", detail::line_of(*envelope_table));
  }
  detail::OptimizeTable optimize_in;
  if (optimize_table) {
    detail::optimize_schema().parse(*optimize_table, optimize_in, ctx, "optimize");
    lines.emplace("optimize", detail::line_of(*optimize_table));
  }
  const bool study_keys_ok = diagnostics.size() == errors_before;

  study::Study s;
  s.name = in.name;
  s.seed = in.seed;
  s.realisations = in.realisations;
  s.design = in.design;
  s.samples = in.samples;
  s.cases = in.cases;
  s.metrics = in.metrics;
  s.percentiles = in.percentiles;
  s.confidence = in.confidence;
  s.bootstrap_resamples = in.bootstrap_resamples;
  s.time_series_runs = in.time_series_runs;
  for (std::size_t i = 0; i < in.factors.size(); ++i) {
    const std::string key = detail::index_key("study.factors", i);
    s.factors.push_back(make_factor(in.factors[i], in.design, key, reader));
    // The line of the factor's path key: the element table of an array of tables has no line of its own.
    if (const auto* path = study_table.at_path("factors[" + std::to_string(i) + "].path").node())
      s.factors.back().line = detail::line_of(*path);
    if (const auto error = detail::check_key_path(root, in.factors[i].path))
      reader.error(key + ".path", "\"" + in.factors[i].path + "\"", *error);
  }
  const bool sampled = s.design == study::DesignRule::latin_hypercube || s.design == study::DesignRule::sobol;
  if (sampled && s.samples < 1)
    reader.error("study.samples", "",
                 "expected samples >= 1 for a " +
                     std::string(s.design == study::DesignRule::sobol ? "sobol" : "latin_hypercube") +
                     " design");
  if (s.design == study::DesignRule::cases) {
    if (s.cases.empty()) reader.error("study.cases", "", "expected a list of cases for design = \"cases\"");
    for (std::size_t i = 0; i < s.cases.size(); ++i)
      if (s.cases[i].size() != s.factors.size())
        reader.error(detail::index_key("study.cases", i), "",
                     "expected " + std::to_string(s.factors.size()) + " values, one per factor, found " +
                         std::to_string(s.cases[i].size()));
  }
  const auto names = study_metric_names();
  for (std::size_t i = 0; i < s.metrics.size(); ++i)
    if (std::find(names.begin(), names.end(), s.metrics[i]) == names.end()) {
      std::string message = "unknown metric";
      if (const auto guess = model::nearest(s.metrics[i], names))
        message += "; did you mean \"" + *guess + "\"?";
      reader.error(detail::index_key("study.metrics", i), "\"" + s.metrics[i] + "\"", message);
    }
  if (in.sea_states && base_ok) s.sea_states = make_sea_states(*in.sea_states, base, reader);
  std::optional<envelope::Envelope> envelope;
  if (envelope_table && base_ok && study_keys_ok) {
    envelope = make_envelope(envelope_in, base, root, *envelope_table,
                             std::filesystem::path(file_name).parent_path().string(), reader);
  }
  std::optional<optimize::Problem> optimize;
  if (optimize_table && base_ok && study_keys_ok)
    optimize = detail::make_optimize(
        optimize_in, root,
        [&](const std::string& k, const std::string& v, const std::string& m) { reader.error(k, v, m); },
        [&](const std::string& k) { return reader.line(k); });

  // Screening sends a run to the time domain when a criterion's frequency-domain value is near its limit:
  // with no criterion judged on the runs nothing could ever be screened, and "frequency" is what is meant.
  if (base_ok && base.simulation.analysis == model::Analysis::screen && study_keys_ok) {
    const bool criteria =
        (envelope && !envelope->criteria.empty()) ||
        (optimize && std::any_of(optimize->constraints.begin(), optimize->constraints.end(),
                                 [](const optimize::Constraint& c) { return c.sum.empty(); }));
    if (!criteria) {
      const toml::node* node = root.at_path("simulation.analysis").node();
      diagnostics.add(
          {file_name, node != nullptr ? detail::line_of(*node) : detail::line_of(root), "simulation.analysis",
           "\"screen\"",
           "expected criteria to screen against ([[envelope.criteria]], or [[optimize.constraints]] on "
           "run metrics): this study has none, so no run could go to the time domain; use "
           "analysis = \"frequency\" (or \"time\")"});
    }
  }

  auto document = std::make_shared<CaseModels::Document>();
  document->base = root;
  document->file_name = file_name;
  for (const auto& f : s.factors)
    document->paths.push_back(f.path);
  CaseModels models(document);

  // Every design variant is read now, so that a value that breaks the model stops the study before it
  // starts, not hours later on some rank.
  if (diagnostics.empty() && study_keys_ok) {
    const study::Plan plan(s);
    for (std::size_t i = 0; i < s.time_series_runs.size(); ++i)
      if (s.time_series_runs[i] >= plan.runs())
        reader.error(detail::index_key("study.time_series_runs", i), std::to_string(s.time_series_runs[i]),
                     "expected a run id < " + std::to_string(plan.runs()) + ", the number of runs");
    for (std::int64_t d = 0; d < plan.designs(); ++d) {
      const auto& point = plan.design_point(d);
      try {
        (void)models.model_for(point);
      } catch (const InputError& e) {
        std::string values;
        for (std::size_t k = 0; k < point.size(); ++k)
          values += (k ? ", " : "") + s.factors[k].path + " = " + value_text(point[k]);
        for (const auto& d2 : e.diagnostics().sorted()) {
          // The message goes to the line of the factor that most likely caused it: the first whose path
          // starts in the same table as the faulty key, else the first factor.
          const auto top = [](const std::string& path) { return path.substr(0, path.find_first_of(".[")); };
          auto it = std::find_if(s.factors.begin(), s.factors.end(),
                                 [&](const study::Factor& f) { return top(f.path) == top(d2.key); });
          const std::size_t line = it != s.factors.end() ? it->line
                                   : s.factors.empty()   ? d2.line
                                                         : s.factors.front().line;
          diagnostics.add({file_name, line, d2.key, d2.value,
                           "in design variant " + std::to_string(d) + " (" + values + "): " + d2.message});
        }
        if (diagnostics.size() > 50) break;  // one bad range makes many bad variants; the first tell it
      }
      // A limit that is a fraction of a model value needs that value in every variant.
      if (envelope)
        for (std::size_t i = 0; i < envelope->criteria.size(); ++i) {
          const auto& c = envelope->criteria[i];
          std::string error;
          if (c.of.empty()) continue;
          if (const auto x = models.number_at(point, c.of, error); !x || !std::isfinite(*x))
            reader.error(detail::index_key("envelope.criteria", i) + ".of", "\"" + c.of + "\"",
                         "in design variant " + std::to_string(d) + ": " +
                             (x ? std::string("not a finite number") : error));
        }
    }
    // Every discrete case of an optimisation, in every design variant, is read now too.
    if (optimize)
      for (std::size_t c = 0; c < optimize->cases.size(); ++c) {
        const auto& oc = optimize->cases[c];
        try {
          const auto case_models = models.with_changes(oc.removed_buoys, oc.paths, oc.values);
          for (std::int64_t d = 0; d < plan.designs(); ++d)
            (void)case_models.model_for(plan.design_point(d));
        } catch (const InputError& e) {
          const auto line = reader.line(detail::index_key("optimize.cases", c) + ".name");
          for (const auto& d2 : e.diagnostics().sorted())
            diagnostics.add(
                {file_name, line, d2.key, d2.value, "in case \"" + oc.name + "\": " + d2.message});
        }
      }
  }
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  return {std::move(s), std::move(base),     std::move(models),  file_name,
          text,         std::move(envelope), std::move(optimize)};
}

bool has_study_table(const std::string& text) {
  const auto result = toml::parse(text);  // TOML_EXCEPTIONS: throws on a syntax error
  return result.contains("study");
}

StudyInput load_study(const std::filesystem::path& file) {
  return parse_study(read_input_file(file), file.string());
}

}  // namespace seacable::io

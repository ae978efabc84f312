// SPDX-License-Identifier: MIT
// The study's results file: created at full size, filled row by row, resumed from, finished with the
// case statistics.
#include "seacable/io/study_results.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/run_output.hpp"
#include "seacable/io/study_runs.hpp"
#include "seacable/study/digest.hpp"
#include "seacable/study/statistics.hpp"

namespace seacable::io {
namespace {

using study::RunRow;

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The metric columns of the run row: name, kind and offset, for the statistics.
struct MetricColumn {
  std::string name;
  hdf5::MemberKind kind;
  std::size_t offset;
};

std::vector<MetricColumn> metric_columns(const study::Study& study) {
  const auto names = study_metric_names();
  std::vector<MetricColumn> out;
  const auto type = run_row_type();  // the range below views it: it must outlive the loop
  for (const auto& m : type.layout().members()) {
    if (std::find(names.begin(), names.end(), m.name) == names.end()) continue;
    if (!study.metrics.empty() &&
        std::find(study.metrics.begin(), study.metrics.end(), m.name) == study.metrics.end())
      continue;
    out.push_back({m.name, m.kind, m.offset});
  }
  return out;
}

double column_value(const RunRow& row, const MetricColumn& c) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(&row) + c.offset;
  if (c.kind == hdf5::MemberKind::int64) {
    std::int64_t v = 0;
    std::memcpy(&v, bytes, sizeof v);
    return static_cast<double>(v);
  }
  double v = 0;
  std::memcpy(&v, bytes, sizeof v);
  return v;
}

std::string factor_text(const study::FactorValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", std::get<double>(v));
  return text;
}

}  // namespace

hdf5::CompoundType<RunRow> run_row_type() {
  return hdf5::CompoundType<RunRow>{}
      .add("run_id", &RunRow::run_id)
      .add("case_id", &RunRow::case_id)
      .add("design", &RunRow::design)
      .add("sea_state", &RunRow::sea_state)
      .add("realisation", &RunRow::realisation)
      .add("sea_seed", &RunRow::sea_seed)
      .add("status", &RunRow::status)
      .add("attempt", &RunRow::attempt)
      .add("analysis", &RunRow::analysis)
      .add("message", &RunRow::message)
      .add("wall_time", &RunRow::wall_time, "s")
      .add("static_top_tension", &RunRow::static_top_tension, "N")
      .add("dynamic_amplification", &RunRow::dynamic_amplification, "1")
      .add("top_tension_rayleigh_mpm", &RunRow::top_tension_rayleigh_mpm, "N")
      .embed(&RunRow::metrics, run_metrics_type());
}

hdf5::CompoundType<CaseRow> case_row_type() {
  return hdf5::CompoundType<CaseRow>{}
      .add("case_id", &CaseRow::case_id)
      .add("design", &CaseRow::design)
      .add("sea_state", &CaseRow::sea_state)
      .add("hs", &CaseRow::hs, "m")
      .add("tp", &CaseRow::tp, "s")
      .add("heading", &CaseRow::heading, "rad")
      .add("probability", &CaseRow::probability, "1")
      .add("runs", &CaseRow::runs)
      .add("runs_ok", &CaseRow::runs_ok)
      .add("runs_failed", &CaseRow::runs_failed)
      .add("slack_probability", &CaseRow::slack_probability, "1")
      .add("snap_probability", &CaseRow::snap_probability, "1");
}

hdf5::CompoundType<StatisticsRow> statistics_row_type() {
  using S = StatisticsRow;
  return hdf5::CompoundType<S>{}
      .add("count", &S::count)
      .add("mean", &S::mean)
      .add("std", &S::std)
      .add("min", &S::min)
      .add("max", &S::max)
      .add("gumbel_location", &S::gumbel_location)
      .add("gumbel_scale", &S::gumbel_scale)
      .add("mpm", &S::mpm)
      .add("mpm_low", &S::mpm_low)
      .add("mpm_high", &S::mpm_high)
      .add("p90", &S::p90)
      .add("p90_low", &S::p90_low)
      .add("p90_high", &S::p90_high);
}

bool is_maximum_metric(const std::string& name) {
  return name.find("max") != std::string::npos || name.find("peak") != std::string::npos ||
         name == "dynamic_amplification";
}

std::string study_digest(const StudyInput& input, const study::Plan& plan) {
  // FNV-1a, 64 bit: not cryptographic, only a guard against resuming another study's file.
  study::Digest digest;
  digest.mix(input.text.data(), input.text.size());
  const std::int64_t runs = plan.runs();
  digest.mix(&runs, sizeof runs);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest.value()));
  return text;
}

StudyResults::StudyResults(ResultsFile file) : file_(std::move(file)), last_flush_(now_seconds()) {}

StudyResults StudyResults::create(const std::filesystem::path& output, const Provenance& provenance,
                                  const StudyInput& input, const study::Plan& plan,
                                  std::optional<study::Slice> slice) {
  // Staged: a resume finds a .partial only once everything below, which it reads, is on disk.
  ResultsFile file(output, provenance, ResultsFile::Staged{});
  auto group = file.root().create_group("study");
  const study::Study& s = input.study;
  group.set_attribute("name", s.name);
  group.set_attribute("digest", study_digest(input, plan));
  group.set_attribute("seed", s.seed);
  group.set_attribute("runs", plan.runs());
  group.set_attribute("cases", plan.cases());
  group.set_attribute("designs", plan.designs());
  group.set_attribute("sea_states", plan.sea_states());
  group.set_attribute("realisations", plan.realisations());
  group.set_attribute("confidence", s.confidence);
  group.set_attribute("percentiles", std::span<const double>(s.percentiles));
  group.set_attribute("statistics_start", input.base.simulation.metrics_start());
  std::vector<std::string> paths;
  for (const auto& f : s.factors)
    paths.push_back(f.path);
  group.set_attribute("factors", std::span<const std::string>(paths));
  group.set_attribute("complete", std::int64_t{0});
  if (slice) {
    group.set_attribute("slice_index", slice->index);
    group.set_attribute("slice_count", slice->count);
    group.set_attribute("slice_first", slice->first(plan.runs()));
    group.set_attribute("slice_end", slice->end(plan.runs()));
    group.set_attribute("slice_complete", std::int64_t{0});
  }

  // The design points: numbers in a matrix (NaN where a factor takes a word), and all as text.
  const auto designs = static_cast<std::size_t>(plan.designs());
  const std::size_t factors = s.factors.size();
  std::vector<double> numbers(designs * factors);
  std::vector<std::string> words(designs * factors);
  for (std::size_t d = 0; d < designs; ++d)
    for (std::size_t k = 0; k < factors; ++k) {
      const auto& v = plan.design_point(static_cast<std::int64_t>(d))[k];
      numbers[d * factors + k] = std::holds_alternative<double>(v) ? std::get<double>(v) : NAN;
      words[d * factors + k] = factor_text(v);
    }
  group.write_dataset("design_values", numbers, {designs, factors});
  group.write_strings("design_values_text", words);

  struct SeaRow {
    double hs, tp, heading, probability;
  };
  std::vector<SeaRow> seas;
  for (const auto& st : study_sea_states(input))
    seas.push_back({st.hs, st.tp, st.heading, st.probability});
  const auto sea_type = hdf5::CompoundType<SeaRow>{}
                            .add("hs", &SeaRow::hs, "m")
                            .add("tp", &SeaRow::tp, "s")
                            .add("heading", &SeaRow::heading, "rad")
                            .add("probability", &SeaRow::probability, "1");
  group.write_table("sea_states", sea_type, std::span<const SeaRow>(seas));

  // Full size now: from here on only raw data is written, never metadata.
  (void)group.create_row_table("runs", run_row_type(), static_cast<std::uint64_t>(plan.runs()));
  (void)group.create_row_table("cases", case_row_type(), static_cast<std::uint64_t>(plan.cases()));
  auto statistics = group.create_group("statistics");
  for (const auto& c : metric_columns(s)) {
    auto metric = statistics.create_group(c.name);
    (void)metric.create_row_table("summary", statistics_row_type(), static_cast<std::uint64_t>(plan.cases()));
    auto p = metric.create_row_matrix("percentiles", static_cast<std::uint64_t>(plan.cases()),
                                      s.percentiles.size());
    p.set_attribute("levels", std::span<const double>(s.percentiles));
  }
  file.publish();
  StudyResults results(std::move(file));
  results.progress_.runs = plan.runs();
  const std::int64_t first = slice ? slice->first(plan.runs()) : 0;
  const std::int64_t end = slice ? slice->end(plan.runs()) : plan.runs();
  results.pending_.resize(static_cast<std::size_t>(end - first));
  std::iota(results.pending_.begin(), results.pending_.end(), first);
  return results;
}

StudyResults StudyResults::resume(const std::filesystem::path& output, const StudyInput& input,
                                  const study::Plan& plan, std::optional<study::Slice> slice) {
  const auto partial = ResultsFile::partial_path_for(output);
  if (!std::filesystem::exists(partial))
    throw ResultsError("cannot resume: there is no '" + partial.string() +
                       "' (an interrupted study leaves one; run without --resume to start afresh)");
  ResultsFile file = ResultsFile::reopen(output);
  const auto group = file.root().open_group("study");
  const std::string digest = group.string_attribute("digest");
  if (digest != study_digest(input, plan))
    throw ResultsError("cannot resume '" + partial.string() + "': it was written by another study (digest " +
                       digest + ", this study's is " + study_digest(input, plan) +
                       "); the input changed since. Run without --resume to start afresh");
  const auto on_disk = group.has_attribute("slice_count")
                           ? std::optional<study::Slice>(study::Slice{group.int_attribute("slice_index"),
                                                                      group.int_attribute("slice_count")})
                           : std::nullopt;
  const auto text = [](const std::optional<study::Slice>& s) {
    return s ? "slice " + std::to_string(s->index) + "/" + std::to_string(s->count)
             : std::string("whole study");
  };
  if (on_disk.has_value() != slice.has_value() ||
      (slice && (slice->index != on_disk->index || slice->count != on_disk->count)))
    throw ResultsError("cannot resume '" + partial.string() + "': it holds the " + text(on_disk) +
                       ", not the " + text(slice) + " asked for");
  const std::int64_t first = slice ? slice->first(plan.runs()) : 0;
  const std::int64_t end = slice ? slice->end(plan.runs()) : plan.runs();
  StudyResults results(std::move(file));
  results.progress_.runs = plan.runs();
  // One pass over the run table, in blocks: what is done, and what is left.
  const auto table = group.open_row_table("runs", run_row_type());
  const std::uint64_t block = 4096;
  for (std::uint64_t first_row = 0; first_row < table.rows(); first_row += block) {
    const auto rows = table.read(first_row, std::min(block, table.rows() - first_row));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto state = static_cast<study::RunState>(rows[i].status);
      if (state == study::RunState::ok) ++results.progress_.ok;
      if (state == study::RunState::failed) ++results.progress_.failed;
      const auto id = static_cast<std::int64_t>(first_row + i);
      if (state == study::RunState::pending && id >= first && id < end) results.pending_.push_back(id);
    }
  }
  return results;
}

void StudyResults::write(const RunRow& row) {
  buffer_.push_back(row);
  if (row.status == static_cast<std::int32_t>(study::RunState::ok))
    ++progress_.ok;
  else
    ++progress_.failed;
  if (buffer_.size() >= 1024 || now_seconds() - last_flush_ > flush_interval) flush();
}

void StudyResults::write_buffer() {
  if (buffer_.empty()) return;
  auto table = file_->root().open_group("study").open_row_table("runs", run_row_type());
  // Rows of consecutive runs go in one write.
  std::sort(buffer_.begin(), buffer_.end(),
            [](const RunRow& a, const RunRow& b) { return a.run_id < b.run_id; });
  std::size_t start = 0;
  for (std::size_t i = 1; i <= buffer_.size(); ++i)
    if (i == buffer_.size() || buffer_[i].run_id != buffer_[i - 1].run_id + 1) {
      table.write(static_cast<std::uint64_t>(buffer_[start].run_id),
                  std::span<const RunRow>(buffer_.data() + start, i - start));
      start = i;
    }
  buffer_.clear();
}

void StudyResults::flush() {
  write_buffer();
  file_->flush();
  last_flush_ = now_seconds();
}

void StudyResults::finish_slice() {
  flush();
  auto group = file_->root().open_group("study");
  group.set_attribute("slice_complete", std::int64_t{1});
  group.set_attribute("runs_ok", progress_.ok);
  group.set_attribute("runs_failed", progress_.failed);
  file_->commit();
}

void StudyResults::finish(const StudyInput& input, const study::Plan& plan,
                          const std::function<cable::RunResult(const study::RunSpec&)>& rerun) {
  flush();
  const study::Study& s = input.study;
  auto group = file_->root().open_group("study");
  const auto runs = group.open_row_table("runs", run_row_type());
  auto cases = group.open_row_table("cases", case_row_type());
  auto statistics = group.open_group("statistics");
  const auto columns = metric_columns(s);
  std::vector<hdf5::RowTable<StatisticsRow>> summaries;
  std::vector<hdf5::RowMatrix> percentiles;
  for (const auto& c : columns) {
    const auto metric = statistics.open_group(c.name);
    summaries.push_back(metric.open_row_table("summary", statistics_row_type()));
    percentiles.push_back(metric.open_row_matrix("percentiles"));
  }
  const auto r = static_cast<std::uint64_t>(plan.realisations());
  const auto seas = study_sea_states(input);
  std::vector<double> values;
  for (std::int64_t c = 0; c < plan.cases(); ++c) {
    const auto rows = runs.read(static_cast<std::uint64_t>(c) * r, r);
    CaseRow row;
    row.case_id = c;
    row.design = c / plan.sea_states();
    row.sea_state = c % plan.sea_states();
    const auto& sea = seas[static_cast<std::size_t>(row.sea_state)];
    row.hs = sea.hs, row.tp = sea.tp, row.heading = sea.heading, row.probability = sea.probability;
    row.runs = static_cast<std::int64_t>(r);
    std::vector<const RunRow*> ok;
    for (const auto& run : rows) {
      if (run.status == static_cast<std::int32_t>(study::RunState::ok)) ok.push_back(&run);
      if (run.status == static_cast<std::int32_t>(study::RunState::failed)) ++row.runs_failed;
    }
    row.runs_ok = static_cast<std::int64_t>(ok.size());
    const double n_ok = static_cast<double>(ok.size());
    row.slack_probability = row.snap_probability = ok.empty() ? NAN : 0.0;
    for (const RunRow* run : ok) {
      if (run->metrics.slack_time_fraction > 0.0) row.slack_probability += 1.0 / n_ok;
      if (run->metrics.snap_count > 0) row.snap_probability += 1.0 / n_ok;
    }
    cases.write(static_cast<std::uint64_t>(c), row);
    for (std::size_t k = 0; k < columns.size(); ++k) {
      values.clear();
      for (const RunRow* run : ok)
        values.push_back(column_value(*run, columns[k]));
      const auto summary = study::summarise(values, s.percentiles);
      StatisticsRow st;
      st.count = static_cast<std::int64_t>(summary.count);
      st.mean = summary.mean, st.std = summary.std, st.min = summary.min, st.max = summary.max;
      st.gumbel_location = st.gumbel_scale = st.mpm = st.mpm_low = st.mpm_high = NAN;
      st.p90 = st.p90_low = st.p90_high = NAN;
      if (is_maximum_metric(columns[k].name)) {
        // The bootstrap's stream is keyed by study seed, case and metric: the same on any rank or rerun.
        const std::uint64_t seed =
            static_cast<std::uint64_t>(s.seed) * 1000003ULL + static_cast<std::uint64_t>(c) * 131ULL + k;
        const auto g =
            study::gumbel_extremes(values, seed, static_cast<int>(s.bootstrap_resamples), s.confidence);
        st.gumbel_location = g.fit.location, st.gumbel_scale = g.fit.scale;
        st.mpm = g.mpm, st.mpm_low = g.mpm_ci.low, st.mpm_high = g.mpm_ci.high;
        st.p90 = g.p90, st.p90_low = g.p90_ci.low, st.p90_high = g.p90_ci.high;
      }
      summaries[k].write(static_cast<std::uint64_t>(c), st);
      percentiles[k].write(static_cast<std::uint64_t>(c), summary.percentiles);
    }
  }
  if (!s.time_series_runs.empty()) {
    auto series = group.create_group("time_series");
    for (const auto id : s.time_series_runs) {
      const auto spec = plan.run(id);
      const auto result = rerun(spec);
      auto run_group = series.create_group("run_" + std::to_string(id));
      run_group.set_attribute("run_id", id);
      write_run(run_group, case_model(input, plan, spec), result);
    }
  }
  group.set_attribute("complete", std::int64_t{1});
  group.set_attribute("runs_ok", progress_.ok);
  group.set_attribute("runs_failed", progress_.failed);
  file_->commit();
}

}  // namespace seacable::io

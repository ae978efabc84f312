// SPDX-License-Identifier: MIT
// analysis = "screen": which frequency-domain rows go to the time domain (the margin), and on a real lift
// (tests/data/good/envelope_small.toml) a screened envelope with the time domain's limits, sea states far
// from a limit left in the frequency domain and near ones confirmed in the time domain with the seas they
// would have had unscreened, the same on any thread count.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "seacable/frequency/frequency_run.hpp"
#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/study_runs.hpp"
#include "seacable/study/screen.hpp"

using namespace seacable;

namespace {

study::RunRow frequency_row(double top_tension_max) {
  study::RunRow row;
  row.status = static_cast<std::int32_t>(study::RunState::ok);
  row.analysis = static_cast<std::int32_t>(study::RunAnalysis::frequency);
  row.metrics.top_tension_max = top_tension_max;
  return row;
}

std::vector<study::ScreenLimit> tension_limit(double limit, bool estimated = true) {
  return {{[](const study::RunRow& r) { return r.metrics.top_tension_max; }, {limit}, estimated}};
}

/// tests/data/good/envelope_small.toml with `lines` added to its [simulation] table.
io::StudyInput small_envelope(const std::string& lines) {
  const std::string path = std::string(SEACABLE_TEST_DATA) + "/good/envelope_small.toml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find("[simulation]\n");
  REQUIRE(at != std::string::npos);
  s.insert(at + std::string("[simulation]\n").size(), lines);
  return io::parse_study(s, path);
}

envelope::SearchResult search(const io::StudyInput& input, int threads) {
  const study::Plan plan(input.study);
  const auto settings = io::envelope_settings(input, plan);
  const study::MpiSession serial;
  study::ExecutorOptions options;
  options.threads = threads;
  return envelope::search(serial, settings, io::envelope_run_function(input, plan), options);
}

std::int64_t runs_in(const envelope::SearchResult& r, study::RunAnalysis analysis) {
  std::int64_t n = 0;
  for (const auto& st : r.sea_states)
    for (const auto& run : st.runs)
      n += run.analysis == static_cast<std::int32_t>(analysis);
  return n;
}

}  // namespace

TEST_CASE("a frequency-domain row goes to the time domain within the margin of a limit",
          "[envelope][screen]") {
  const auto limit = tension_limit(100.0);
  // 80 is 20 % below the limit of 100: near for a margin of 0.25, clear for 0.1 and 0.
  CHECK(study::needs_time_domain(frequency_row(80.0), limit, 0.25));
  CHECK_FALSE(study::needs_time_domain(frequency_row(80.0), limit, 0.1));
  CHECK_FALSE(study::needs_time_domain(frequency_row(80.0), limit, 0.0));
  CHECK(study::needs_time_domain(frequency_row(125.0), limit, 0.25));  // above the limit by as much
  CHECK_FALSE(study::needs_time_domain(frequency_row(126.0), limit, 0.25));
  CHECK(study::needs_time_domain(frequency_row(100.0), limit, 0.0));  // on the limit: always confirmed
  CHECK(study::needs_time_domain(frequency_row(1.0), limit, 1e9));    // a large margin confirms every run
  // No estimate, a zero limit, a figure that is not a number, a failed evaluation: the time domain decides.
  CHECK(study::needs_time_domain(frequency_row(1.0), tension_limit(100.0, false), 0.0));
  CHECK(study::needs_time_domain(frequency_row(1.0), tension_limit(0.0), 0.0));
  CHECK(study::needs_time_domain(frequency_row(NAN), limit, 0.0));
  auto failed = frequency_row(1.0);
  failed.status = static_cast<std::int32_t>(study::RunState::failed);
  CHECK(study::needs_time_domain(failed, limit, 0.0));
  // The limit is the row's design's.
  const std::vector<study::ScreenLimit> per_design = {
      {[](const study::RunRow& r) { return r.metrics.top_tension_max; }, {1000.0, 100.0}, true}};
  auto second = frequency_row(90.0);
  second.design = 1;
  CHECK_FALSE(study::needs_time_domain(frequency_row(90.0), per_design, 0.25));
  CHECK(study::needs_time_domain(second, per_design, 0.25));
}

TEST_CASE("a screened envelope of a real lift has the time domain's limit, for fewer time-domain runs",
          "[envelope][screen][cable][slow]") {
  const auto time_domain = search(small_envelope(""), 2);
  const auto screened_input = small_envelope("analysis = \"screen\"\nscreen_margin = 0.25\n");
  const auto screened = search(screened_input, 2);
  REQUIRE(time_domain.cells.size() == 1);
  REQUIRE(screened.cells.size() == 1);
  const auto& a = screened.cells[0];
  const auto& b = time_domain.cells[0];
  const auto td_runs = runs_in(screened, study::RunAnalysis::time);
  INFO("screened [" << a.last_pass << ", " << a.first_fail << "] by " << a.governing << ", " << td_runs
                    << " of " << screened.runs << " runs in the time domain; time domain [" << b.last_pass
                    << ", " << b.first_fail << "] by " << b.governing << " in " << time_domain.runs
                    << " runs");
  REQUIRE(std::isfinite(b.last_pass));
  REQUIRE(std::isfinite(b.first_fail));
  CHECK(a.last_pass == b.last_pass);
  CHECK(a.first_fail == b.first_fail);
  CHECK(a.governing == b.governing);
  CHECK(td_runs < time_domain.runs);
  CHECK(runs_in(screened, study::RunAnalysis::frequency) > 0);

  // Each sea state is wholly in one analysis, and it is the one the margin asks for: its frequency-domain
  // figures clear of every limit, or not.
  const study::Plan plan(screened_input.study);
  const auto limits = io::screen_limits(io::envelope_settings(screened_input, plan).rules);
  const auto fd_input = small_envelope("analysis = \"frequency\"\n");
  const study::Plan fd_plan(fd_input.study);
  const auto fd_run = io::envelope_run_function(fd_input, fd_plan);
  const std::atomic<bool> go{false};
  for (const auto& st : screened.sea_states) {
    const auto analysis = st.runs.front().analysis;
    for (const auto& r : st.runs)
      CHECK(r.analysis == analysis);
    study::RunSpec spec;
    spec.design = st.query.design;
    const auto fd = fd_run(st.query, spec, go);
    INFO("Hs " << st.query.hs << ": Tmax " << fd.metrics.top_tension_max);
    CHECK((analysis == static_cast<std::int32_t>(study::RunAnalysis::time)) ==
          study::needs_time_domain(fd, limits, 0.25));
  }

  // A confirmed run is the run the time domain would have made unscreened: the same seas, bit for bit.
  for (const auto& st : screened.sea_states) {
    if (st.runs.front().analysis != static_cast<std::int32_t>(study::RunAnalysis::time)) continue;
    for (const auto& td : time_domain.sea_states)
      if (td.query.hs_index == st.query.hs_index)
        for (std::size_t r = 0; r < std::min(st.runs.size(), td.runs.size()); ++r) {
          CHECK(st.runs[r].sea_seed == td.runs[r].sea_seed);
          CHECK(st.runs[r].metrics.top_tension_max == td.runs[r].metrics.top_tension_max);
        }
  }

  // The same rows on one thread as on two.
  const auto serial = search(screened_input, 1);
  REQUIRE(serial.sea_states.size() == screened.sea_states.size());
  for (std::size_t k = 0; k < serial.sea_states.size(); ++k) {
    const auto& x = serial.sea_states[k];
    const auto& y = screened.sea_states[k];
    REQUIRE(x.runs.size() == y.runs.size());
    for (std::size_t r = 0; r < x.runs.size(); ++r) {
      CHECK(x.runs[r].analysis == y.runs[r].analysis);
      CHECK(x.runs[r].metrics.top_tension_max == y.runs[r].metrics.top_tension_max);
      CHECK(x.runs[r].metrics.payload_max_velocity == y.runs[r].metrics.payload_max_velocity);
    }
  }
}

TEST_CASE(
    "a screen margin of 0 keeps a real lift in the frequency domain, a large one sends all of it to "
    "the time domain",
    "[envelope][screen][cable][slow]") {
  const auto none = search(small_envelope("analysis = \"screen\"\nscreen_margin = 0\n"), 2);
  CHECK(runs_in(none, study::RunAnalysis::time) == 0);
  CHECK(runs_in(none, study::RunAnalysis::frequency) == none.runs);
  // Judged on the frequency domain's exact figures: one round of first realisations per sea state.
  for (const auto& st : none.sea_states)
    CHECK(st.decision != envelope::Decision::undecided);

  const auto all = search(small_envelope("analysis = \"screen\"\nscreen_margin = 1e6\n"), 2);
  const auto time_domain = search(small_envelope(""), 2);
  CHECK(runs_in(all, study::RunAnalysis::time) == all.runs);
  REQUIRE(all.cells.size() == 1);
  CHECK(all.cells[0].last_pass == time_domain.cells[0].last_pass);
  CHECK(all.cells[0].first_fail == time_domain.cells[0].first_fail);
  CHECK(all.runs == time_domain.runs);
}

TEST_CASE(
    "a screened study is checked against its envelope's criteria, the unestimated ones always confirmed",
    "[envelope][screen]") {
  const auto input = small_envelope("analysis = \"screen\"\n");
  const study::Plan plan(input.study);
  const auto limits = io::study_screen_limits(input, plan);
  REQUIRE(limits.size() == 3);
  CHECK(limits[0].limits.at(0) == Approx(0.2 * 1.5e6));  // 0.2 x the wire's mbl, resolved per design
  for (const auto& l : limits)
    CHECK(l.estimated);  // top_tension_max, top_tension_min, payload_max_velocity
  CHECK(frequency::estimates_metric("top_tension_max"));
  CHECK(frequency::estimates_metric("payload_heave_std"));
  CHECK_FALSE(frequency::estimates_metric("snap_count"));
  CHECK_FALSE(frequency::estimates_metric("slack_time_fraction"));
  CHECK_FALSE(frequency::estimates_metric("compensator_stroke_used"));
  // A probability counts events per run, which a Gaussian response cannot: always the time domain.
  envelope::CriterionRule slack;
  slack.criterion.statistic = envelope::Statistic::probability;
  slack.criterion.metric = "top_tension_max";
  slack.limits = {0.1};
  slack.value = io::criterion_reader(slack.criterion);
  const std::vector<envelope::CriterionRule> rules = {slack};
  CHECK_FALSE(io::screen_limits(rules).front().estimated);
}

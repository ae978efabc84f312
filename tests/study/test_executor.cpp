// SPDX-License-Identifier: MIT
// The scheduler in one process: every run once, rows in submission order, the same rows whatever the
// thread count, failures recorded, a stop honoured.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <stdexcept>
#include <thread>

#include "seacable/study/executor.hpp"

using namespace seacable;

namespace {

std::vector<study::RunSpec> make_runs(std::int64_t n) {
  std::vector<study::RunSpec> runs;
  for (std::int64_t i = 0; i < n; ++i)
    runs.push_back({i, i / 3, i / 6, (i / 3) % 2, i % 3});
  return runs;
}

/// A run whose result is a pure function of its id, and whose cost varies by a factor of 20.
study::RunRow synthetic(const study::RunSpec& r, const std::atomic<bool>&) {
  std::this_thread::sleep_for(std::chrono::microseconds(50 * (1 + (r.run_id * 7) % 20)));
  if (r.run_id == 13) throw std::runtime_error("diverged on purpose");
  study::RunRow row;
  row.status = static_cast<std::int32_t>(study::RunState::ok);
  row.run_id = r.run_id;
  row.case_id = r.case_id;
  row.metrics.top_tension_max = std::sin(static_cast<double>(r.run_id)) * 1e5;
  return row;
}

}  // namespace

TEST_CASE("every run is done once and the rows do not depend on the thread count", "[study][executor]") {
  const auto runs = make_runs(200);
  const study::MpiSession serial;
  std::vector<std::vector<study::RunRow>> results;
  for (int threads : {1, 2, 3}) {
    study::ExecutorOptions options;
    options.threads = threads;
    results.push_back(study::submit(serial, runs, synthetic, options));
  }
  for (const auto& rows : results) {
    REQUIRE(rows.size() == runs.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      CHECK(rows[i].run_id == static_cast<std::int64_t>(i));
      if (i == 13) {
        CHECK(rows[i].status == static_cast<std::int32_t>(study::RunState::failed));
        CHECK(std::string(rows[i].message) == "diverged on purpose");
      } else {
        CHECK(rows[i].status == static_cast<std::int32_t>(study::RunState::ok));
      }
      CHECK(std::memcmp(&rows[i], &results[0][i], sizeof(study::RunRow)) == 0);
    }
  }
}

TEST_CASE("the sink sees each finished run once, on the calling thread", "[study][executor]") {
  const auto runs = make_runs(100);
  const study::MpiSession serial;
  std::multiset<std::size_t> seen;
  const auto caller = std::this_thread::get_id();
  bool same_thread = true;
  study::ExecutorOptions options;
  options.threads = 2;
  const auto summary = study::execute(
      serial, runs, synthetic,
      [&](std::size_t index, const study::RunRow&) {
        seen.insert(index);
        same_thread = same_thread && std::this_thread::get_id() == caller;
      },
      options);
  CHECK(summary.completed == 100);
  CHECK(!summary.stopped);
  CHECK(seen.size() == 100);
  CHECK(std::set<std::size_t>(seen.begin(), seen.end()).size() == 100);
  CHECK(same_thread);  // HDF5 writes happen on the driver thread only
}

TEST_CASE("a stop ends the batch early and cancelled runs are not delivered", "[study][executor]") {
  const auto runs = make_runs(400);
  const study::MpiSession serial;
  std::atomic<int> delivered{0};
  study::ExecutorOptions options;
  options.threads = 2;
  options.stop_requested = [&] { return delivered.load() >= 20; };
  const study::RunFunction run = [](const study::RunSpec& r, const std::atomic<bool>& cancel) {
    for (int i = 0; i < 50 && !cancel.load(); ++i)
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    if (cancel.load()) return study::RunRow{};  // pending: cancelled
    study::RunRow row;
    row.status = static_cast<std::int32_t>(study::RunState::ok);
    row.run_id = r.run_id;
    return row;
  };
  const auto summary = study::execute(
      serial, runs, run, [&](std::size_t, const study::RunRow&) { ++delivered; }, options);
  CHECK(summary.stopped);
  CHECK(summary.completed == delivered.load());
  CHECK(summary.completed >= 20);
  CHECK(summary.completed < 400);
}

// SPDX-License-Identifier: MIT
// A run's time series streamed by io::SeriesWriter read back the same as the ones held in memory and written
// by write_run: same names, shapes, units and bits, over whole chunks and a partial last one.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "hdf5_test_support.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/run_output.hpp"
#include "seacable/io/series_writer.hpp"

using namespace seacable;
using namespace seacable_test;

namespace {

/// A 60 m wire from a heaved crane tip to a 5 t payload, 20 segments: 63 node columns, so that 12 s at
/// 0.01 s (1201 samples) fill two of the writer's 520-row node chunks and part of a third.
model::Model lift() {
  model::Model m;
  m.environment.water_depth = 100.0;
  m.line_types.push_back(
      {.name = "wire", .diameter = 0.047, .mass_per_length = 7.2, .ea = 1.57e7, .mbl = 1.9e6});
  m.points.push_back({.name = "tip",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, 10},
                      .motion = model::RegularMotion{.amplitude = {0, 0, 1.0}, .period = 8.0}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -50},
                      .mass = 5000,
                      .volume = 1});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "tip",
                     .length = 60.0,
                     .segments = 20});
  m.simulation = {.duration = 12.0, .ramp = 4.0, .output_interval = 0.01};
  return m;
}

void write(const std::filesystem::path& path, const model::Model& m, bool streamed) {
  const waves::StillWater water;
  io::ResultsFile file(path, {"test", "", "test_series_writer", "", "", 1, 1});
  auto group = file.root().create_group("run");
  io::SeriesWriter series(group, m.simulation.output_interval);
  const auto run =
      cable::simulate(m, water, {.record_series = !streamed, .series_sink = streamed ? &series : nullptr});
  REQUIRE(run.status == cable::RunStatus::ok);
  CHECK(run.series.time.empty() == streamed);  // streamed: nothing held in the result
  series.finish();
  io::write_run(group, m, run);
  file.commit();
}

}  // namespace

TEST_CASE("streamed time series read back bit for bit as the in-memory ones", "[io]") {
  TempDir dir;
  const auto m = lift();
  write(dir / "memory.h5", m, false);
  write(dir / "streamed.h5", m, true);
  const Id memory = open_file(dir / "memory.h5"), streamed = open_file(dir / "streamed.h5");
  for (const char* name :
       {"time", "top_tension", "line_length", "tension", "node_positions", "payload_position"}) {
    const std::string path = std::string("/run/time_series/") + name;
    INFO(path);
    const Id a = open_dataset(memory, path.c_str()), b = open_dataset(streamed, path.c_str());
    CHECK(dims_of(a) == dims_of(b));
    CHECK(read_string_attribute(a, "units") == read_string_attribute(b, "units"));
    const auto x = read_numbers<double>(memory, path.c_str(), H5T_NATIVE_DOUBLE);
    const auto y = read_numbers<double>(streamed, path.c_str(), H5T_NATIVE_DOUBLE);
    REQUIRE(x.size() == y.size());
    CHECK(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
  }
  const Id nodes = open_dataset(streamed, "/run/time_series/node_positions");
  CHECK(dims_of(nodes) == std::vector<hsize_t>{1201, 63});
  CHECK(max_dims_of(nodes)[0] == H5S_UNLIMITED);  // a stream, not a fixed dataset
  const Id group(H5Gopen2(streamed, "/run/time_series", H5P_DEFAULT), H5Gclose);
  CHECK(read_double_attribute(group, "output_interval") == 0.01);
}

// SPDX-License-Identifier: MIT
// The RAII HDF5 layer: every kind of object round-trips, streams grow in chunks, errors name their object.
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "hdf5_test_support.hpp"
#include "seacable/io/hdf5/file.hpp"

namespace h5 = seacable::io::hdf5;
using seacable::io::ResultsError;
using seacable_test::Id;

namespace {

struct RunRow {
  std::int64_t run_id;
  double wall_time;
  const char* message;
};

// Every supported member kind, in an order that forces padding between members.
struct WideRow {
  std::int32_t case_id;
  double tension;
  float hs;
  std::uint64_t seed;
  std::uint32_t flags;
  std::int64_t step;
  char status[8];
  const char* note;
};

h5::CompoundType<WideRow> wide_type() {
  return h5::CompoundType<WideRow>{}
      .add("case_id", &WideRow::case_id)
      .add("tension", &WideRow::tension, "N")
      .add("hs", &WideRow::hs, "m")
      .add("seed", &WideRow::seed)
      .add("flags", &WideRow::flags)
      .add("step", &WideRow::step)
      .add("status", &WideRow::status)
      .add("note", &WideRow::note);
}

// A reader-side struct with another member order: HDF5 matches members by name, so this proves the names.
struct RunRowRead {
  double wall_time;
  char* message;
  std::int64_t run_id;
};

std::vector<RunRowRead> read_runs(hid_t file, const char* path) {
  const Id string_type = seacable_test::vlen_string_type();
  const Id type(H5Tcreate(H5T_COMPOUND, sizeof(RunRowRead)), H5Tclose);
  H5Tinsert(type, "wall_time", offsetof(RunRowRead, wall_time), H5T_NATIVE_DOUBLE);
  H5Tinsert(type, "message", offsetof(RunRowRead, message), string_type);
  H5Tinsert(type, "run_id", offsetof(RunRowRead, run_id), H5T_NATIVE_INT64);
  const Id dataset = seacable_test::open_dataset(file, path);
  const Id space(H5Dget_space(dataset), H5Sclose);
  std::vector<RunRowRead> rows(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  REQUIRE(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()) >= 0);
  return rows;
}

void reclaim(std::vector<RunRowRead>& rows) {
  for (auto& row : rows)
    H5free_memory(row.message);
}

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ResultsError& error) {
    return error.what();
  }
  FAIL("no ResultsError was thrown");
  return {};
}

}  // namespace

TEST_CASE("attributes of every type round-trip on files, groups and datasets", "[io][hdf5]") {
  const seacable_test::TempDir dir;
  const auto path = dir / "attributes.h5";
  {
    auto file = h5::File::create(path);
    file.set_attribute("g", 9.80665);
    file.set_attribute("count", std::int64_t{-42});
    file.set_attribute("ranks", 4);  // an int goes through the int64 overload
    file.set_attribute("size", std::size_t{7});
    file.set_attribute("name", "seacable");
    file.set_attribute("text", std::string("multi\nline ünïcode"));
    file.set_attribute("depths", std::vector<double>{10.0, 20.5, -3.0});
    file.set_attribute("empty", std::vector<double>{});
    file.set_attribute("labels", std::vector<std::string>{"a", "", "tension"});
    file.set_attribute("name", "replaced");  // an existing attribute is replaced, not an error
    auto group = file.create_group("case_0");
    group.set_attribute("hs", 2.5);
    auto dataset = group.write_dataset("time", std::vector<double>{0.0, 0.1});
    dataset.set_attribute("units", "s");
    REQUIRE_THROWS_AS(file.set_attribute("big", std::uint64_t{1} << 63), ResultsError);
  }
  const Id file = seacable_test::open_file(path);
  CHECK(seacable_test::read_double_attribute(file, "g") == 9.80665);
  CHECK(seacable_test::read_int64_attribute(file, "count") == -42);
  CHECK(seacable_test::read_int64_attribute(file, "ranks") == 4);
  CHECK(seacable_test::attribute_class(file, "ranks") == H5T_INTEGER);
  CHECK(seacable_test::read_int64_attribute(file, "size") == 7);
  CHECK(seacable_test::read_string_attribute(file, "name") == "replaced");
  CHECK(seacable_test::read_string_attribute(file, "text") == "multi\nline ünïcode");
  CHECK(seacable_test::read_number_attribute<double>(file, "depths", H5T_NATIVE_DOUBLE) ==
        std::vector<double>{10.0, 20.5, -3.0});
  CHECK(seacable_test::read_number_attribute<double>(file, "empty", H5T_NATIVE_DOUBLE).empty());
  CHECK(seacable_test::read_string_array_attribute(file, "labels") ==
        std::vector<std::string>{"a", "", "tension"});
  CHECK_FALSE(seacable_test::has_attribute(file, "big"));
  const Id group(H5Gopen2(file, "case_0", H5P_DEFAULT), H5Gclose);
  CHECK(seacable_test::read_double_attribute(group, "hs") == 2.5);
  const Id dataset = seacable_test::open_dataset(file, "/case_0/time");
  CHECK(seacable_test::read_string_attribute(dataset, "units") == "s");
}

TEST_CASE("1-D and 2-D numeric datasets and string datasets round-trip", "[io][hdf5]") {
  const seacable_test::TempDir dir;
  const auto path = dir / "datasets.h5";
  const std::vector<double> tension{1.5e5, 2.25e5, -0.0, 3.0};
  const std::vector<std::int64_t> ids{0, -1, 1LL << 62};
  const std::vector<double> matrix{1, 2, 3, 4, 5, 6};  // 2 x 3, row-major
  const std::vector<std::int64_t> counts{1, 2, 3, 4, 5, 6};
  const std::vector<std::string> names{"JONSWAP", "", "Torsethaugen ünïcode"};
  {
    auto file = h5::File::create(path);
    auto group = file.create_group("series");
    CHECK(group.path() == "/series");
    const auto d1 = group.write_dataset("tension", tension);
    CHECK(d1.path() == "/series/tension");
    CHECK(d1.dims() == std::vector<std::uint64_t>{4});
    group.write_dataset("ids", ids);
    const auto d2 = group.write_dataset("matrix", matrix, h5::Dims2{2, 3});
    CHECK(d2.dims() == std::vector<std::uint64_t>{2, 3});
    group.write_dataset("counts", counts, h5::Dims2{3, 2});
    group.write_dataset("none", std::vector<double>{});
    group.write_strings("names", names);
    REQUIRE_THROWS_AS(group.write_dataset("bad", matrix, h5::Dims2{4, 2}), ResultsError);
  }
  const Id file = seacable_test::open_file(path);
  CHECK(seacable_test::read_numbers<double>(file, "/series/tension", H5T_NATIVE_DOUBLE) == tension);
  CHECK(seacable_test::read_numbers<std::int64_t>(file, "/series/ids", H5T_NATIVE_INT64) == ids);
  CHECK(seacable_test::read_numbers<double>(file, "/series/matrix", H5T_NATIVE_DOUBLE) == matrix);
  CHECK(seacable_test::dims_of(seacable_test::open_dataset(file, "/series/matrix")) ==
        std::vector<hsize_t>{2, 3});
  CHECK(seacable_test::dims_of(seacable_test::open_dataset(file, "/series/counts")) ==
        std::vector<hsize_t>{3, 2});
  CHECK(seacable_test::read_numbers<std::int64_t>(file, "/series/counts", H5T_NATIVE_INT64) == counts);
  CHECK(seacable_test::dims_of(seacable_test::open_dataset(file, "/series/none")) == std::vector<hsize_t>{0});
  CHECK(seacable_test::read_strings(file, "/series/names") == names);
  CHECK(H5Lexists(file, "/series/bad", H5P_DEFAULT) == 0);
}

TEST_CASE("groups nest, are found again, and refuse duplicates", "[io][hdf5]") {
  const seacable_test::TempDir dir;
  auto file = h5::File::create(dir / "groups.h5");
  auto cases = file.create_group("cases");
  auto first = cases.create_group("case_0");
  CHECK(first.path() == "/cases/case_0");
  CHECK(file.contains("cases"));
  CHECK(cases.contains("case_0"));
  CHECK_FALSE(cases.contains("case_1"));
  const auto again = file.open_group("cases").open_group("case_0");
  CHECK(again.path() == "/cases/case_0");
  const auto message = message_of([&] { cases.create_group("case_0"); });
  CHECK_THAT(message, Catch::Matchers::Contains("create group '/cases/case_0'"));
}

TEST_CASE("a compound table with every member kind round-trips", "[io][hdf5]") {
  const seacable_test::TempDir dir;
  const auto path = dir / "compound.h5";
  std::vector<WideRow> rows(3);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i] = WideRow{static_cast<std::int32_t>(i),
                      1.0e5 * static_cast<double>(i),
                      0.5F * static_cast<float>(i),
                      (std::uint64_t{1} << 63) + i,
                      7U,
                      -static_cast<std::int64_t>(i),
                      {},
                      nullptr};
  }
  std::strcpy(rows[0].status, "ok");
  std::memcpy(rows[1].status, "diverged", 8);  // all 8 bytes used, no terminator
  rows[0].note = "first";
  rows[1].note = "ünïcode note";  // rows[2].note stays null
  {
    auto file = h5::File::create(path);
    file.write_table("wide", wide_type(), std::span<const WideRow>(rows));
  }
  const Id file = seacable_test::open_file(path);
  const Id dataset = seacable_test::open_dataset(file, "/wide");
  const Id type(H5Dget_type(dataset), H5Tclose);
  REQUIRE(H5Tget_nmembers(type) == 8);
  const std::vector<std::string> names{"case_id", "tension", "hs", "seed", "flags", "step", "status", "note"};
  for (unsigned i = 0; i < names.size(); ++i) {
    char* name = H5Tget_member_name(type, i);
    CHECK(names[i] == name);
    H5free_memory(name);
  }
  // Packed on disk: no struct padding in the file type.
  CHECK(H5Tget_size(type) < sizeof(WideRow));
  CHECK(seacable_test::read_string_array_attribute(dataset, "units") ==
        std::vector<std::string>{"", "N", "m", "", "", "", "", ""});

  // Read back with the same memory layout, built independently with the C API.
  const Id string_type = seacable_test::vlen_string_type();
  const Id status_type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(status_type, 8);
  H5Tset_strpad(status_type, H5T_STR_NULLPAD);
  H5Tset_cset(status_type, H5T_CSET_UTF8);
  const Id memory(H5Tcreate(H5T_COMPOUND, sizeof(WideRow)), H5Tclose);
  H5Tinsert(memory, "case_id", offsetof(WideRow, case_id), H5T_NATIVE_INT32);
  H5Tinsert(memory, "tension", offsetof(WideRow, tension), H5T_NATIVE_DOUBLE);
  H5Tinsert(memory, "hs", offsetof(WideRow, hs), H5T_NATIVE_FLOAT);
  H5Tinsert(memory, "seed", offsetof(WideRow, seed), H5T_NATIVE_UINT64);
  H5Tinsert(memory, "flags", offsetof(WideRow, flags), H5T_NATIVE_UINT32);
  H5Tinsert(memory, "step", offsetof(WideRow, step), H5T_NATIVE_INT64);
  H5Tinsert(memory, "status", offsetof(WideRow, status), status_type);
  H5Tinsert(memory, "note", offsetof(WideRow, note), string_type);
  std::vector<WideRow> back(rows.size());
  REQUIRE(H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()) >= 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(back[i].case_id == rows[i].case_id);
    CHECK(back[i].tension == rows[i].tension);
    CHECK(back[i].hs == rows[i].hs);
    CHECK(back[i].seed == rows[i].seed);
    CHECK(back[i].flags == rows[i].flags);
    CHECK(back[i].step == rows[i].step);
    CHECK(std::memcmp(back[i].status, rows[i].status, 8) == 0);
  }
  CHECK(std::string(back[0].note) == "first");
  CHECK(std::string(back[1].note) == "ünïcode note");
  CHECK((back[2].note == nullptr || std::string(back[2].note).empty()));
  for (auto& row : back)
    H5free_memory(const_cast<char*>(row.note));
}

TEST_CASE("a streamed table grows by chunks of rows, compressed or not", "[io][hdf5]") {
  const int deflate_level = GENERATE(0, 6);
  const seacable_test::TempDir dir;
  const auto path = dir / "stream.h5";
  const auto run_type = h5::CompoundType<RunRow>{}
                            .add("run_id", &RunRow::run_id)
                            .add("wall_time", &RunRow::wall_time, "s")
                            .add("message", &RunRow::message);
  std::vector<std::string> messages;
  for (int i = 0; i < 19; ++i)
    messages.push_back(i % 3 == 0 ? "" : "run " + std::to_string(i) + " converged");
  std::vector<RunRow> all;
  for (int i = 0; i < 19; ++i)
    all.push_back({i, 0.25 * i, messages[static_cast<std::size_t>(i)].c_str()});
  {
    auto file = h5::File::create(path);
    auto runs = file.create_table("runs", run_type, h5::StreamOptions{4, deflate_level});
    CHECK(runs.rows() == 0);
    const std::span<const RunRow> rows(all);
    runs.append(rows.subspan(0, 3));
    runs.append(rows.subspan(3, 0));
    runs.append(rows.subspan(3, 5));
    runs.append(all[8]);
    file.flush();
    runs.append(rows.subspan(9));
    CHECK(runs.rows() == 19);
    CHECK(runs.dims() == std::vector<std::uint64_t>{19});
  }
  const Id file = seacable_test::open_file(path);
  const Id dataset = seacable_test::open_dataset(file, "/runs");
  CHECK(seacable_test::dims_of(dataset) == std::vector<hsize_t>{19});
  CHECK(seacable_test::max_dims_of(dataset) == std::vector<hsize_t>{H5S_UNLIMITED});
  const Id plist(H5Dget_create_plist(dataset), H5Pclose);
  hsize_t chunk = 0;
  REQUIRE(H5Pget_layout(plist) == H5D_CHUNKED);
  H5Pget_chunk(plist, 1, &chunk);
  CHECK(chunk == 4);
  CHECK(H5Pget_nfilters(plist) == (deflate_level > 0 ? 2 : 0));
  CHECK(seacable_test::read_string_array_attribute(dataset, "units") ==
        std::vector<std::string>{"", "s", ""});
  auto back = read_runs(file, "/runs");
  REQUIRE(back.size() == 19);
  for (std::size_t i = 0; i < back.size(); ++i) {
    CHECK(back[i].run_id == static_cast<std::int64_t>(i));
    CHECK(back[i].wall_time == 0.25 * static_cast<double>(i));
    CHECK(std::string(back[i].message) == messages[i]);
  }
  reclaim(back);
}

TEST_CASE("a matrix stream grows by whole rows of a fixed width", "[io][hdf5]") {
  const seacable_test::TempDir dir;
  const auto path = dir / "matrix.h5";
  std::vector<double> expected;
  {
    auto file = h5::File::create(path);
    auto series = file.create_matrix_stream("tension", 3, h5::StreamOptions{5, 4});
    series.set_attribute("units", "N");
    for (int batch = 0; batch < 4; ++batch) {
      std::vector<double> rows;
      for (int r = 0; r < batch + 2; ++r) {
        for (int c = 0; c < 3; ++c)
          rows.push_back(100.0 * batch + 10.0 * r + c);
      }
      series.append(rows);
      expected.insert(expected.end(), rows.begin(), rows.end());
    }
    CHECK(series.rows() == 14);
    CHECK(series.columns() == 3);
    REQUIRE_THROWS_AS(series.append(std::vector<double>{1.0, 2.0}), ResultsError);
    CHECK(series.rows() == 14);
  }
  const Id file = seacable_test::open_file(path);
  const Id dataset = seacable_test::open_dataset(file, "/tension");
  CHECK(seacable_test::dims_of(dataset) == std::vector<hsize_t>{14, 3});
  CHECK(seacable_test::max_dims_of(dataset) == std::vector<hsize_t>{H5S_UNLIMITED, 3});
  CHECK(seacable_test::read_numbers<double>(file, "/tension", H5T_NATIVE_DOUBLE) == expected);
  CHECK(seacable_test::read_string_attribute(dataset, "units") == "N");
}

TEST_CASE("HDF5 failures become ResultsError naming the object and the file", "[io][hdf5]") {
  const seacable_test::TempDir dir;
  const auto path = dir / "errors.h5";
  auto file = h5::File::create(path);
  auto group = file.create_group("runs");

  const auto missing = message_of([&] { (void)group.open_dataset("nope"); });
  CHECK_THAT(missing, Catch::Matchers::Contains("open dataset '/runs/nope'"));
  CHECK_THAT(missing, Catch::Matchers::Contains(path.string()));
  CHECK_THAT(missing, Catch::Matchers::Contains("doesn't exist"));

  const auto nowhere = dir / "no" / "such" / "dir" / "results.h5";
  const auto create = message_of([&] { (void)h5::File::create(nowhere); });
  CHECK_THAT(create, Catch::Matchers::Contains("create file '" + nowhere.string() + "'"));
  CHECK_THAT(create, Catch::Matchers::Contains("No such file or directory"));

  group.write_dataset("time", std::vector<double>{0.0});
  const auto twice = message_of([&] { group.write_dataset("time", std::vector<double>{0.0}); });
  CHECK_THAT(twice, Catch::Matchers::Contains("create dataset '/runs/time'"));

  CHECK_THROWS_AS(group.create_matrix_stream("zero_columns", 0), ResultsError);
  CHECK_THROWS_AS(group.create_matrix_stream("no_chunk", 2, h5::StreamOptions{0, 0}), ResultsError);
  CHECK_THROWS_AS(group.create_matrix_stream("too_deflated", 2, h5::StreamOptions{16, 12}), ResultsError);
  // The layer keeps working after a failure: the error stack was cleared.
  CHECK(group.write_dataset("after", std::vector<double>{1.0}).dims() == std::vector<std::uint64_t>{1});
}

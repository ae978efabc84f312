// SPDX-License-Identifier: MIT
// Fixed-size tables written by row in any order (a study's run table), read back by the layer and by the
// C API, and the attribute readers that resume and `info` rely on.
#include <catch2/catch.hpp>
#include <cmath>

#include "hdf5_test_support.hpp"
#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"

using namespace seacable::io;
using seacable_test::TempDir;

namespace {
struct Row {
  std::int32_t status = 0;
  double value = 0;
  char note[16] = {};
};
hdf5::CompoundType<Row> row_type() {
  return hdf5::CompoundType<Row>{}
      .add("status", &Row::status)
      .add("value", &Row::value, "N")
      .add("note", &Row::note);
}
struct Outer {
  std::int64_t id = 0;
  Row inner{};
};
}  // namespace

TEST_CASE("a row table is allocated zero-filled and written by row in any order", "[io][hdf5]") {
  TempDir dir;
  const auto path = dir / "t.h5";
  {
    auto file = hdf5::File::create(path);
    auto table = file.create_row_table("runs", row_type(), 10);
    CHECK(table.rows() == 10);
    table.write(7, Row{1, 7.5, "seven"});
    const Row pair[2] = {{2, 2.5, "two"}, {1, 3.5, "three"}};
    table.write(2, std::span<const Row>(pair, 2));
    CHECK_THROWS_AS(table.write(10, Row{}), ResultsError);
    file.flush();
    // Readable by the C API while still open for writing: the storage exists from creation on.
    const auto raw = seacable_test::open_file(path);
    CHECK(seacable_test::dims_of(seacable_test::open_dataset(raw, "/runs")) == std::vector<hsize_t>{10});
  }
  auto file = hdf5::File::open(path, hdf5::File::Access::read_only);
  const auto rows = file.open_row_table("runs", row_type()).read_all();
  REQUIRE(rows.size() == 10);
  CHECK(rows[0].status == 0);  // never written: zero, the "pending" of a study
  CHECK(rows[2].value == 2.5);
  CHECK(std::string(rows[3].note) == "three");
  CHECK(rows[7].status == 1);
  CHECK(rows[9].value == 0.0);
}

TEST_CASE("a table reopened for writing keeps its rows and takes more", "[io][hdf5]") {
  TempDir dir;
  const auto path = dir / "t.h5";
  {
    auto file = hdf5::File::create(path);
    auto table = file.create_row_table("runs", row_type(), 4);
    table.write(0, Row{1, 1.0, "a"});
    file.set_attribute("digest", "abc123");
    file.set_attribute("runs", std::int64_t{4});
    file.set_attribute("confidence", 0.9);
    const std::vector<double> levels{50.0, 90.0};
    file.set_attribute("levels", std::span<const double>(levels));
    const std::vector<std::string> names{"x", "y.z"};
    file.set_attribute("factors", std::span<const std::string>(names));
  }
  {
    auto file = hdf5::File::open(path, hdf5::File::Access::read_write);
    CHECK(file.string_attribute("digest") == "abc123");
    CHECK(file.int_attribute("runs") == 4);
    CHECK(file.double_attribute("confidence") == 0.9);
    CHECK(file.doubles_attribute("levels") == std::vector<double>{50.0, 90.0});
    CHECK(file.strings_attribute("factors") == std::vector<std::string>{"x", "y.z"});
    CHECK(file.has_attribute("digest"));
    CHECK_FALSE(file.has_attribute("nothing"));
    CHECK_THROWS_AS(file.int_attribute("nothing"), ResultsError);
    auto table = file.open_row_table("runs", row_type());
    table.write(3, Row{2, 4.0, "d"});
  }
  const auto rows =
      hdf5::File::open(path, hdf5::File::Access::read_only).open_row_table("runs", row_type()).read_all();
  CHECK(rows[0].value == 1.0);
  CHECK(rows[3].status == 2);
}

TEST_CASE("a row matrix is NaN until written; an embedded struct becomes columns", "[io][hdf5]") {
  TempDir dir;
  const auto path = dir / "m.h5";
  {
    auto file = hdf5::File::create(path);
    auto matrix = file.create_row_matrix("p", 3, 2);
    const std::vector<double> row{1.0, 2.0};
    matrix.write(1, row);
    CHECK_THROWS_AS(matrix.write(0, std::vector<double>{1.0}), ResultsError);
    const auto outer =
        hdf5::CompoundType<Outer>{}.add("id", &Outer::id).embed(&Outer::inner, row_type(), "inner_");
    auto table = file.create_row_table("outer", outer, 1);
    table.write(0, Outer{5, Row{1, 9.0, "n"}});
  }
  const auto file = hdf5::File::open(path, hdf5::File::Access::read_only);
  const auto values = file.open_row_matrix("p").read(0, 3);
  REQUIRE(values.size() == 6);
  CHECK(std::isnan(values[0]));
  CHECK(values[2] == 1.0);
  CHECK(values[3] == 2.0);
  CHECK(std::isnan(values[5]));
  // The embedded fields are ordinary columns of the file, with their prefix.
  const auto raw = seacable_test::open_file(path);
  const auto value = seacable_test::read_numbers<double>(raw, "/p", H5T_NATIVE_DOUBLE);
  CHECK(value[3] == 2.0);
  const seacable_test::Id dataset = seacable_test::open_dataset(raw, "/outer");
  const seacable_test::Id type(H5Dget_type(dataset), H5Tclose);
  CHECK(H5Tget_member_index(type, "inner_value") >= 0);
  CHECK(H5Tget_member_index(type, "id") >= 0);
}

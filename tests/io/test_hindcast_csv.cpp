// SPDX-License-Identifier: MIT
// The hindcast CSV: times to seconds and months, and each fault at its line.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "seacable/io/hindcast_csv.hpp"

using namespace seacable;

namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

std::string fault(const std::string& text) {
  const auto path = write("seacable_hindcast_bad.csv", text);
  try {
    (void)io::read_hindcast_csv(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  FAIL("accepted");
  return {};
}

}  // namespace

TEST_CASE("a hindcast series reads its times as UTC seconds and months", "[io][hindcast]") {
  const auto path = write("seacable_hindcast.csv",
                          "# comment\ntime,hs,tp,direction_deg\n2025-01-31T21:00Z,1.5,8.0,90.0\n"
                          "2025-02-01T00:00,2.5,9.0,-45.0\n2025-02-01T03:00:00Z,3.0,9.5,0\n");
  const auto r = io::read_hindcast_csv(path);
  REQUIRE(r.size() == 3);
  // 2025-01-31 is day 20119 since 1970-01-01 (date -u -d 2025-01-31 +%s = 1738281600).
  CHECK(r[0].time == 1738281600.0 + 21 * 3600.0);
  CHECK(r[1].time - r[0].time == 3 * 3600.0);
  CHECK(r[2].time - r[1].time == 3 * 3600.0);
  CHECK(r[0].month == 1);
  CHECK(r[1].month == 2);
  CHECK(r[1].heading == Approx(-3.14159265358979 / 4));
  CHECK(r[2].hs == 3.0);
}

TEST_CASE("hindcast faults name the line", "[io][hindcast]") {
  const std::string header = "time,hs,tp,direction_deg\n";
  CHECK_THAT(fault("time,hs,tp\n"), Catch::Contains(":1: expected the header"));
  CHECK_THAT(fault(header + "2025-13-01T00:00Z,1,8,0\n"), Catch::Contains(":2: time '2025-13-01T00:00Z'"));
  CHECK_THAT(fault(header + "2025-01-01T00:00Z,1,8\n"), Catch::Contains(":2: expected 4 fields"));
  CHECK_THAT(fault(header + "2025-01-01T00:00Z,x,8,0\n"), Catch::Contains(":2: 'x' is not a number"));
  CHECK_THAT(fault(header + "2025-01-01T00:00Z,0,8,0\n"), Catch::Contains(":2: expected hs > 0"));
  CHECK_THAT(fault(header + "2025-01-01T03:00Z,1,8,0\n2025-01-01T00:00Z,1,8,0\n"),
             Catch::Contains(":3: times must increase"));
}

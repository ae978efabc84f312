// SPDX-License-Identifier: MIT
// Malformed model files under tests/data/bad/: each must be rejected with a message that names the right
// line and key path (and, where it helps, the expectation), and nothing else may be accepted.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_model.hpp"

namespace {

struct BadCase {
  const char* file;      // under tests/data/bad/, without .toml
  std::size_t line;      // the line holding the fault (the table header for a missing key)
  const char* key;       // the key path the message must name ("" for TOML syntax errors)
  const char* fragment;  // text the message must contain
};

// Each file differs from tests/data/good/minimal_lift.toml by one fault.
const BadCase bad_cases[] = {
    {"negative_segments", 31, "lines[0].segments", "expected an integer in [1, 100000]"},
    {"fractional_segments", 31, "lines[0].segments", "expected an integer in [1, 100000]"},
    {"zero_mass", 22, "points[1].mass", "expected a number > 0 (kg)"},
    {"negative_diameter", 8, "line_types[0].diameter", "expected a number > 0 (m)"},
    {"zero_ea", 10, "line_types[0].ea", "expected a number > 0 (N)"},
    {"zero_density", 5, "environment.water_density", "expected a number in [900, 1100] (kg/m^3)"},
    {"zero_mass_per_length", 9, "line_types[0].mass_per_length", "expected a number > 0 (kg/m)"},
    {"negative_time_step", 35, "simulation.time_step", "expected a number > 0 (s)"},
    {"zero_time_step", 35, "simulation.time_step", "expected a number > 0 (s)"},
    {"time_step_above_duration", 35, "simulation.time_step",
     "expected a time step <= simulation.duration (100 s)"},
    {"body_below_seabed", 21, "points[1].position", "expected z >= -100 m"},
    {"line_cannot_reach", 30, "lines[0].length", "expected >= 53.5227 m: the end points are 60 m apart"},
    {"unknown_key_typo", 31, "lines[0].segmnts", "did you mean \"segments\"?"},
    {"unknown_table", 36, "simulaton", "did you mean \"simulation\"?"},
    {"missing_length", 25, "lines[0].length", "missing required key"},
    {"missing_environment", 1, "environment", "missing required table"},
    {"string_for_number", 4, "environment.water_depth", "expected a number in (0, 12000] (m)"},
    {"bad_kind", 20, "points[1].kind", "expected one of \"fixed\", \"prescribed\", \"free\""},
    {"unknown_line_type", 27, "lines[0].line_type", "did you mean \"wire\"?"},
    {"unknown_end_point", 28, "lines[0].end_a", "did you mean \"payload\"?"},
    {"position_two_numbers", 16, "points[0].position", "expected an array of 3 numbers (m)"},
    {"duplicate_point_name", 19, "points[1].name", "a name not already used by points[0]"},
    {"mass_on_fixed_point", 17, "points[0].mass", "no body properties on a fixed or prescribed point"},
    {"ramp_longer_than_run", 35, "simulation.ramp", "expected a ramp <= simulation.duration"},
    {"buoy_beyond_line_end", 39, "buoys[0].arc_length", "expected < 60 m, the length of line \"lift_wire\""},
    {"buoy_on_unknown_line", 38, "buoys[0].line", "did you mean \"lift_wire\"?"},
    {"drum_without_winch", 40, "lines[1].drum",
     "expected the name of a line with a [lines.winch] of its own"},
    {"toml_syntax_error", 31, "", "TOML syntax error"},
    {"angle_out_of_range", 38, "current.heading_deg", "expected a number in [-360, 360] (deg)"},
    {"ea_and_table", 11, "line_types[0].tension_strain", "either ea or tension_strain, not both"},
    {"table_not_monotonic", 10, "line_types[0].tension_strain[2]", "strain and tension both greater"},
    {"free_body_without_mass", 18, "points[1].mass", "a mass > 0 kg for a free body"},
    {"lines_not_array_of_tables", 2, "lines", "expected an array of tables"},
    {"current_table_mismatch", 39, "current.speeds", "as many speeds as depths (2)"},
    {"seabed_slope_too_steep", 37, "seabed.slope_deg", "expected a number in [0, 45) (deg)"},
    {"same_end_points", 29, "lines[0].end_b", "expected a point other than end_a"},
};

}  // namespace

TEST_CASE("every malformed input names its line and key", "[io][input]") {
  REQUIRE(std::size(bad_cases) >= 25);
  for (const BadCase& c : bad_cases) {
    const std::string path = std::string(SEACABLE_TEST_DATA) + "/bad/" + c.file + ".toml";
    INFO(path);
    REQUIRE(std::filesystem::exists(path));
    try {
      (void)seacable::io::load_model(path);
      FAIL("accepted a malformed file");
    } catch (const seacable::io::InputError& e) {
      const auto diagnostics = e.diagnostics().sorted();
      INFO(e.what());
      bool found = false;
      for (const auto& d : diagnostics) {
        CHECK(d.file == path);
        if (d.line == c.line && d.key == c.key && d.text().find(c.fragment) != std::string::npos)
          found = true;
      }
      CHECK(found);
    }
  }
}

TEST_CASE("every bad file is covered by the table", "[io][input]") {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SEACABLE_TEST_DATA) + "/bad"))
    if (entry.path().extension() == ".toml") ++files;
  CHECK(files == std::size(bad_cases));
}

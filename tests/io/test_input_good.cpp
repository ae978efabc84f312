// SPDX-License-Identifier: MIT
// Valid model files are read into the model exactly, with SI units and radians, and defaults applied.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_model.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {
// Values read from a file go through one multiplication at most (degrees to radians).
constexpr double read_tolerance = 1e-14;
const double degree = std::numbers::pi / 180.0;

std::string data(const std::string& name) {
  return std::string(SEACABLE_TEST_DATA) + "/" + name;
}
}  // namespace

TEST_CASE("a file with every key is read value for value", "[io][input]") {
  const auto input = io::load_model(data("good/every_key.toml"));
  const model::Model& m = input.model;
  CHECK(m.title == "every key");
  CHECK(m.environment.water_depth == 375.0);
  CHECK(m.environment.gravity == 9.81);
  CHECK(m.environment.seabed.stiffness == 2.0e5);
  CHECK_THAT(m.environment.seabed.slope, WithinRel(2.0 * degree, read_tolerance));
  CHECK_THAT(m.environment.seabed.slope_heading, WithinRel(std::numbers::pi / 2, read_tolerance));
  CHECK(m.environment.seabed.friction_velocity == 0.02);
  CHECK(m.environment.current.profile == model::CurrentProfile::table);
  CHECK_THAT(m.environment.current.heading, WithinRel(std::numbers::pi / 4, read_tolerance));
  CHECK(m.environment.current.speeds == std::vector<double>{1.0, 0.6, 0.1});
  REQUIRE(m.line_types.size() == 2);
  CHECK(m.line_types[0].axial_damping_ratio == 0.8);
  CHECK(m.line_types[0].ca_tangential == 0.1);
  CHECK(m.line_types[1].tension_strain.size() == 3);
  CHECK(m.line_types[1].tension_strain[2][1] == 8.0e6);
  CHECK(m.line_types[1].ei == 2.0e3);
  REQUIRE(m.points.size() == 3);
  CHECK(m.points[0].kind == model::PointKind::fixed);
  CHECK(m.points[1].kind == model::PointKind::prescribed);
  REQUIRE(m.points[1].motion.has_value());
  CHECK(m.points[1].motion->period == 12.0);
  CHECK_THAT(m.points[1].motion->phase.x(), WithinRel(std::numbers::pi / 2, read_tolerance));
  CHECK_THAT(m.points[1].motion->phase.z(), WithinRel(-std::numbers::pi / 2, read_tolerance));
  CHECK(m.points[2].added_mass == Eigen::Vector3d(2500.0, 2500.0, 2500.0));
  CHECK(m.points[2].cd.z() == 1.5);
  REQUIRE(m.lines.size() == 2);
  CHECK(m.lines[1].segments == 30);
  REQUIRE(m.buoys.size() == 1);
  CHECK(m.buoys[0].added_mass == 73694.0);
  CHECK(m.simulation.time_step == 0.005);
  CHECK(m.simulation.integrator == model::Integrator::explicit_);
  CHECK(m.simulation.analysis == model::Analysis::frequency);
  CHECK(m.simulation.output_interval == 0.2);
  CHECK(input.text.find("every key") != std::string::npos);
}

TEST_CASE("absent optional keys take their documented defaults", "[io][input]") {
  const model::Model m = io::load_model(data("good/minimal_lift.toml")).model;
  CHECK(m.environment.water_density == 1025.0);
  CHECK(m.environment.gravity == 9.80665);
  CHECK(m.environment.current.surface_speed == 0.0);
  CHECK(m.line_types[0].cd_normal == 1.2);
  CHECK_FALSE(m.line_types[0].axial_damping_ratio.has_value());
  CHECK_FALSE(m.simulation.time_step.has_value());
  CHECK(m.simulation.integrator == model::Integrator::implicit);
  CHECK(m.points[1].cd == Eigen::Vector3d::Ones());
}

TEST_CASE("several faults in one file are all reported, in line order", "[io][input]") {
  const std::string text = R"(
[environment]
water_depth = -5.0
water_dpth = 100.0

[[line_types]]
name = "wire"
diameter = 0.0
mass_per_length = 7.2
ea = 1.57e7
mbl = 1.9e6

[[points]]
name = "top"
kind = "fixed"
position = [0.0, 0.0, 0.0]

[[points]]
name = "bottom"
kind = "free"
position = [0.0, 0.0, -50.0]
mass = 100.0

[[lines]]
name = "l"
line_type = "wire"
end_a = "bottom"
end_b = "top"
length = 60.0
segments = 0

[simulation]
duration = 10.0
ramp = 20.0
)";
  try {
    (void)io::parse_model(text, "inline.toml");
    FAIL("accepted");
  } catch (const io::InputError& e) {
    const auto d = e.diagnostics().sorted();
    REQUIRE(d.size() == 5);
    CHECK(d[0].line == 3);
    CHECK(d[0].key == "environment.water_depth");
    CHECK(d[1].line == 4);
    CHECK(d[1].text() == "inline.toml:4: environment.water_dpth: unknown key; did you mean \"water_depth\"?");
    CHECK(d[2].key == "line_types[0].diameter");
    CHECK(d[3].key == "lines[0].segments");
    CHECK(d[3].line == 30);
    CHECK(d[4].text() ==
          "inline.toml:34: simulation.ramp = 20: expected a ramp <= simulation.duration (10 s)");
  }
}

TEST_CASE("a missing file is an input error naming the file", "[io][input]") {
  try {
    (void)io::load_model(data("does_not_exist.toml"));
    FAIL("accepted");
  } catch (const io::InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("does_not_exist.toml: cannot open"));
  }
}

TEST_CASE("docs/input-format.md carries the key reference generated from the schema", "[io][docs]") {
  std::ifstream in(std::string(SEACABLE_SOURCE_DIR) + "/docs/input-format.md");
  REQUIRE(in);
  std::stringstream doc;
  doc << in.rdbuf();
  // If this fails, regenerate with scripts/update-docs.
  CHECK(doc.str().find(io::input_reference_markdown()) != std::string::npos);
}

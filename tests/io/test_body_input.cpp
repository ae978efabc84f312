// SPDX-License-Identifier: MIT
// [[bodies]] input (issue 18): every key read in SI units and radians, and faults named by line and key.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/study/plan.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

// A platform on one line, with every body key; {INERTIA}, {END} and {INTEGRATOR} are replaced per test.
const std::string platform = R"(title = "body"
[environment]
water_depth = 100.0

[[line_types]]
name = "wire"
diameter = 0.02
mass_per_length = 1.0
ea = 1.0e7
mbl = 1.0e6

[[points]]
name = "hook"
kind = "fixed"
position = [0.0, 0.0, -10.0]

[[bodies]]
name = "unit"
kind = "free"
position = [0.0, 0.0, -20.0]
orientation_deg = [10.0, -5.0, 90.0]
mass = 2000.0
centre_of_gravity = [0.0, 0.0, -0.1]
inertia = {INERTIA}
volume = 1.0
centre_of_buoyancy = [0.0, 0.0, 0.2]
added_mass = [1000, 1000, 2000, 100, 100, 50]
linear_damping = [1, 2, 3, 4, 5, 6]
quadratic_damping = [6, 5, 4, 3, 2, 1]
drag_area = [1.0, 1.0, 2.0]
cd = [1.0, 1.1, 1.2]

[[bodies.connections]]
name = "lift"
position = [0.0, 0.0, 0.5]

[[lines]]
name = "sling"
line_type = "wire"
end_a = "{END}"
end_b = "hook"
length = 9.0
segments = 5

[simulation]
duration = 10.0
integrator = "{INTEGRATOR}"
)";

std::string with(std::string text, const std::string& inertia, const std::string& end,
                 const std::string& integrator) {
  const std::pair<std::string, std::string> fills[] = {
      {"{INERTIA}", inertia}, {"{END}", end}, {"{INTEGRATOR}", integrator}};
  for (const auto& [from, to] : fills)
    text.replace(text.find(from), from.size(), to);
  return text;
}

/// The one diagnostic of a rejected text must name this line and key and contain the fragment.
void rejected(const std::string& text, std::size_t line, const std::string& key,
              const std::string& fragment) {
  try {
    (void)io::parse_model(text, "body.toml");
    FAIL("accepted");
  } catch (const io::InputError& e) {
    INFO(e.what());
    bool found = false;
    for (const auto& d : e.diagnostics().sorted())
      found |= d.line == line && d.key == key && d.text().find(fragment) != std::string::npos &&
               d.text().find("body.toml:" + std::to_string(line)) == 0;
    CHECK(found);
  }
}

}  // namespace

TEST_CASE("a [[bodies]] table is read key for key", "[io][input][body]") {
  const auto m = io::parse_model(with(platform, "[500, 600, 700]", "unit.lift", "explicit"), "body.toml");
  REQUIRE(m.bodies.size() == 1);
  const auto& b = m.bodies[0];
  const double degree = std::numbers::pi / 180.0;
  CHECK(b.kind == model::BodyKind::free);
  CHECK_THAT(b.orientation.x(), WithinRel(10.0 * degree, 1e-14));
  CHECK_THAT(b.orientation.z(), WithinRel(90.0 * degree, 1e-14));
  CHECK(b.inertia == std::vector<double>{500, 600, 700});
  CHECK(b.centre_of_buoyancy->z() == 0.2);
  CHECK(b.added_mass.size() == 6);
  CHECK(b.quadratic_damping[0] == 6.0);
  CHECK(b.cd.y() == 1.1);
  REQUIRE(b.connections.size() == 1);
  CHECK(b.connections[0].position.z() == 0.5);
  // The line's end A is the connection at the body's initial pose: (0, 0, 0.5) turned by roll and pitch.
  const auto end = m.end_position("unit.lift");
  REQUIRE(end);
  CHECK_THAT(end->z(), WithinRel(-20.0 + 0.5 * std::cos(10.0 * degree) * std::cos(5.0 * degree), 1e-14));
}

TEST_CASE("faulty bodies are named by line and key", "[io][input][body]") {
  // Line numbers count from the top of `platform`: inertia on 24, end_a on 40.
  rejected(with(platform, "[500, 600]", "unit.lift", "explicit"), 24, "bodies[0].inertia",
           "3 values (the diagonal) or 9");
  rejected(with(platform, "[500, -600, 700]", "unit.lift", "explicit"), 24, "bodies[0].inertia",
           "symmetric positive definite");
  rejected(with(platform, "[500, 600, 700]", "unit.lfit", "explicit"), 40, "lines[0].end_a",
           "did you mean \"unit.lift\"?");
  CHECK_NOTHROW(io::parse_model(with(platform, "[500, 600, 700]", "unit.lift", "implicit"), "body.toml"));
}

TEST_CASE("body keys are study factors by path: mass, CoG, inertia, connection points", "[io][study][body]") {
  // studies/suspended_platform.toml with its drum factor replaced by four body factors.
  std::string text =
      io::read_input_file(std::string(SEACABLE_SOURCE_DIR) + "/studies/suspended_platform.toml");
  const std::string drum = "path = \"lines[cable_4].payout.speed_scale\"\nvalues = [1.0, 1.035, 1.05, 1.10]";
  const auto at = text.find(drum);
  REQUIRE(at != std::string::npos);
  text.replace(at, drum.size(),
               "path = \"bodies[platform].mass\"\nvalues = [1.2e4, 1.5e4]\n"
               "[[study.factors]]\npath = \"bodies[platform].centre_of_gravity[2]\"\nvalues = [0.0, -0.3]\n"
               "[[study.factors]]\npath = \"bodies[platform].inertia[2]\"\nvalues = [0.8e4, 1.0e4]\n"
               "[[study.factors]]\npath = \"bodies[platform].connections[corner_1].position[0]\"\n"
               "values = [2.0, 2.05]");
  const auto input = io::parse_study(text, "platform.toml");
  const study::Plan plan(input.study);
  REQUIRE(plan.designs() == 16);
  const auto last = input.models.model_for(plan.design_point(plan.designs() - 1));
  const auto& b = last.bodies[0];
  CHECK(b.mass == 1.5e4);
  CHECK(b.centre_of_gravity.z() == -0.3);
  CHECK(b.inertia[2] == 1.0e4);
  CHECK(b.connections[0].position.x() == 2.05);
  CHECK(input.base.bodies[0].mass == 1.2e4);
}

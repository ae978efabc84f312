// SPDX-License-Identifier: MIT
// A physical optimum in closed form, through the whole path of `seacable optimize` (study file, schema,
// model per design, statics and dynamics, metrics, statistics, NLopt): the largest buoy that keeps the
// wire above it at a required tension, found as the design of least top tension.
#include <catch2/catch.hpp>
#include <numbers>

#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/optimize_runs.hpp"

using namespace seacable;
using Catch::Matchers::WithinRel;

namespace {

// 100 m of 47 mm wire (7.2 kg/m) hanging from a fixed top with a 2 t, 0.5 m^3 module at its end, in still
// water; a 100 kg buoy of volume V clamped 40 m above the module. Minimise the top tension (which falls as
// the buoy grows) with every segment's tension at least 5 kN: the constraint is active at the segment just
// above the buoy.
constexpr const char* study_text = R"(
title = "buoy that unloads a hanging wire down to a required tension"
[environment]
water_depth = 500.0
[[line_types]]
name = "wire"
diameter = 0.047
mass_per_length = 7.2
ea = 1.57e7
mbl = 1.5e6
axial_damping_ratio = 0.5
[[points]]
name = "top"
kind = "fixed"
position = [0.0, 0.0, 0.0]
[[points]]
name = "module"
kind = "free"
position = [0.0, 0.0, -100.0]
mass = 2000.0
volume = 0.5
[[lines]]
name = "wire"
line_type = "wire"
end_a = "module"
end_b = "top"
length = 100.0
segments = 10
[[buoys]]
name = "buoy"
line = "wire"
arc_length = 40.0
mass = 100.0
volume = 1.0
[simulation]
duration = 4.0
[study]
name = "buoy sizing"
realisations = 1
[optimize]
algorithm = "LN_COBYLA"
max_evaluations = 60
xtol_rel = 1e-6
[[optimize.variables]]
path = "buoys[buoy].volume"
bounds = [0.2, 2.0]
start = 0.5
[optimize.objective]
metric = "static_top_tension"
statistic = "mean"
[[optimize.constraints]]
metric = "min_tension"
statistic = "mean"
require = "at_least"
limit = 5000.0
)";

}  // namespace

TEST_CASE("optimize: the buoy volume that unloads a hanging wire to its required tension", "[optimize]") {
  const auto input = io::parse_study(study_text, "buoy_sizing.toml");
  const study::Plan plan(input.study);
  const auto settings = io::optimize_settings(input, plan);
  const study::MpiSession one;
  const auto r = optimize::run(one, settings, io::optimize_run_function(input, plan));
  REQUIRE(r.best >= 0);
  const auto& best = r.history[static_cast<std::size_t>(r.best)];
  REQUIRE(best.feasible);
  // Closed form. In still water the lumped-mass tension of segment j (from the module) at rest is the
  // submerged weight below its midpoint: module + w s_mid (half of each end segment's weight lumped at its
  // end node). The segment just above the buoy (the 5th, midpoint 45 m) carries module + 45 w - B, so the
  // largest net buoyancy with every tension >= 5 kN is B = module + 45 w - 5000, B = (1025 V - 100) g.
  const double g = 9.80665, rho = 1025.0;
  const double w = (7.2 - rho * std::numbers::pi * 0.047 * 0.047 / 4) * g;  // N/m submerged
  const double module = (2000.0 - rho * 0.5) * g;
  const double buoyancy = module + 45.0 * w - 5000.0;
  const double volume = (buoyancy / g + 100.0) / rho;
  // Measured: within 1e-6 of it (the dynamic run from the static state stays at rest to solver precision;
  // COBYLA stops at xtol_rel 1e-6). 1e-4 leaves that margin, well inside the issue's 0.5 %.
  constexpr double tolerance = 1e-4;
  CHECK_THAT(best.x[0], WithinRel(volume, tolerance));
  CHECK_THAT(best.constraints[0], WithinRel(5000.0, tolerance));
}

TEST_CASE("optimize: [optimize] faults are reported with their keys", "[optimize]") {
  std::string text = study_text;
  text.replace(text.find("bounds = [0.2, 2.0]"), 19, "bounds = [2.0, 0.2]");
  text.replace(text.find("metric = \"min_tension\""), 22, "metric = \"min_tensoin\"");
  text.replace(text.find("path = \"buoys[buoy].volume\""), 27, "path = \"buoys[buoy].volumes\"");
  try {
    (void)io::parse_study(text, "bad.toml");
    FAIL("no InputError");
  } catch (const io::InputError& e) {
    const auto message = e.diagnostics().text();
    CHECK_THAT(message,
               Catch::Contains("optimize.variables[0].bounds") && Catch::Contains("lowest < highest"));
    CHECK_THAT(message, Catch::Contains("optimize.constraints[0].metric") && Catch::Contains("min_tension"));
    CHECK_THAT(message, Catch::Contains("optimize.variables[0].path"));
  }
}

TEST_CASE("optimize: each design variant of the study is optimised on its own", "[optimize]") {
  // Two buoy masses as the outer discrete cases: each has its own closed-form volume (as above).
  std::string text = study_text;
  const std::string factor = "\n[[study.factors]]\npath = \"buoys[buoy].mass\"\nvalues = [100.0, 300.0]\n";
  text.insert(text.find("[optimize]"), factor);
  const auto input = io::parse_study(text, "buoy_masses.toml");
  const study::Plan plan(input.study);
  const auto settings = io::optimize_settings(input, plan);
  const study::MpiSession one;
  const auto r = optimize::run(one, settings, io::optimize_run_function(input, plan));
  REQUIRE(r.starts.size() == 2);
  const double g = 9.80665, rho = 1025.0;
  const double w = (7.2 - rho * std::numbers::pi * 0.047 * 0.047 / 4) * g;
  const double buoyancy = (2000.0 - rho * 0.5) * g + 45.0 * w - 5000.0;
  for (const auto& st : r.starts) {
    const double mass = st.design == 0 ? 100.0 : 300.0;
    REQUIRE(st.best >= 0);
    CHECK_THAT(r.history[static_cast<std::size_t>(st.best)].x[0],
               WithinRel((buoyancy / g + mass) / rho, 1e-4));
  }
}

TEST_CASE("optimize: discrete cases keep their own buoys and are each optimised in theirs", "[optimize]") {
  // A second buoy of the same make clamped 20 m above the module, and a variable for its volume. Case
  // "upper" keeps only the 40 m buoy, case "lower" only the 20 m one: each optimises the one variable it
  // has, the other staying at its start value.
  std::string text = study_text;
  const std::string spare =
      "[[buoys]]\nname = \"spare\"\nline = \"wire\"\narc_length = 20.0\nmass = 100.0\nvolume = 1.0\n";
  text.insert(text.find("[simulation]"), spare);
  const std::string more =
      "[[optimize.variables]]\npath = \"buoys[spare].volume\"\nbounds = [0.2, 2.0]\n"
      "start = 0.6\n[[optimize.cases]]\nname = \"upper\"\nbuoys = [\"buoy\"]\n"
      "[[optimize.cases]]\nname = \"lower\"\nbuoys = [\"spare\"]\n";
  text.insert(text.find("[optimize.objective]"), more);
  const auto input = io::parse_study(text, "buoy_cases.toml");
  const study::Plan plan(input.study);
  const auto settings = io::optimize_settings(input, plan);
  REQUIRE(settings.designs == 2);
  const study::MpiSession one;
  const auto r = optimize::run(one, settings, io::optimize_run_function(input, plan));
  REQUIRE(r.design_best.size() == 2);
  // As above: the segment just above the one buoy (its midpoint 45 m or 25 m from the module) carries
  // the module and the wire below that midpoint less the buoy's net buoyancy.
  const double g = 9.80665, rho = 1025.0;
  const double w = (7.2 - rho * std::numbers::pi * 0.047 * 0.047 / 4) * g;
  const double module = (2000.0 - rho * 0.5) * g;
  const auto volume = [&](double midpoint) { return ((module + midpoint * w - 5000.0) / g + 100.0) / rho; };
  const auto& upper = r.history[static_cast<std::size_t>(r.design_best[0])];
  const auto& lower = r.history[static_cast<std::size_t>(r.design_best[1])];
  REQUIRE((upper.feasible && lower.feasible));
  CHECK_THAT(upper.x[0], WithinRel(volume(45.0), 1e-4));  // tolerance as in the single-buoy case above
  CHECK(upper.x[1] == 0.6);                               // left out: not varied
  CHECK(lower.x[0] == 0.5);
  CHECK_THAT(lower.x[1], WithinRel(volume(25.0), 1e-4));
  // Every evaluation of a case leaves the other case's buoy variable at its start value.
  for (const auto& e : r.history)
    CHECK(e.x[e.design == 0 ? 1 : 0] == (e.design == 0 ? 0.6 : 0.5));
}

TEST_CASE("optimize: [[optimize.cases]] faults are reported with their keys", "[optimize]") {
  std::string text = study_text;
  text.insert(text.find("[optimize.objective]"),
              "[[optimize.cases]]\nname = \"a\"\nbuoys = [\"bouy\"]\npaths = [\"buoys[buoy].mass\"]\n"
              "[[optimize.cases]]\nname = \"a\"\nbuoys = []\npaths = [\"buoys[buoy].mass\"]\nvalues = [1.0]\n"
              "[[optimize.cases]]\nname = \"c\"\npaths = [\"buoys[buoy].volume\"]\nvalues = [1.0]\n");
  try {
    (void)io::parse_study(text, "bad_cases.toml");
    FAIL("no InputError");
  } catch (const io::InputError& e) {
    const auto message = e.diagnostics().text();
    CHECK_THAT(message, Catch::Contains("optimize.cases[0].buoys[0]") && Catch::Contains("no buoy"));
    CHECK_THAT(message, Catch::Contains("optimize.cases[0].values") && Catch::Contains("one value per path"));
    CHECK_THAT(message, Catch::Contains("optimize.cases[1].name") && Catch::Contains("already"));
    CHECK_THAT(message, Catch::Contains("optimize.cases[1].paths[0]") && Catch::Contains("leaves out"));
    CHECK_THAT(message, Catch::Contains("optimize.cases[2].paths[0]") && Catch::Contains("overwritten"));
  }
}

TEST_CASE("optimize: a case may choose the line type, each case reaching its own optimum", "[optimize]") {
  // The same wire, and a heavier one (9 kg/m) as a second case: the closed form above with its weight.
  std::string text = study_text;
  text.insert(text.find("[[points]]"),
              "[[line_types]]\nname = \"heavy\"\ndiameter = 0.047\nmass_per_length = 9.0\nea = 1.57e7\n"
              "mbl = 1.5e6\naxial_damping_ratio = 0.5\n");
  text.insert(text.find("[optimize.objective]"),
              "[[optimize.cases]]\nname = \"wire\"\n[[optimize.cases]]\nname = \"heavy wire\"\n"
              "paths = [\"lines[wire].line_type\"]\nvalues = [\"heavy\"]\n");
  const auto input = io::parse_study(text, "line_types.toml");
  const study::Plan plan(input.study);
  const auto settings = io::optimize_settings(input, plan);
  const study::MpiSession one;
  const auto r = optimize::run(one, settings, io::optimize_run_function(input, plan));
  REQUIRE(r.design_best.size() == 2);
  const double g = 9.80665, rho = 1025.0, area = std::numbers::pi * 0.047 * 0.047 / 4;
  const double module = (2000.0 - rho * 0.5) * g;
  for (const auto& [design, mass_per_length] : {std::pair{0, 7.2}, std::pair{1, 9.0}}) {
    const double w = (mass_per_length - rho * area) * g;
    const double volume = ((module + 45.0 * w - 5000.0) / g + 100.0) / rho;
    const auto& best = r.history[static_cast<std::size_t>(r.design_best[static_cast<std::size_t>(design)])];
    REQUIRE(best.feasible);
    CHECK_THAT(best.x[0], WithinRel(volume, 1e-4));  // as the single-case test
  }
}

// SPDX-License-Identifier: MIT
// Reading study files: the good one as written, and every kind of fault with its line, key and message.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/study/plan.hpp"

using namespace seacable;

namespace {

std::string small_study() {
  std::ifstream in(std::string(SEACABLE_TEST_DATA) + "/good/study_small.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The study with `from` replaced by `to` (which must occur).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = small_study();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The messages of a rejected study, one per line.
std::string rejection(const std::string& text) {
  try {
    (void)io::parse_study(text, "study.toml");
  } catch (const io::InputError& e) {
    return e.diagnostics().text();
  }
  FAIL("the study was accepted");
  return {};
}

}  // namespace

TEST_CASE("the small study reads as written", "[io][study]") {
  const auto input = io::parse_study(small_study(), "study.toml");
  const auto& s = input.study;
  CHECK(s.name == "small");
  CHECK(s.seed == 7);
  CHECK(s.realisations == 6);
  REQUIRE(s.factors.size() == 1);
  CHECK(s.factors[0].path == "points[unit].mass");
  REQUIRE(s.sea_states.size() == 2);
  CHECK(s.sea_states[1].hs == 4.0);
  CHECK(s.sea_states[1].heading == Approx(3.14159265358979 / 2));
  const study::Plan plan(s);
  CHECK(plan.runs() == 24);
  // A design variant's model has the factor's value at its path, and nothing else changed.
  const auto variant = input.models.model_for(plan.design_point(1));
  CHECK(variant.find_point("unit")->mass == 3000.0);
  CHECK(input.base.find_point("unit")->mass == 2000.0);
  CHECK(variant.lines[0].length == input.base.lines[0].length);
}

TEST_CASE("factors reach keys by index, by name, inside vectors, and in tables not written yet",
          "[io][study]") {
  const auto text =
      edited("[[study.factors]]\npath = \"points[unit].mass\"\nvalues = [2000.0, 3000.0]",
             "[[study.factors]]\npath = \"lines[0].segments\"\nvalues = [8, 12]\n"
             "[[study.factors]]\npath = \"points[unit].added_mass[2]\"\nvalues = [3000.0, 4500.5]\n"
             "[[study.factors]]\npath = \"sea.spectrum.gamma\"\nrange = [1.0, 5.0]\ncount = 3\n"
             "[[study.factors]]\npath = \"simulation.integrator\"\nvalues = [\"implicit\"]");
  const auto input = io::parse_study(text, "study.toml");
  const study::Plan plan(input.study);
  REQUIRE(plan.designs() == 2 * 2 * 3 * 1);
  const auto last = input.models.model_for(plan.design_point(plan.designs() - 1));
  CHECK(last.lines[0].segments == 12);
  CHECK(last.find_point("unit")->added_mass.z() == 4500.5);
  CHECK(last.sea->spectrum->gamma == Approx(5.0));
  const auto middle = input.models.model_for(plan.design_point(1));
  CHECK(middle.sea->spectrum->gamma == Approx(3.0));
}

TEST_CASE("a factor path the model does not have is refused at its line", "[io][study]") {
  const auto message = rejection(edited("path = \"points[unit].mass\"", "path = \"points[unti].mass\""));
  CHECK_THAT(message, Catch::Contains("study.toml:") && Catch::Contains("study.factors[0].path"));
  CHECK_THAT(message, Catch::Contains("no element of points is named \"unti\"; did you mean \"unit\"?"));
  CHECK_THAT(rejection(edited("path = \"points[unit].mass\"", "path = \"lines[4].length\"")),
             Catch::Contains("none at index 4"));
  CHECK_THAT(rejection(edited("path = \"points[unit].mass\"", "path = \"points..mass\"")),
             Catch::Contains("is not a key path"));
}

TEST_CASE("a value that breaks a design variant names the variant and the factor's line", "[io][study]") {
  const auto message = rejection(edited("values = [2000.0, 3000.0]", "values = [2000.0, -3000.0]"));
  CHECK_THAT(message, Catch::Contains("in design variant 1 (points[unit].mass = -3000)"));
  CHECK_THAT(message, Catch::Contains("points[1].mass"));
  // The factor is declared on line 65 of the file (its [[study.factors]] table).
  CHECK_THAT(message, Catch::StartsWith("study.toml:65: points[1].mass = -3000"));
}

TEST_CASE("the design rule must fit its factors", "[io][study]") {
  CHECK_THAT(
      rejection(edited("realisations = 6", "realisations = 6\ndesign = \"cases\"\ncases = [[1.0, 2.0]]")),
      Catch::Contains("expected 1 values, one per factor, found 2"));
  CHECK_THAT(rejection(edited("realisations = 6", "realisations = 6\ndesign = \"latin_hypercube\"")),
             Catch::Contains("expected samples >= 1"));
  CHECK_THAT(rejection(edited("realisations = 6", "realisations = 6\ndesign = \"sobol\"\nsamples = 8")),
             Catch::Contains("expected low < high"));
  CHECK_THAT(
      rejection(edited("values = [2000.0, 3000.0]", "values = [2000.0]\nrange = [1.0, 2.0]\ncount = 2")),
      Catch::Contains("either values or range and count"));
}

TEST_CASE("sea states need a spectrum to set, and scatter rows must be sound", "[io][study]") {
  auto text = edited(
      "[sea.spectrum]\nkind = \"jonswap\"\nhs = 2.0\ntp = 8.0\n\n[sea.realisation]\ncomponents = 60\n", "");
  // Without a sea the vessel has nothing to respond to: it goes too.
  const auto vessel = text.find("[vessel]");
  text.erase(vessel, text.find("[simulation]") - vessel);
  CHECK_THAT(rejection(text), Catch::Contains("expected a [sea.spectrum]"));
  CHECK_THAT(rejection(edited("hs = [2.0, 4.0]\ntp = [9.0]", "scatter = [[2.0, 9.0, 1.5]]")),
             Catch::Contains("probability in [0, 1]"));
  CHECK_THAT(rejection(edited("hs = [2.0, 4.0]\ntp = [9.0]", "hs = [2.0]")),
             Catch::Contains("expected hs and tp"));
}

TEST_CASE("unknown study keys and metrics get a suggestion; every fault is reported at once", "[io][study]") {
  const auto message =
      rejection(edited("realisations = 6", "realisation = 6\nmetrics = [\"top_tension_mx\"]"));
  CHECK_THAT(message,
             Catch::Contains("study.realisation") && Catch::Contains("did you mean \"realisations\"?"));
  CHECK_THAT(message, Catch::Contains("did you mean \"top_tension_max\"?"));
  CHECK_THAT(rejection(edited("time_series_runs = [3]", "time_series_runs = [24]")),
             Catch::Contains("expected a run id < 24"));
}

TEST_CASE("a model file is not a study, and the base model's faults are reported with the study's",
          "[io][study]") {
  std::ifstream in(std::string(SEACABLE_TEST_DATA) + "/good/minimal_lift.toml");
  std::stringstream model;
  model << in.rdbuf();
  CHECK_THAT(rejection(model.str()), Catch::Contains("expected a [study] table"));
  const auto message = rejection(edited("segments = 8", "segments = 0"));
  CHECK_THAT(message, Catch::Contains("lines[0].segments"));
}

// SPDX-License-Identifier: MIT
// Reading a study's [envelope]: the shipped one as written, and its faults with file, line, key and message.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_study.hpp"

using namespace seacable;

namespace {

std::string envelope_study() {
  std::ifstream in(std::string(SEACABLE_TEST_DATA) + "/good/envelope_small.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string edited_envelope(const std::string& from, const std::string& to) {
  std::string text = envelope_study();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string envelope_rejection(const std::string& text) {
  try {
    (void)io::parse_study(text, "env.toml");
  } catch (const io::InputError& e) {
    return e.diagnostics().text();
  }
  FAIL("the study was accepted");
  return {};
}

std::size_t line_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  REQUIRE(at != std::string::npos);
  return static_cast<std::size_t>(
             std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')) +
         1;
}

}  // namespace

TEST_CASE("the small envelope reads as written", "[io][envelope]") {
  const auto input = io::parse_study(envelope_study(), "env.toml");
  REQUIRE(input.envelope);
  const auto& e = *input.envelope;
  CHECK(e.tp == std::vector<double>{10.0});
  REQUIRE(e.headings.size() == 1);
  CHECK(e.headings[0] == Approx(3.14159265358979 / 2));
  CHECK(e.hs_min == 0.5);
  CHECK(e.hs_max == 6.5);
  CHECK(e.hs_step == 0.25);
  CHECK(envelope::hs_levels(e).size() == 25);
  CHECK(e.realisations_first == 4);
  CHECK(e.realisations_max == 8);
  REQUIRE(e.criteria.size() == 3);
  CHECK(e.criteria[0].of == "line_types[wire_47mm].mbl");
  CHECK(e.criteria[1].statistic == envelope::Statistic::percentile);
  CHECK(e.criteria[1].requirement == envelope::Requirement::at_least);
  CHECK(e.criteria[1].level == 10.0);
  CHECK_FALSE(e.scatter);
  const auto with_site = io::parse_study(
      envelope_study() + "\n[envelope.workability]\nscatter = [[1.0, 10.0, 0.5], [2.0, 10.0, 0.5]]\n",
      "env.toml");
  REQUIRE(with_site.envelope->scatter);
  CHECK(with_site.envelope->scatter->rows.size() == 2);
  CHECK(with_site.envelope->scatter->heading_index == 0);
  // A model file's reader leaves [envelope] to the study reader.
  CHECK_NOTHROW(io::parse_study(edited_envelope("[envelope]", "[envelope]"), "env.toml"));
}

TEST_CASE("envelope faults are reported at their line and key", "[io][envelope]") {
  SECTION("an unknown metric, with a suggestion") {
    const auto text = edited_envelope("metric = \"payload_max_velocity\"", "metric = \"payload_max_velocty\"");
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "payload_max_velocty")) +
                                  ": envelope.criteria[2].metric"));
    CHECK_THAT(m, Catch::Contains("did you mean \"payload_max_velocity\""));
  }
  SECTION("a limit `of` a key the model does not have") {
    const auto text = edited_envelope("of = \"line_types[wire_47mm].mbl\"", "of = \"line_types[wire].mbl\"");
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "line_types[wire].mbl")) +
                                  ": envelope.criteria[0].of"));
    CHECK_THAT(m, Catch::Contains("no element of line_types is named \"wire\""));
  }
  SECTION("an unknown statistic") {
    const auto text = edited_envelope("statistic = \"percentile\"", "statistic = \"median\"");
    CHECK_THAT(envelope_rejection(text), Catch::Contains("env.toml:" + std::to_string(line_of(text, "\"median\"")) +
                                                ": envelope.criteria[1].statistic"));
  }
  SECTION("a percentile without its level") {
    const auto m = envelope_rejection(edited_envelope("level = 10.0\n", ""));
    CHECK_THAT(m, Catch::Contains("envelope.criteria[1].level"));
    CHECK_THAT(m, Catch::Contains("expected a level in [0, 100]"));
  }
  SECTION("an Hs range the wrong way round") {
    const auto text = edited_envelope("hs_range = [0.5, 6.5]", "hs_range = [6.5, 0.5]");
    CHECK_THAT(envelope_rejection(text), Catch::Contains("env.toml:" + std::to_string(line_of(text, "hs_range")) +
                                                ": envelope.hs_range"));
  }
  SECTION("fewer maximum realisations than first ones") {
    const auto text = edited_envelope("max_realisations = 8", "max_realisations = 3");
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "max_realisations")) +
                                  ": envelope.max_realisations"));
  }
  SECTION("a missing hs_step and an unknown key") {
    const auto m = envelope_rejection(edited_envelope("hs_step = 0.25", "hs_stepp = 0.25"));
    CHECK_THAT(m, Catch::Contains("envelope.hs_step: missing required key"));
    CHECK_THAT(m, Catch::Contains("did you mean \"hs_step\""));
  }
  SECTION("a workability heading that is not one of the envelope's") {
    const auto text =
        envelope_study() + "\n[envelope.workability]\nheading_deg = 45.0\nscatter = [[1.0, 10.0, 1.0]]\n";
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "heading_deg = 45.0")) +
                                  ": envelope.workability.heading_deg"));
    CHECK_THAT(m, Catch::Contains("expected one of the envelope's heading_deg"));
  }
  SECTION("a hindcast without the operation's duration, and one that cannot be read") {
    const auto m = envelope_rejection(envelope_study() + "\n[envelope.workability]\nhindcast = \"nowhere.csv\"\n");
    CHECK_THAT(m, Catch::Contains("envelope.workability.operation_hours"));
    CHECK_THAT(m, Catch::Contains("envelope.workability.hindcast = \"nowhere.csv\""));
    CHECK_THAT(m, Catch::Contains("cannot read the hindcast file"));
  }
  SECTION("no criteria") {
    auto text = envelope_study();
    text = text.substr(0, text.find("[[envelope.criteria]]"));
    CHECK_THAT(envelope_rejection(text), Catch::Contains("expected at least 1 [[envelope.criteria]] table"));
  }
}

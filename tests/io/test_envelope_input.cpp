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
    const auto text =
        edited_envelope("metric = \"payload_max_velocity\"", "metric = \"payload_max_velocty\"");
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
    CHECK_THAT(envelope_rejection(text),
               Catch::Contains("env.toml:" + std::to_string(line_of(text, "\"median\"")) +
                               ": envelope.criteria[1].statistic"));
  }
  SECTION("a percentile without its level") {
    const auto m = envelope_rejection(edited_envelope("level = 10.0\n", ""));
    CHECK_THAT(m, Catch::Contains("envelope.criteria[1].level"));
    CHECK_THAT(m, Catch::Contains("expected a level in [0, 100]"));
  }
  SECTION("an Hs range the wrong way round") {
    const auto text = edited_envelope("hs_range = [0.5, 6.5]", "hs_range = [6.5, 0.5]");
    CHECK_THAT(
        envelope_rejection(text),
        Catch::Contains("env.toml:" + std::to_string(line_of(text, "hs_range")) + ": envelope.hs_range"));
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
    const auto m =
        envelope_rejection(envelope_study() + "\n[envelope.workability]\nhindcast = \"nowhere.csv\"\n");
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

TEST_CASE("a heading distribution and an alpha table read as written", "[io][envelope]") {
  const auto input =
      io::parse_study(envelope_study() +
                          "\n[envelope.workability]\nscatter = [[1.0, 10.0, 1.0]]\n"
                          "heading_distribution = [[90.0, 0.75], [180.0, 0.25]]\n"
                          "\n[envelope.alpha]\noperation_hours = 8.0\nhs_bands = [1.0, 2.0]\n"
                          "[[envelope.alpha.rows]]\nbelow_hours = 12.0\nalpha = [0.68, 0.76]\n"
                          "[[envelope.alpha.rows]]\nbelow_hours = 24.0\nalpha = [0.63, 0.71]\n",
                      "env.toml");
  const auto& e = *input.envelope;
  REQUIRE(e.scatter);
  REQUIRE(e.scatter->heading_distribution.size() == 2);
  CHECK(e.scatter->heading_distribution[1].heading == Approx(3.14159265358979));
  CHECK(e.scatter->heading_distribution[1].probability == 0.25);
  REQUIRE(e.alpha);
  CHECK(e.alpha->operation == 8 * 3600.0);
  CHECK(e.alpha->contingency == 8 * 3600.0);  // T_C defaults to T_POP: T_R = 2 T_POP = 16 h
  CHECK(e.alpha->reference_periods == std::vector<double>{12 * 3600.0, 24 * 3600.0});
  CHECK(e.alpha->alpha[1] == std::vector<double>{0.63, 0.71});
}

TEST_CASE("heading distribution and alpha table faults are reported at their line and key",
          "[io][envelope]") {
  const std::string site = "\n[envelope.workability]\nscatter = [[1.0, 10.0, 1.0]]\n";
  const std::string alpha = "\n[envelope.alpha]\noperation_hours = 4.0\ncontingency_hours = 2.0\n";
  SECTION("a heading distribution with a negative probability") {
    const auto text = envelope_study() + site + "heading_distribution = [[90.0, 0.5], [0.0, -0.5]]\n";
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "heading_distribution")) +
                                  ": envelope.workability.heading_distribution[1]"));
    CHECK_THAT(m, Catch::Contains("probability >= 0"));
  }
  SECTION("both a heading and a heading distribution") {
    const auto text = envelope_study() + site + "heading_deg = 90.0\nheading_distribution = [[90.0, 1.0]]\n";
    CHECK_THAT(envelope_rejection(text),
               Catch::Contains("env.toml:" + std::to_string(line_of(text, "heading_distribution")) +
                               ": envelope.workability.heading_distribution: expected either "
                               "heading_deg or heading_distribution, not both"));
  }
  SECTION("an alpha row with the wrong number of values") {
    const auto text =
        envelope_study() + alpha +
        "hs_bands = [1.0, 2.0, 4.0]\n[[envelope.alpha.rows]]\nbelow_hours = 12.0\nalpha = [0.68, 0.76]\n";
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "alpha = [0.68")) +
                                  ": envelope.alpha.rows[0].alpha"));
    CHECK_THAT(m, Catch::Contains("expected 3 values, one per Hs band"));
  }
  SECTION("an alpha above 1") {
    const auto text =
        envelope_study() + alpha +
        "hs_bands = [1.0, 2.0]\n[[envelope.alpha.rows]]\nbelow_hours = 12.0\nalpha = [0.68, 1.2]\n";
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "alpha = [0.68")) +
                                  ": envelope.alpha.rows[0].alpha"));
    CHECK_THAT(m, Catch::Contains("each in (0, 1]"));
  }
  SECTION("Hs bands out of order") {
    const auto text =
        envelope_study() + alpha +
        "hs_bands = [2.0, 1.0]\n[[envelope.alpha.rows]]\nbelow_hours = 12.0\nalpha = [0.68, 0.7]\n";
    CHECK_THAT(envelope_rejection(text),
               Catch::Contains("env.toml:" + std::to_string(line_of(text, "hs_bands")) +
                               ": envelope.alpha.hs_bands[1] = 1: expected Hs bands in "
                               "increasing order"));
  }
  SECTION("a reference period beyond the table: not weather-restricted by it") {
    const auto text = envelope_study() + alpha +
                      "hs_bands = [1.0]\n[[envelope.alpha.rows]]\nbelow_hours = 6.0\nalpha = [0.68]\n";
    const auto m = envelope_rejection(text);
    CHECK_THAT(m, Catch::Contains("env.toml:" + std::to_string(line_of(text, "operation_hours")) +
                                  ": envelope.alpha.operation_hours"));
    CHECK_THAT(m, Catch::Contains("T_R = operation_hours + contingency_hours (6 h)"));
  }
  SECTION("an alpha table with no rows") {
    CHECK_THAT(envelope_rejection(envelope_study() + alpha + "hs_bands = [1.0]\n"),
               Catch::Contains("expected at least 1 [[envelope.alpha.rows]] table"));
  }
}

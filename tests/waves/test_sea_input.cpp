// SPDX-License-Identifier: MIT
// The [sea] and [vessel] input tables: read through the schema, checked, and built into waves and motion.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "../../src/io/sea_schema.hpp"
#include "seacable/model/sea_check.hpp"
#include "seacable/vessel/vessel_from_model.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/sea_from_model.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

template <class T>
std::pair<T, io::Diagnostics> parse(const io::detail::TableSchema<T>& schema, const std::string& text,
                                    const std::string& table) {
  const toml::table root = toml::parse(std::string_view(text), std::string_view("test.toml"));
  io::Diagnostics diagnostics;
  std::unordered_map<std::string, std::size_t> lines;
  const io::detail::Context ctx{"test.toml", &diagnostics, &lines};
  T out;
  schema.parse(*root[table].as_table(), out, ctx, table);
  return {out, diagnostics};
}

}  // namespace

TEST_CASE("[sea] tables are read into model::Sea with SI units", "[waves][input]") {
  const auto [sea, d] = parse(io::detail::sea_schema(), R"(
[sea]
stretching = "vertical"
kinematics_tolerance = 0.0
[sea.spectrum]
kind = "jonswap"
hs = 3.0
tz = 7.0
heading_deg = 90
spreading = "cos_2s"
spreading_exponent = 6
[sea.realisation]
components = 300
seed = 99
rayleigh_amplitudes = true
)",
                              "sea");
  INFO(d.text());
  REQUIRE(d.empty());
  REQUIRE(sea.spectrum.has_value());
  CHECK(sea.stretching == model::WaveStretching::vertical);
  CHECK(sea.kinematics_tolerance == 0.0);
  CHECK(model::Sea{}.kinematics_tolerance == 1e-3);
  CHECK(sea.spectrum->hs == 3.0);
  CHECK(sea.spectrum->tz == 7.0);
  CHECK(!sea.spectrum->tp);
  CHECK_THAT(sea.spectrum->heading, WithinRel(std::numbers::pi / 2, 1e-14));
  CHECK(sea.spectrum->spreading == model::SpreadingKind::cos_2s);
  CHECK(sea.realisation.components == 300);
  CHECK(sea.realisation.seed == 99);
  CHECK(sea.realisation.rayleigh_amplitudes);
  CHECK(model::check(sea).empty());
  // Built: the spectrum reproduces Tz through the DNV fit and the automatic gamma.
  const auto spectrum = waves::make_spectrum(*sea.spectrum, 9.81);
  const auto* jonswap = dynamic_cast<const waves::Jonswap*>(spectrum.get());
  REQUIRE(jonswap != nullptr);
  CHECK_THAT(jonswap->tp() * waves::dnv_tz_over_tp(jonswap->gamma()), WithinRel(7.0, 1e-10));
  model::Environment env;
  env.water_depth = 200.0;
  const auto waves = waves::realise_sea(sea, env, 1800.0, waves::realisation_key(sea.realisation, 0, 3, 5));
  CHECK(waves.components.size() == 300);
  CHECK(waves.repeat_period >= 1800.0);
  CHECK(waves.depth == 200.0);
}

TEST_CASE("bad [sea] values name their key; cross-key faults are found by model::check", "[waves][input]") {
  const auto [sea, d] = parse(io::detail::sea_schema(), R"(
[sea]
kinematics_tolerance = 0.5
[sea.spectrum]
hs = -1.0
tp = 9.0
tz = 7.0
gamma = 3.3
kind = "pierson_moskowitz"
[sea.regular_wave]
height = 2.0
periodd = 8.0
)",
                              "sea");
  const std::string text = d.text();
  CHECK_THAT(text, Contains("test.toml:3: sea.kinematics_tolerance = 0.5: expected a number in [0, 0.1]"));
  CHECK_THAT(text, Contains("test.toml:5: sea.spectrum.hs = -1: expected a number in (0, 30] (m)"));
  CHECK_THAT(text, Contains("sea.regular_wave.periodd") && Contains("did you mean \"period\"?"));
  CHECK_THAT(text, Contains("sea.regular_wave.period") && Contains("missing required key"));
  const auto findings = model::check(sea);
  const auto has = [&](const std::string& key, const std::string& fragment) {
    for (const auto& f : findings)
      if (f.key == key && f.expected.find(fragment) != std::string::npos) return true;
    return false;
  };
  CHECK(has("sea.regular_wave", "not both"));
  CHECK(has("sea.spectrum.tp", "exactly one of tp, tz and t1"));
  CHECK(has("sea.spectrum.gamma", "only with kind = \"jonswap\""));
  // Below the single-precision samples' floor, other than 0.
  model::Sea fine;
  fine.kinematics_tolerance = 1e-6;
  const auto tight = model::check(fine);
  REQUIRE(tight.size() == 1);
  CHECK(tight[0].key == "sea.kinematics_tolerance");
  CHECK(tight[0].value == "1e-06");
  CHECK_THAT(tight[0].expected, Contains("at least 1e-05"));
  fine.kinematics_tolerance = 0.0;
  CHECK(model::check(fine).empty());
  fine.kinematics_tolerance = 1e-5;
  CHECK(model::check(fine).empty());
}

TEST_CASE("[vessel] is read and builds the crane-tip motion from the shipped RAOs", "[waves][input]") {
  const auto [vessel, d] = parse(io::detail::vessel_schema(), R"(
[vessel]
point = "crane_tip"
rao_file = "studies/data/generic_ocv_rao.csv"
heading_deg = 180
point_offset = [-35, 8, 25]
)",
                                 "vessel");
  INFO(d.text());
  REQUIRE(d.empty());
  CHECK(model::check(vessel).empty());
  CHECK_THAT(vessel.heading, WithinRel(std::numbers::pi, 1e-14));
  const auto sea = waves::regular_wave(2.0, 9.0, 0.0, 0.0, 300.0, 9.81);  // head seas for a ship heading 180
  const auto motion = vessel::make_vessel_motion(vessel, SEACABLE_SOURCE_DIR, sea, {35, -8, 25}, 600.0);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 90; ++i) {
    const double z = motion->at(0.1 * i).position.z();
    lo = std::min(lo, z), hi = std::max(hi, z);
  }
  CHECK(hi - lo > 0.1);  // it moves
  CHECK(hi - lo < 6.0);  // and not absurdly for a 2 m wave
  model::Vessel both = vessel;
  both.motion_file = "x.csv";
  CHECK(!model::check(both).empty());
}

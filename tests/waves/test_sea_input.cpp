// SPDX-License-Identifier: MIT
// The [sea] and [vessel] input tables: read through the schema, checked, and built into waves and motion.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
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
  for (int i = 0; i < 9000; ++i) {  // one period at 1 ms
    const double z = motion->at(0.001 * i).position.z();
    lo = std::min(lo, z), hi = std::max(hi, z);
  }
  // By hand from the shipped table's head-sea rows (heading 180) at 0.65 and 0.70 rad/s, interpolated
  // linearly in real and imaginary parts to w = 2 pi / 9 = 0.6981 rad/s as the file format says:
  //   0.65: heave 0.25164 m/m at -26.8948 deg, pitch 1.41546 deg/m at -116.1533 deg
  //   0.70: heave 0.0618944 m/m at -32.3581 deg, pitch 1.25575 deg/m at -121.3483 deg
  // (roll is 0 in head seas). The tip's heave RAO is heave - x pitch (pitch bow down), with x = -35 m.
  const double deg = std::numbers::pi / 180.0, f = (2.0 * std::numbers::pi / 9.0 - 0.65) / 0.05;
  const std::complex<double> heave =
      (1.0 - f) * std::polar(0.25164, -26.8948 * deg) + f * std::polar(0.0618944, -32.3581 * deg);
  const std::complex<double> pitch =
      ((1.0 - f) * std::polar(1.41546, -116.1533 * deg) + f * std::polar(1.25575, -121.3483 * deg)) * deg;
  const double expected_range = std::abs(heave + 35.0 * pitch) * 2.0;  // |RAO| H: 1.5485 m
  // The linear lever arm leaves out the finite rotation: z (1 - cos pitch) is even in the pitch, equal at
  // both extremes, and leaves the range alone; x (pitch - sin pitch) is odd, and takes 35 m x 0.022^3 / 6
  // = 0.06 mm off each extreme, -8e-5 of the range. The 1 ms sampling of the extremes adds 1e-7.
  // Measured: 1.548418 m against 1.548540 m (-7.9e-5); the tolerance is 2.5 times that.
  INFO("heave range " << hi - lo << " m, |RAO| H " << expected_range << " m");
  CHECK_THAT(hi - lo, WithinRel(expected_range, 2e-4));
  model::Vessel both = vessel;
  both.motion_file = "x.csv";
  CHECK(!model::check(both).empty());
}

TEST_CASE(
    "a regular wave's heading_deg is the direction it travels: eta = a cos(w t - k (x cos b + y sin b))",
    "[waves][input][conventions]") {
  // Read as a user writes it, realised and built into the water the cable sees, then sampled at points
  // along and across its heading. Vertical stretching, so that the velocity below the surface is the
  // plain Airy one.
  const auto [sea, d] = parse(io::detail::sea_schema(), R"(
[sea]
stretching = "vertical"
[sea.regular_wave]
height = 3.0
period = 9.0
heading_deg = 120
phase_deg = 25
)",
                              "sea");
  INFO(d.text());
  REQUIRE(d.empty());
  model::Environment env;
  env.water_depth = 80.0;
  const auto components =
      waves::realise_sea(sea, env, 100.0, waves::realisation_key(sea.realisation, 0, 0, 0));
  const auto water = waves::make_water(sea, env, components);
  const double pi = std::numbers::pi, b = 120.0 * pi / 180.0, phase = 25.0 * pi / 180.0;
  const double a = 1.5, omega = 2.0 * pi / 9.0, depth = 80.0;
  // k from the dispersion relation w^2 = g k tanh(k h), solved here by bisection (independent of the code's).
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (env.gravity * mid * std::tanh(mid * depth) < omega * omega ? lo : hi) = mid;
  }
  const double k = 0.5 * (lo + hi);
  const auto eta = [&](double x, double y, double t) {
    return a * std::cos(omega * t - k * (x * std::cos(b) + y * std::sin(b)) + phase);
  };
  const Eigen::Vector2d along(std::cos(b), std::sin(b)), across(-std::sin(b), std::cos(b));
  for (const double t : {0.0, 2.3, 7.1}) {
    for (const double s : {0.0, 17.0, 45.0, -60.0}) {
      // Along the heading the phase falls by k s; across it, it does not change.
      const Eigen::Vector2d p = s * along, q = s * across;
      INFO("t " << t << " s, distance " << s << " m");
      CHECK_THAT(water->elevation(p.x(), p.y(), t), Catch::Matchers::WithinAbs(eta(p.x(), p.y(), t), 1e-12));
      CHECK_THAT(water->elevation(q.x(), q.y(), t), Catch::Matchers::WithinAbs(eta(0.0, 0.0, t), 1e-12));
    }
  }
  // Under a crest the water moves the way the wave travels: u = a w cosh k(z+h) / sinh kh (cos b, sin b).
  const double t_crest = -phase / omega;
  const double z = -10.0;
  const auto u = water->at({0.0, 0.0, z}, t_crest).velocity;
  const double speed = a * omega * std::cosh(k * (z + depth)) / std::sinh(k * depth);
  CHECK_THAT(u.x(), Catch::Matchers::WithinAbs(speed * std::cos(b), 1e-12));
  CHECK_THAT(u.y(), Catch::Matchers::WithinAbs(speed * std::sin(b), 1e-12));
  CHECK_THAT(u.z(), Catch::Matchers::WithinAbs(0.0, 1e-12));
}

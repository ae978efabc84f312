// SPDX-License-Identifier: MIT
// RAO tables: CSV reading and conventions, interpolation, and the shipped generic vessel's long-wave limits.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "seacable/vessel/rao_response.hpp"
#include "seacable/vessel/rao_table.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;
using namespace seacable::vessel;

namespace {
constexpr double rad_per_degree = std::numbers::pi / 180.0;
const std::string header =
    "omega,heading,surge_amp,surge_phase,sway_amp,sway_phase,heave_amp,heave_phase,roll_amp,roll_phase,"
    "pitch_amp,pitch_phase,yaw_amp,yaw_phase\n";

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("seacable_test_" + name + ".csv");
  std::ofstream(path) << text;
  return path;
}

Rao6 heave(double value) {
  Rao6 r{};
  r[2] = value;
  return r;
}

std::string generic_rao() {
  return std::string(SEACABLE_SOURCE_DIR) + "/studies/data/generic_ocv_rao.csv";
}

RaoTable read(const std::filesystem::path& p, model::RaoPhase phase = model::RaoPhase::lead,
              model::RaoHeading heading = model::RaoHeading::towards,
              model::RaoRotationUnit unit = model::RaoRotationUnit::degrees) {
  return read_rao_csv(p, phase, heading, unit);
}
}  // namespace

TEST_CASE("RAO CSV: values, phase and heading conventions, rotation units", "[vessel][rao]") {
  const auto path = write("conventions", "# a two-heading, two-frequency table\n" + header +
                                             "0.5,0,0.1,10,0,0,1.0,-20,0,0,2.0,30,0,0\n"
                                             "1.0,0,0.2,20,0,0,0.5,-40,0,0,1.0,60,0,0\n"
                                             "0.5,180,0.3,10,0,0,0.9,-20,0,0,4.0,30,0,0\n"
                                             "1.0,180,0.4,20,0,0,0.4,-40,0,0,3.0,60,0,0\n");
  const auto lead = read(path);
  CHECK(lead.frequencies() == std::vector<double>{0.5, 1.0});
  REQUIRE(lead.headings().size() == 2);
  const auto r = lead.at(0.5, 0.0);
  CHECK_THAT(std::abs(r[2]), WithinRel(1.0, 1e-14));
  CHECK_THAT(std::arg(r[2]), WithinRel(-20.0 * rad_per_degree, 1e-14));
  CHECK_THAT(std::abs(r[4]), WithinRel(2.0 * rad_per_degree, 1e-14));  // deg/m to rad/m
  const auto lag = read(path, model::RaoPhase::lag);
  CHECK_THAT(std::arg(lag.at(0.5, 0.0)[2]), WithinRel(20.0 * rad_per_degree, 1e-14));
  const auto rad =
      read(path, model::RaoPhase::lead, model::RaoHeading::towards, model::RaoRotationUnit::radians);
  CHECK_THAT(std::abs(rad.at(0.5, 0.0)[4]), WithinRel(2.0, 1e-14));
  // "Coming from" 0 deg is travelling towards 180 deg.
  const auto from = read(path, model::RaoPhase::lead, model::RaoHeading::from);
  CHECK_THAT(std::abs(from.at(0.5, std::numbers::pi)[0]), WithinRel(0.1, 1e-14));
  CHECK_THAT(std::abs(from.at(0.5, 0.0)[0]), WithinRel(0.3, 1e-14));
}

TEST_CASE("RAO interpolation: linear in frequency, periodic in heading, held at the frequency ends",
          "[vessel][rao]") {
  // Headings 0 and 90 deg: from 90 to 360 the interval wraps back to 0.
  const RaoTable t({1.0, 2.0}, {0.0, std::numbers::pi / 2}, {heave(1.0), heave(3.0), heave(5.0), heave(7.0)});
  CHECK_THAT(t.at(1.5, 0.0)[2].real(), WithinRel(2.0, 1e-14));
  CHECK_THAT(t.at(1.0, std::numbers::pi / 4)[2].real(), WithinRel(3.0, 1e-14));
  CHECK_THAT(t.at(1.0, 225.0 * rad_per_degree)[2].real(),
             WithinRel(3.0, 1e-14));  // halfway from 90 on to 360 = 0
  CHECK_THAT(t.at(1.0, -45.0 * rad_per_degree)[2].real(),
             WithinRel(5.0 / 3.0, 1e-14));  // -45 is 315, 5/6 of the way
  CHECK_THAT(t.at(0.2, 0.0)[2].real(), WithinRel(1.0, 1e-14));
  CHECK_THAT(t.at(9.0, std::numbers::pi / 2)[2].real(), WithinRel(7.0, 1e-14));
}

TEST_CASE("RAO CSV errors name the file and the line", "[vessel][rao]") {
  struct Bad {
    std::string text, fragment;
  };
  const Bad cases[] = {
      {"omega,heading\n0.5,0\n", ":1: expected the header"},
      {header + "0.5,0,0.1,10,0,0,1.0,-20,0,0,2.0,30,0\n", ":2: expected 14 fields, found 13"},
      {header + "0.5,0,0.1,10,0,0,abc,-20,0,0,2.0,30,0,0\n",
       ":2: heave_amp = \"abc\": expected a finite number"},
      {header + "0.5,0,0.1,10,0,0,1,0,0,0,0,0,0,0\n0.5,360,0.1,10,0,0,1,0,0,0,0,0,0,0\n", ":3: a second row"},
      {header + "0.5,0,0.1,10,0,0,1,0,0,0,0,0,0,0\n0.5,90,0.1,10,0,0,1,0,0,0,0,0,0,0\n1.0,90,0,0,0,0,1,0,0,0,"
                "0,0,0,0\n",
       "the same frequencies"},
      {header + "0,0,0.1,10,0,0,1,0,0,0,0,0,0,0\n", ":2: omega must be > 0"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const auto path = write("bad" + std::to_string(i++), c.text);
    INFO(c.text);
    CHECK_THROWS_WITH(read(path), Contains(path.string()) && Contains(c.fragment));
  }
  CHECK_THROWS_WITH(read("/nonexistent/rao.csv"), Contains("cannot open"));
}

TEST_CASE("generic vessel RAOs: long-wave limits, crane-tip heave acceleration per metre tends to w^2",
          "[vessel][rao]") {
  const auto rao = read(generic_rao());
  CHECK(rao.frequencies().size() == 60);
  CHECK(rao.headings().size() == 24);
  // The ship follows the surface in long waves: heave 1, pitch and roll the wave slope k = w^2/g.
  const double w = 0.05, k = w * w / 9.81;
  for (double beta_deg : {180.0, 135.0, 90.0}) {
    const double beta = beta_deg * rad_per_degree;
    const auto r = rao.at(w, beta);
    CHECK_THAT(std::abs(r[2]), WithinRel(1.0, 2e-3));
    CHECK_THAT(std::abs(r[4]), WithinAbs(k * std::abs(std::cos(beta)), 2e-2 * k));
    CHECK_THAT(std::abs(r[3]), WithinAbs(k * std::abs(std::sin(beta)), 3e-2 * k));
  }
  // Seed-002 long-wave check: vertical acceleration of an offset crane tip per metre of wave amplitude
  // -> w^2 (1.019e-3 g at 0.1 rad/s). The relative error must shrink as w falls; 1 % at 0.1 rad/s.
  const Eigen::Vector3d tip(-45.0, 10.0, 25.0);
  double previous_error = 1.0;
  for (double omega : {0.3, 0.2, 0.1}) {
    const auto sea = waves::regular_wave(2.0, 2.0 * std::numbers::pi / omega, 150.0 * rad_per_degree, 0.0,
                                         std::numeric_limits<double>::infinity(), 9.81);
    const RaoPointMotion m(sea, rao, {}, tip);
    double peak = 0.0;
    for (int i = 0; i < 400; ++i)
      peak = std::max(peak, std::abs(m.at(2.0 * std::numbers::pi / omega * i / 400.0).acceleration.z()));
    const double error = std::abs(peak / (omega * omega) - 1.0);
    INFO("omega " << omega << ": |a_z| / w^2 = " << peak / (omega * omega));
    CHECK(error < previous_error);
    previous_error = error;
  }
  CHECK(previous_error < 1e-2);
}

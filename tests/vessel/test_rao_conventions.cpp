// SPDX-License-Identifier: MIT
// The RAO file's phase and heading conventions against the crane-tip motion worked out by hand: one regular
// wave, one complex RAO per heading row, a ship heading other than 0 and an offset crane tip.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

#include "seacable/vessel/vessel_from_model.hpp"

using Catch::Matchers::WithinAbs;
using namespace seacable;

namespace {

constexpr double pi = std::numbers::pi, degree = pi / 180.0;

/// One row of the file for each of four headings (0, 90, 180, 270 deg), each with its own amplitudes and
/// phases, so that a heading taken from the wrong row moves the tip differently. Rotations in deg/m.
struct FileRao {
  double amp[6], phase_deg[6];
};

FileRao row(int h) {
  const double d = h;
  return {{0.30 + 0.1 * d, 0.20 + 0.05 * d, 0.80 + 0.05 * d, 0.5 + 0.3 * d, 0.4 + 0.2 * d, 0.0},
          {-90.0 + 10.0 * d, 45.0 - 20.0 * d, 30.0 + 40.0 * d, -60.0 + 25.0 * d, 100.0 - 35.0 * d, 0.0}};
}

/// Writes the table at two frequencies with the same values (so that any frequency reads them exactly).
std::filesystem::path write_table() {
  const auto file = std::filesystem::temp_directory_path() /
                    ("seacable_rao_conventions_" + std::to_string(::getpid()) + ".csv");
  std::ofstream out(file);
  out << "omega,heading,surge_amp,surge_phase,sway_amp,sway_phase,heave_amp,heave_phase,roll_amp,roll_phase,"
         "pitch_amp,pitch_phase,yaw_amp,yaw_phase\n";
  for (int h = 0; h < 4; ++h)
    for (const double omega : {0.2, 1.5}) {
      const FileRao r = row(h);
      out << omega << ',' << 90 * h;
      for (int k = 0; k < 6; ++k)
        out << ',' << r.amp[k] << ',' << r.phase_deg[k];
      out << '\n';
    }
  return file;
}

}  // namespace

TEST_CASE("RAO phase and heading conventions: an offset crane tip moves as |H| a cos(w t + arg H) says",
          "[vessel][conventions]") {
  const auto [phase_convention, heading_convention] =
      GENERATE(table<model::RaoPhase, model::RaoHeading>({{model::RaoPhase::lead, model::RaoHeading::towards},
                                                          {model::RaoPhase::lag, model::RaoHeading::towards},
                                                          {model::RaoPhase::lead, model::RaoHeading::from},
                                                          {model::RaoPhase::lag, model::RaoHeading::from}}));
  const auto file = write_table();
  model::Vessel vessel;
  vessel.point = "tip";
  vessel.rao_file = file.string();
  vessel.position = {40.0, -15.0, 0.0};
  vessel.heading = 30.0 * degree;  // bow 30 deg from +x towards +y
  vessel.point_offset = {-35.0, 8.0, 25.0};
  vessel.rao_phase = phase_convention;
  vessel.rao_heading = heading_convention;
  vessel.rao_rotation_unit = model::RaoRotationUnit::degrees;

  // A 2 m, 10 s wave travelling towards 120 deg (from +x towards +y) with phase 0.4 rad at the origin, in
  // deep water: it meets the ship 90 deg from the bow, i.e. travelling to port (beam sea from starboard).
  const double height = 2.0, period = 10.0, beta = 120.0 * degree, wave_phase = 0.4;
  const double depth = std::numeric_limits<double>::infinity(), g = 9.81;
  const auto sea = waves::regular_wave(height, period, beta, wave_phase, depth, g);
  const auto motion = vessel::make_vessel_motion(vessel, "/", sea, Eigen::Vector3d::Zero(), 100.0);
  std::filesystem::remove(file);

  // By hand. Relative heading of travel: 120 - 30 = 90 deg. A "towards" file lists it as 90 deg (row 1), a
  // "from" file as the direction the wave comes from, 90 + 180 = 270 deg (row 3).
  const FileRao r = row(heading_convention == model::RaoHeading::towards ? 1 : 3);
  // Lead: x = A cos(w t + p); lag: x = A cos(w t - p).
  const double sign = phase_convention == model::RaoPhase::lead ? 1.0 : -1.0;
  const double a = height / 2.0, omega = 2.0 * pi / period, k = omega * omega / g;
  // The RAO phases are relative to a crest at the RAO reference point, where the wave's phase is
  // 0.4 - k (x0 cos b + y0 sin b).
  const double phase_at_ship =
      wave_phase - k * (vessel.position.x() * std::cos(beta) + vessel.position.y() * std::sin(beta));
  const auto dof = [&](int i, double t) {
    const double scale = i >= 3 ? degree : 1.0;  // deg/m in the file
    return r.amp[i] * scale * a * std::cos(omega * t + phase_at_ship + sign * r.phase_deg[i] * degree);
  };
  for (const double t : {0.0, 1.7, 4.2, 6.9, 13.3}) {
    const double surge = dof(0, t), sway = dof(1, t), heave = dof(2, t), roll = dof(3, t), pitch = dof(4, t);
    // Offset (rx, ry, rz) in ship axes, rolled about x (port up for positive roll) and then pitched about
    // y (bow down for positive pitch): R = Ry(pitch) Rx(roll), no yaw.
    const double rx = vessel.point_offset.x(), ry = vessel.point_offset.y(), rz = vessel.point_offset.z();
    const double roll_y = ry * std::cos(roll) - rz * std::sin(roll);
    const double roll_z = ry * std::sin(roll) + rz * std::cos(roll);
    const double ship_x = surge + rx * std::cos(pitch) + roll_z * std::sin(pitch);
    const double ship_y = sway + roll_y;
    const double ship_z = heave - rx * std::sin(pitch) + roll_z * std::cos(pitch);
    // Ship axes to global: turned by the ship's heading about z, then moved to the reference point.
    const double psi = vessel.heading;
    const Eigen::Vector3d expected(vessel.position.x() + ship_x * std::cos(psi) - ship_y * std::sin(psi),
                                   vessel.position.y() + ship_x * std::sin(psi) + ship_y * std::cos(psi),
                                   vessel.position.z() + ship_z);
    const Eigen::Vector3d got = motion->at(t).position;
    INFO("t = " << t << " s: expected " << expected.transpose() << ", got " << got.transpose());
    // Double-precision arithmetic on 50 m positions: 1e-10 m is a thousand rounding errors.
    CHECK_THAT(got.x(), WithinAbs(expected.x(), 1e-10));
    CHECK_THAT(got.y(), WithinAbs(expected.y(), 1e-10));
    CHECK_THAT(got.z(), WithinAbs(expected.z(), 1e-10));
  }
}

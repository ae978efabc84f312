// SPDX-License-Identifier: MIT
// The shipped Huang (1992) Ch.5 cases: segment convergence as the thesis reports it (issue 3, validation 9):
// 20 segments suffice at 0.314 rad/s, at least 40 are needed at 1.256 rad/s.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "seacable/cable/simulation.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/waves/current.hpp"

using namespace seacable;

namespace {

// The criterion: the unit's transverse amplitude (the quantity most sensitive to the transverse wavelength)
// within 1 % of a 160-segment reference. At 0.314 rad/s the transverse wavelength is about 1320 m, at
// 1.256 rad/s about 330 m (seed-000 digest), i.e. 20 and 80 segments of 300 m per wavelength at 20 segments.
constexpr double adequate = 0.01;

/// The largest horizontal (x) excursion of the unit from its static position after the ramp [m].
double unit_transverse_amplitude(const std::string& study, std::int64_t segments) {
  model::Model m = io::load_model(std::string(SEACABLE_SOURCE_DIR) + "/studies/" + study).model;
  m.lines[0].segments = segments;
  const waves::CurrentField water(m.environment.current, m.environment.water_depth);
  const auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);
  double amplitude = 0.0;
  for (std::size_t i = 0; i < r.series.time.size(); ++i)
    if (r.series.time[i] > m.simulation.ramp)
      amplitude = std::max(amplitude, std::abs(r.series.payload_position(static_cast<Eigen::Index>(i), 0) -
                                               r.series.payload_position(0, 0)));
  return amplitude;
}

}  // namespace

TEST_CASE("Huang Ch.5 at 0.314 rad/s: 20 segments are adequate", "[cable][studies][slow]") {
  const double reference = unit_transverse_amplitude("huang1992_ch5_0314.toml", 160);
  const double coarse = unit_transverse_amplitude("huang1992_ch5_0314.toml", 20);
  INFO("20 segments " << coarse << " m, 160 segments " << reference << " m");
  CHECK(std::abs(coarse / reference - 1.0) < adequate);
}

TEST_CASE("Huang Ch.5 at 1.256 rad/s: 20 segments are not enough, 40 are", "[cable][studies][slow]") {
  const double reference = unit_transverse_amplitude("huang1992_ch5_1256.toml", 160);
  const double twenty = unit_transverse_amplitude("huang1992_ch5_1256.toml", 20);
  const double forty = unit_transverse_amplitude("huang1992_ch5_1256.toml", 40);
  INFO("20 segments " << twenty << " m, 40 segments " << forty << " m, 160 segments " << reference << " m");
  CHECK(std::abs(twenty / reference - 1.0) > adequate);
  CHECK(std::abs(forty / reference - 1.0) < adequate);
}

TEST_CASE("Huang Ch.5 with 0.5 m/s current: the unit drifts downstream and rises slightly",
          "[cable][studies]") {
  const auto run = [](const char* study) {
    const model::Model m = io::load_model(std::string(SEACABLE_SOURCE_DIR) + "/studies/" + study).model;
    const waves::CurrentField water(m.environment.current, m.environment.water_depth);
    auto r = cable::simulate(m, water);
    REQUIRE(r.status == cable::RunStatus::ok);
    return r;
  };
  for (const auto& [still, current] :
       {std::pair{"huang1992_ch5_0314.toml", "huang1992_ch5_0314_current.toml"},
        std::pair{"huang1992_ch5_1256.toml", "huang1992_ch5_1256_current.toml"}}) {
    const auto a = run(still), b = run(current);
    INFO(current << ": static unit at x = " << b.series.payload_position(0, 0)
                 << " m, z = " << b.series.payload_position(0, 2)
                 << " m (still water: z = " << a.series.payload_position(0, 2) << " m)");
    // The thesis (Fig 5.6): a new mean offset along the current, and the mean vertical position a little
    // higher. The offset against a drag balance: below height s above the unit the line carries the
    // unit's drag F and the normal drag f s of the cable (horizontally), and the unit's and the cable's
    // wet weights W + w s (vertically), so with small angles dx/ds = (F + f s) / (W + w s) and
    //   x = (f / w) L + (F - f W / w) / w ln(1 + w L / W).
    // Left out: cos^2 of the angle in the normal drag (less drift) and the drag's vertical part, which
    // lifts the line (more drift), each of order the angle squared (at most 0.062 rad at the top: 0.4 %)
    // and cancelling to first order; the stretch, T / EA = +0.2 %; the tangential drag and the lumping.
    // Measured: +0.11 % (20 segments) and +0.10 % (40); the tolerance, 0.5 %, is the stretch plus one
    // uncancelled angle term, 5 times the measured.
    CHECK(b.series.payload_position(0, 0) > 1.0);
    const double rho = 1025.0, g = 9.80665, u = 0.5, length = 300.0;
    const double unit_drag = 0.5 * rho * 1.5 * 0.5 * u * u;     // N: C_D 1.5 on 0.5 m^2
    const double cable_drag = 0.5 * rho * 1.2 * 0.047 * u * u;  // N/m: C_N 1.2 on d 0.047 m
    const double unit_weight = (3000.0 - rho * 0.354) * g;      // N
    const double cable_weight = (5.4 - rho * std::numbers::pi / 4.0 * 0.047 * 0.047) * g;  // N/m
    const double drift = cable_drag / cable_weight * length +
                         (unit_drag - cable_drag * unit_weight / cable_weight) / cable_weight *
                             std::log(1.0 + cable_weight * length / unit_weight);
    INFO("drag balance: " << drift << " m");
    CHECK_THAT(b.series.payload_position(0, 0), Catch::Matchers::WithinRel(drift, 5e-3));
    CHECK(b.series.payload_position(0, 2) > a.series.payload_position(0, 2));
    CHECK(b.series.payload_position(0, 2) - a.series.payload_position(0, 2) < 1.0);
  }
}

// SPDX-License-Identifier: MIT
// The shipped Huang (1992) Ch.5 cases: segment convergence as the thesis reports it (issue 3, validation 9):
// 20 segments suffice at 0.314 rad/s, at least 40 are needed at 1.256 rad/s.
#include <catch2/catch.hpp>
#include <cmath>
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
    // higher.
    CHECK(b.series.payload_position(0, 0) > 1.0);
    CHECK(b.series.payload_position(0, 2) > a.series.payload_position(0, 2));
    CHECK(b.series.payload_position(0, 2) - a.series.payload_position(0, 2) < 1.0);
  }
}

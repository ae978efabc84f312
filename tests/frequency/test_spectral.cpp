// SPDX-License-Identifier: MIT
// The irregular-sea response of the linearised line against time-domain realisations of the same lift.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "seacable/frequency/spectral_response.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/study/run_case.hpp"
#include "seacable/waves/sea_from_model.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

TEST_CASE("irregular sea: the top tension's sigma against the mean over time-domain realisations",
          "[frequency][slow]") {
  // studies/lift_in_waves.toml: 5 t on 175 m of wire under the generic vessel's crane tip, JONSWAP Hs 2.5 m,
  // Tp 9 s, 30 degrees off the bow; 600 s runs.
  const std::filesystem::path file =
      std::filesystem::path(SEACABLE_SOURCE_DIR) / "studies/lift_in_waves.toml";
  const auto input = io::load_model(file);
  const model::Model& m = input.model;
  const auto spectrum = waves::make_spectrum(*m.sea->spectrum, m.environment.gravity);
  const auto lm = frequency::linearise(m);
  frequency::HarmonicSolver solver(lm);
  int tip = -1;
  for (std::size_t p = 0; p < m.points.size(); ++p)
    if (m.points[p].name == m.vessel->point) tip = static_cast<int>(p);
  const auto transfer = frequency::vessel_point_transfer(m, file.parent_path(), m.sea->spectrum->heading);
  const auto fd = frequency::spectral_response(solver, tip, *spectrum, transfer, {.duration = 580.0});
  REQUIRE(fd.converged);

  constexpr int realisations = 4;
  double sigma = 0.0, mean = 0.0;
  for (int r = 0; r < realisations; ++r) {
    const auto key = waves::realisation_key(m.sea->realisation, 0, static_cast<std::uint64_t>(r), 0);
    const auto run = study::run_model(m, file.parent_path(), key, false);
    REQUIRE(run.status == cable::RunStatus::ok);
    sigma += run.metrics.top_tension_std / realisations;
    mean += run.metrics.top_tension_mean / realisations;
  }
  INFO("frequency domain: sigma " << fd.top_tension.sigma << " N, Tz " << fd.top_tension.tz << " s, MPM "
                                  << fd.top_tension.mpm << " N (" << fd.iterations
                                  << " drag iterations); time domain: sigma " << sigma << " N, mean "
                                  << mean);
  // The same statics: the time domain's mean differs by the drag's rectified mean force and the finite
  // motions' second-order terms: measured 1e-4, held at 5e-4.
  CHECK_THAT(fd.top_tension.mean, WithinRel(mean, 5e-4));
  // Measured 4.4 % low (64 frequencies): the tip's heave is 3 % lower linearised than with the time domain's
  // finite rotations (sigma 0.273 against 0.282 m), and the wave kinematics on the wire in the splash zone
  // are left out. 8 % holds it with a margin of 2, inside the 10 %.
  CHECK_THAT(fd.top_tension.sigma, WithinRel(sigma, 0.08));
}

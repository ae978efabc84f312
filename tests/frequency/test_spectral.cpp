// SPDX-License-Identifier: MIT
// The irregular-sea response of the linearised line against time-domain realisations of the same lift.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "seacable/frequency/spectral_response.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/study/run_case.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sea_from_model.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// studies/lift_in_waves.toml linearised, with its crane tip's transfer in the study's sea.
struct LiftInWaves {
  std::filesystem::path file = std::filesystem::path(SEACABLE_SOURCE_DIR) / "studies/lift_in_waves.toml";
  io::ModelInput input = io::load_model(file);
  const model::Model& m = input.model;
  std::shared_ptr<const waves::Spectrum> spectrum =
      waves::make_spectrum(*m.sea->spectrum, m.environment.gravity);
  frequency::LinearModel lm = frequency::linearise(m);
  frequency::HarmonicSolver solver{lm};
  int tip = tip_index();
  frequency::PointTransfer transfer =
      frequency::vessel_point_transfer(m, file.parent_path(), m.sea->spectrum->heading);

  int tip_index() const {
    for (std::size_t p = 0; p < m.points.size(); ++p)
      if (m.points[p].name == m.vessel->point) return static_cast<int>(p);
    return -1;
  }
};

}  // namespace

TEST_CASE("irregular sea: the top tension's sigma against the mean over time-domain realisations",
          "[frequency][slow]") {
  // studies/lift_in_waves.toml: 5 t on 175 m of wire under the generic vessel's crane tip, JONSWAP Hs 2.5 m,
  // Tp 9 s, 30 degrees off the bow; 600 s runs.
  LiftInWaves lift;
  auto& [file, input, m, spectrum, lm, solver, tip, transfer] = lift;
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
  // Measured 4.1 % low (4.4 % with the 64 frequencies over the wave band of before): the tip's heave is 3 %
  // lower linearised than with the time domain's finite rotations (sigma 0.273 against 0.282 m), and the wave
  // kinematics on the wire in the splash zone are left out. 8 % holds it with a margin of 2, inside the
  // issue's 10 %.
  CHECK_THAT(fd.top_tension.sigma, WithinRel(sigma, 0.08));
}

TEST_CASE("irregular sea: the automatic frequency grid against a converged one", "[frequency]") {
  // studies/lift_in_waves.toml. The reference: 512 frequencies over the whole wave band (0.42-7.4 rad/s),
  // where 128 already agree to 5e-5; the automatic grid: 42 over the crane tip's band (0.42-1.68 rad/s).
  // Measured -0.021 % in sigma, +0.010 % in Tz, -0.014 % in the payload's heave; held at 0.1 % (a margin
  // of 5; the grid's error wanders with the spacing by about 0.05 %, bench_frequency --grid-study).
  LiftInWaves lift;
  auto& [file, input, m, spectrum, lm, solver, tip, transfer] = lift;
  const auto [lo, hi] = waves::energy_band(*spectrum, 1e-4);
  std::vector<double> fine;
  for (int k = 0; k < 512; ++k)
    fine.push_back(lo + (hi - lo) * k / 511.0);
  const auto reference = frequency::spectral_response(solver, tip, *spectrum, transfer, {.omega = fine});
  const auto automatic = frequency::spectral_response(solver, tip, *spectrum, transfer);
  REQUIRE(reference.converged);
  REQUIRE(automatic.converged);
  CHECK(automatic.omega.size() >= 40);
  CHECK_THAT(automatic.top_tension.sigma, WithinRel(reference.top_tension.sigma, 1e-3));
  CHECK_THAT(automatic.top_tension.tz, WithinRel(reference.top_tension.tz, 1e-3));
  CHECK_THAT(automatic.payload_sigma.z(), WithinRel(reference.payload_sigma.z(), 1e-3));
}

TEST_CASE("the excitation band is where the point moves", "[frequency]") {
  // A point that moves 1 m per metre of wave between 0.6 and 1.0 rad/s only, in a PM sea of Tp 9 s (band
  // 0.42-7.4 rad/s, 129 points 0.054 rad/s apart): the band lies within a point spacing of [0.6, 1.0].
  const auto spectrum = waves::pierson_moskowitz(2.5, 9.0);
  const frequency::PointTransfer box = [](double omega) {
    return Eigen::Vector3cd(0.0, 0.0, omega >= 0.6 && omega <= 1.0 ? 1.0 : 0.0);
  };
  const auto [lo, hi, peak, displacement_high] = frequency::excitation_band(spectrum, box, 1e-4);
  const double spacing = (7.3818 - 0.4237) / 128.0;
  CHECK(lo > 0.6 - spacing);
  CHECK(lo < 0.6 + spacing);
  CHECK(hi > 1.0 - spacing);
  CHECK(hi < 1.0 + spacing);
  // The displacement's own top (1e-6 above) is within the band and a point spacing of 1.0 too.
  CHECK(displacement_high <= hi);
  CHECK(displacement_high > 1.0 - spacing);
  // No motion at all: the wave band.
  const frequency::PointTransfer still = [](double) { return Eigen::Vector3cd::Zero().eval(); };
  const auto band = frequency::excitation_band(spectrum, still, 1e-4);
  const auto wave = waves::energy_band(spectrum, 1e-4);
  CHECK_THAT(band.low, WithinRel(wave.first, 1e-6));
  CHECK_THAT(band.high, WithinRel(wave.second, 1e-6));
  // The PM peak, 2 pi / 9 s, within half the 129 points' spacing.
  CHECK(std::abs(peak - 2.0 * std::numbers::pi / 9.0) <= 0.5 * spacing);
}

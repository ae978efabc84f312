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

/// studies/lift_in_waves.toml linearised, with its crane tip's transfer in the study's sea, or in the sea of
/// peak period tp [s] from heading_deg off the bow.
struct LiftInWaves {
  explicit LiftInWaves(double tp = 0.0, double heading_deg = 0.0) : input(load(file, tp, heading_deg)) {}
  static io::ModelInput load(const std::filesystem::path& file, double tp, double heading_deg) {
    io::ModelInput in = io::load_model(file);
    if (tp > 0.0) {
      in.model.sea->spectrum->tp = tp;
      in.model.sea->spectrum->heading = heading_deg * std::numbers::pi / 180.0;
    }
    return in;
  }
  std::filesystem::path file = std::filesystem::path(SEACABLE_SOURCE_DIR) / "studies/lift_in_waves.toml";
  io::ModelInput input;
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
  // The spacing rule, 0.045 x the peak frequency over the crane tip's band (0.42-1.69 rad/s): 42 points.
  CHECK(automatic.omega.size() == 42);
  CHECK_THAT(automatic.top_tension.sigma, WithinRel(reference.top_tension.sigma, 1e-3));
  CHECK_THAT(automatic.top_tension.tz, WithinRel(reference.top_tension.tz, 1e-3));
  CHECK_THAT(automatic.payload_sigma.z(), WithinRel(reference.payload_sigma.z(), 1e-3));
}

TEST_CASE("irregular sea: the automatic grid's graded tail against a fine one", "[frequency]") {
  // Head seas of Tp 8 s: the crane tip's band reaches 5.45 rad/s, the RAO table ends at 3 and is held
  // beyond, and above where its displacement leaves 1e-6 of its variance the grid steps by 5 %: 71
  // frequencies, where the uniform spacing would take 142. Against the same grid with 0.5 % steps there
  // (228 frequencies): measured 1.5e-7 in the top tension's sigma, 1.7e-7 in the payload's acceleration,
  // 1e-9 in its heave; held at 2e-6 (a margin of 10).
  LiftInWaves lift(8.0, 0.0);
  auto& [file, input, m, spectrum, lm, solver, tip, transfer] = lift;
  const auto graded = frequency::spectral_response(solver, tip, *spectrum, transfer);
  const auto fine = frequency::spectral_response(solver, tip, *spectrum, transfer, {.tail_spacing = 0.005});
  REQUIRE(graded.converged);
  REQUIRE(fine.converged);
  CHECK(graded.omega.size() <= 75);
  CHECK(fine.omega.size() >= 200);
  CHECK(graded.omega.back() == fine.omega.back());  // both end at the band's top
  CHECK_THAT(graded.top_tension.sigma, WithinRel(fine.top_tension.sigma, 2e-6));
  CHECK_THAT(graded.payload_sigma.z(), WithinRel(fine.payload_sigma.z(), 2e-6));
  CHECK_THAT(graded.payload_acceleration_sigma.norm(),
             WithinRel(fine.payload_acceleration_sigma.norm(), 2e-6));
}

TEST_CASE("irregular sea: beam seas' swinging drag damping converges in few passes", "[frequency]") {
  // Beam seas of Tp 6 s: the transverse drag terms' damping swings about its fixed point, each change -0.5
  // to -0.75 times the last, which took 10 passes (2 coarse, 8 on the whole grid; the sway then 1.8 % off
  // the fixed point). With the secant step: measured 5 (2 + 3).
  LiftInWaves lift(6.0, 90.0);
  auto& [file, input, m, spectrum, lm, solver, tip, transfer] = lift;
  const auto fd = frequency::spectral_response(solver, tip, *spectrum, transfer);
  REQUIRE(fd.converged);
  CHECK(fd.iterations + 1 <= 6);
  // The same fixed point as the iteration run to 1e-7 of the damping: the payload's sway (which the
  // transverse drag damps) measured 0.76 % off, the tolerance of 1e-3 being on the largest term's damping
  // and the payload's own drag term a small one; held at 1 %. The top tension, axial on this plumb line,
  // does not see the transverse drag: 2e-14.
  frequency::SpectralOptions tight;
  tight.iteration.tolerance = 1e-7;
  const auto reference = frequency::spectral_response(solver, tip, *spectrum, transfer, tight);
  REQUIRE(reference.converged);
  CHECK_THAT(fd.payload_sigma.y(), WithinRel(reference.payload_sigma.y(), 1e-2));
  CHECK_THAT(fd.top_tension.sigma, WithinRel(reference.top_tension.sigma, 1e-10));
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

// SPDX-License-Identifier: MIT
// What the kinematics sampling tolerance does to a cable run's results: issue 3's 50-segment wire for
// 600 s (implicit) in five seas, three realisations each, with its fairlead held (the waves alone load
// the line) or on the generic ship, at each tolerance against the same run with every call exact. Prints
// every case and the largest relative change of each statistic per tolerance (docs/waves-and-vessel.md,
// "Choosing the tolerance"). Run from the source root (reads studies/data/generic_ocv_rao.csv) or pass
// that file. About 30 s.
// Usage: bench_sea_tolerance [rao_file]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/vessel/crane_tip_series.hpp"
#include "seacable/vessel/rao_table.hpp"
#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sampled_kinematics.hpp"
#include "seacable/waves/sea_kinematics.hpp"

using namespace seacable;

namespace {

struct SeaCase {
  double hs, tp;
  waves::SpreadingKind spreading;
  double exponent, heading;
};

constexpr std::array tolerances{1e-3, 3e-3, 1e-2};

}  // namespace

int main(int argc, char** argv) {
  const std::string rao_file = argc > 1 ? argv[1] : "studies/data/generic_ocv_rao.csv";
  vessel::RaoTable rao = vessel::uniform_rao({});
  try {
    rao = vessel::read_rao_csv(rao_file, model::RaoPhase::lead, model::RaoHeading::towards,
                               model::RaoRotationUnit::degrees);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s (run from the source root or pass the RAO file)\n", e.what());
    return 2;
  }
  const double depth = 100.0, g = 9.80665, duration = 600.0;
  const SeaCase seas[] = {{3.0, 9.0, waves::SpreadingKind::none, 0.0, 0.0},
                          {2.5, 5.0, waves::SpreadingKind::none, 0.0, 0.0},
                          {4.0, 14.0, waves::SpreadingKind::none, 0.0, 0.0},
                          {3.0, 9.0, waves::SpreadingKind::cos_2s, 4.0, 1.2},
                          {6.0, 11.0, waves::SpreadingKind::none, 0.0, 0.0}};
  const waves::StillWater still;
  const vessel::ShipPlacement ship{{0, 0, 0}, 0.0};
  const Eigen::Vector3d fairlead(0, 0, -5);
  std::printf("Relative change of the top tension's statistics, sampled against exact (600 s, implicit)\n");
  std::printf("%5s %5s %7s %5s %5s %8s | %9s %9s %9s %9s\n", "Hs m", "Tp s", "spread", "ship", "seed", "tol",
              "Tmax", "Tmin", "Tstd", "Tmean");
  std::array<std::array<double, 4>, tolerances.size()> worst{};
  for (const auto& s : seas) {
    for (const bool on_ship : {false, true}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        waves::Discretisation d;
        d.duration = duration;
        const waves::RandomSea sea(std::make_shared<waves::Jonswap>(s.hs, s.tp),
                                   waves::Spreading(s.spreading, s.exponent), s.heading, d, depth, g);
        const auto components = sea.realise({seed, 0, 0, 0});
        const auto airy = std::make_shared<const waves::AiryWaves>(components);
        auto model = bench::benchmark_case(50, model::Integrator::implicit, std::nullopt, duration);
        model.points[1].motion.reset();
        cable::SimulateOptions options{.record_series = false, .steady_water = &still};
        if (on_ship) {
          const double h = vessel::sample_interval(components, rao, ship, fairlead);
          options.point_motions = {
              {1, std::make_shared<const vessel::SampledPointMotion>(
                      vessel::crane_tip_series(components, rao, ship, fairlead, h, duration))}};
        } else {
          model.points[1].kind = model::PointKind::fixed;
        }
        const waves::WavesAndCurrent exact(airy, waves::CurrentField(model::Current{}, depth));
        const auto reference = cable::simulate(model, exact, options);
        for (std::size_t t = 0; t < tolerances.size(); ++t) {
          const waves::WavesAndCurrent sampled(
              airy, waves::CurrentField(model::Current{}, depth),
              std::make_shared<const waves::SamplingPlan>(components, tolerances[t]));
          const auto run = cable::simulate(model, sampled, options);
          if (run.status != cable::RunStatus::ok || reference.status != cable::RunStatus::ok) {
            std::printf("%5.1f %5.0f %7s %5d %5llu %8.0e | diverged\n", s.hs, s.tp,
                        s.spreading == waves::SpreadingKind::none ? "none" : "cos-2s", on_ship ? 1 : 0,
                        static_cast<unsigned long long>(seed), tolerances[t]);
            continue;
          }
          const auto& m = run.metrics;
          const auto& r = reference.metrics;
          const std::array<double, 4> change{
              m.top_tension_max / r.top_tension_max - 1.0, m.top_tension_min / r.top_tension_min - 1.0,
              m.top_tension_std / r.top_tension_std - 1.0, m.top_tension_mean / r.top_tension_mean - 1.0};
          std::printf("%5.1f %5.0f %7s %5d %5llu %8.0e | %9.1e %9.1e %9.1e %9.1e\n", s.hs, s.tp,
                      s.spreading == waves::SpreadingKind::none ? "none" : "cos-2s", on_ship ? 1 : 0,
                      static_cast<unsigned long long>(seed), tolerances[t], change[0], change[1], change[2],
                      change[3]);
          for (std::size_t k = 0; k < 4; ++k)
            worst[t][k] = std::max(worst[t][k], std::abs(change[k]));
        }
      }
    }
  }
  std::printf("\nLargest relative change over the cases\n%8s | %9s %9s %9s %9s\n", "tol", "Tmax", "Tmin",
              "Tstd", "Tmean");
  for (std::size_t t = 0; t < tolerances.size(); ++t)
    std::printf("%8.0e | %9.1e %9.1e %9.1e %9.1e\n", tolerances[t], worst[t][0], worst[t][1], worst[t][2],
                worst[t][3]);
  return 0;
}

// SPDX-License-Identifier: MIT
// Cost of the sea and the ship per run: one 3-hour realisation of crane-tip motion at 0.1 s, and wave
// kinematics per node and time step. Issue 4's target: together under 10 % of a 50-segment cable run.
// Run from the source root (reads studies/data/generic_ocv_rao.csv) or pass that file. Prints a table.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "seacable/vessel/crane_tip_series.hpp"
#include "seacable/vessel/rao_response.hpp"
#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sea_kinematics.hpp"

using namespace seacable;
using Clock = std::chrono::steady_clock;

namespace {
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
}  // namespace

int main(int argc, char** argv) {
  const std::string rao_file = argc > 1 ? argv[1] : "studies/data/generic_ocv_rao.csv";
  const double duration = 10800.0, dt = 0.1, depth = 300.0, g = 9.81;
  vessel::RaoTable rao = vessel::uniform_rao({});
  try {
    rao = vessel::read_rao_csv(rao_file, model::RaoPhase::lead, model::RaoHeading::towards,
                               model::RaoRotationUnit::degrees);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s (run from the source root or pass the RAO file)\n", e.what());
    return 2;
  }
  const vessel::ShipPlacement ship{{0, 0, 0}, 0.0};
  const Eigen::Vector3d tip(-35.0, 8.0, 25.0);
  double sink = 0.0;  // keeps the work observable

  std::printf("3-hour crane-tip realisation, JONSWAP Hs 3 m Tp 9 s, dt %.1f s (%zu samples x 18 series)\n",
              dt, static_cast<std::size_t>(duration / dt) + 1);
  std::printf("%-12s %14s %14s %16s %14s\n", "components", "sea state ms", "realise ms", "crane tip ms",
              "total ms");
  for (std::size_t n : {100u, 200u, 400u}) {
    waves::Discretisation d;
    d.components = n;
    d.duration = duration;
    auto start = Clock::now();
    const waves::RandomSea sea(std::make_shared<waves::Jonswap>(3.0, 9.0), waves::Spreading(), 2.8, d, depth,
                               g);
    const double prepare = since(start);
    const int repeats = 5;
    double realise = 0.0, tip_time = 0.0;
    for (int r = 0; r < repeats; ++r) {
      start = Clock::now();
      const auto w = sea.realise({1, 0, static_cast<std::uint64_t>(r), 0});
      realise += since(start);
      start = Clock::now();
      const auto motion = vessel::crane_tip_series(w, rao, ship, tip, dt, duration);
      tip_time += since(start);
      sink += motion.at(1234.5).position.z();
    }
    std::printf("%-12zu %14.2f %14.3f %16.1f %14.1f\n", n, 1e3 * prepare, 1e3 * realise / repeats,
                1e3 * tip_time / repeats, 1e3 * (realise + tip_time) / repeats);
  }

  std::printf(
      "\nSampled crane-tip motion vs direct RAO summation, per call of PointMotion::at (200 components)\n");
  {
    waves::Discretisation d;
    d.duration = duration;
    const waves::RandomSea sea(std::make_shared<waves::Jonswap>(3.0, 9.0), waves::Spreading(), 2.8, d, depth,
                               g);
    const auto w = sea.realise({1, 0, 0, 0});
    const auto sampled = vessel::crane_tip_series(w, rao, ship, tip, dt, duration);
    const vessel::RaoPointMotion direct(w, rao, ship, tip);
    const int calls = 200000;
    for (const auto& [name, motion] :
         {std::pair<const char*, const vessel::PointMotion*>{"sampled", &sampled},
          std::pair<const char*, const vessel::PointMotion*>{"direct", &direct}}) {
      const auto start = Clock::now();
      for (int i = 0; i < calls; ++i)
        sink += motion->at(0.0537 * i).acceleration.z();
      std::printf("%-12s %10.1f ns per call\n", name, 1e9 * since(start) / calls);
    }
  }

  std::printf(
      "\nWave kinematics per node-step: 51 nodes from z = +1 m to -150 m, Wheeler stretching, plus "
      "current\n");
  std::printf("%-12s %18s %18s %22s\n", "components", "ns per node-step", "surface zone ns",
              "deep (z < -50 m) ns");
  for (std::size_t n : {100u, 200u, 400u}) {
    waves::Discretisation d;
    d.components = n;
    d.duration = duration;
    const waves::RandomSea sea(std::make_shared<waves::Jonswap>(3.0, 9.0), waves::Spreading(), 2.8, d, depth,
                               g);
    const auto waves_field = std::make_shared<const waves::AiryWaves>(sea.realise({1, 0, 0, 0}));
    model::Current current{.profile = model::CurrentProfile::power_law, .surface_speed = 0.5};
    const waves::WavesAndCurrent water(waves_field, waves::CurrentField(current, depth));
    const int steps = 2000;
    double all = 0.0, shallow = 0.0, deep = 0.0;
    int n_shallow = 0, n_deep = 0;
    for (int node = 0; node <= 50; ++node) {
      const Eigen::Vector3d p(3.0, 1.0, 1.0 - 151.0 * node / 50.0);
      const auto start = Clock::now();
      for (int s = 0; s < steps; ++s)
        sink += water.at(p, 0.01 * s).velocity.x();
      const double t = since(start);
      all += t;
      if (p.z() > -10.0) shallow += t, ++n_shallow;
      if (p.z() < -50.0) deep += t, ++n_deep;
    }
    std::printf("%-12zu %18.0f %18.0f %22.0f\n", n, 1e9 * all / (51.0 * steps),
                1e9 * shallow / (n_shallow * steps), 1e9 * deep / (n_deep * steps));
  }
  std::printf("\n(checksum %g)\n", sink);
  return 0;
}

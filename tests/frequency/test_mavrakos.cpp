// SPDX-License-Identifier: MIT
// Seed 001's buoy finding that the frequency domain reproduces: a buoy moves the top tension's minimum
// (the anti-resonance of the first elastic mode) below the bare line's, the further the more net buoyancy
// a single buoy has (Mavrakos & Chatjigeorgiou 1997, Fig. 3; docs/frequency-domain.md).
#include <catch2/catch.hpp>
#include <filesystem>

#include "../../bench/mavrakos_variants.hpp"
#include "seacable/io/load_model.hpp"

using namespace seacable;

namespace {

/// The frequency of the smallest top tension amplitude over 0.3-2 rad/s: a 0.02 rad/s grid, then the
/// vertex of the parabola through the grid minimum and its neighbours.
double anti_resonance(const model::Model& m) {
  const auto lm = frequency::linearise(m);
  std::vector<double> omega;
  for (int k = 15; k <= 100; ++k)
    omega.push_back(0.02 * k);
  const auto a = mavrakos::top_tension_sweep(lm, 1, omega);
  std::size_t j = 1;
  for (std::size_t k = 1; k + 1 < a.size(); ++k)
    if (a[k] < a[j]) j = k;
  const double h = omega[1] - omega[0];
  return omega[j] + 0.5 * h * (a[j - 1] - a[j + 1]) / (a[j - 1] - 2.0 * a[j] + a[j + 1]);
}

}  // namespace

TEST_CASE("Mavrakos buoys: more net buoyancy on one buoy lowers the top tension's minimum", "[frequency]") {
  const auto input =
      io::load_model(std::filesystem::path(SEACABLE_SOURCE_DIR) / "studies/mavrakos_buoys_fd.toml");
  REQUIRE(input.model.points[1].name == "fairlead");
  const auto variants = mavrakos::variants();  // 0: no buoy; 1-3: one buoy of 20, 35, 50 %
  std::vector<double> w;
  for (int v = 0; v <= 3; ++v)
    w.push_back(anti_resonance(mavrakos::with_buoys(input.model, variants[static_cast<std::size_t>(v)])));
  INFO("anti-resonance: no buoy " << w[0] << ", one buoy of 20 % " << w[1] << ", 35 % " << w[2] << ", 50 % "
                                  << w[3] << " rad/s");
  // Measured 1.727, 1.488, 1.370, 1.339 rad/s (refined): steps of 0.24, 0.12, 0.031; each check asks for
  // a third of its step or less, well above the refinement's error on a 0.02 grid (below 1e-3 where the
  // minimum is smooth).
  CHECK(w[1] < w[0] - 0.1);
  CHECK(w[2] < w[1] - 0.02);
  CHECK(w[3] < w[2] - 0.01);
}

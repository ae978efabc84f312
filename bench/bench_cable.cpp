// SPDX-License-Identifier: MIT
// The cable model's reference benchmark (issue 3): a 110 m steel wire from an anchor at (-50, 0, -100) to a
// fairlead at (0, 0, -5) in 100 m of water, the fairlead heaved 1 m at 8 s, 600 s simulated, 50 and 200
// segments, each integrator; wall time, node-steps per second, and the max and standard deviation of the
// fairlead tension against a converged reference (implicit, 400 segments, dt 2.5 ms). Prints a table.
// Usage: bench_cable [duration_s]   (600 by default; shorter for a quick look)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"

using namespace seacable;

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 600.0;
  const waves::StillWater water;
  std::printf("reference: implicit, 400 segments, dt 2.5 ms, %g s ...\n", duration);
  const auto ref = cable::simulate(bench::benchmark_case(400, model::Integrator::implicit, 0.0025, duration),
                                   water, {.record_series = false});
  std::printf("  max %.6g N, std %.6g N (%.1f s wall)\n\n", ref.metrics.top_tension_max,
              ref.metrics.top_tension_std, ref.wall_time);
  std::printf("%-9s %8s %10s %10s %14s %12s %12s %8s\n", "scheme", "segments", "dt [ms]", "wall [s]",
              "node-steps/s", "max err [%]", "std err [%]", "status");
  for (const std::int64_t segments : {50, 200}) {
    for (const auto scheme : {model::Integrator::explicit_, model::Integrator::implicit}) {
      const auto r = cable::simulate(bench::benchmark_case(segments, scheme, std::nullopt, duration), water,
                                     {.record_series = false});
      const double node_steps = static_cast<double>(r.steps) * static_cast<double>(segments + 1);
      std::printf("%-9s %8lld %10.3f %10.3f %14.3g %12.3f %12.3f %8s\n", r.integrator.c_str(),
                  static_cast<long long>(segments), r.time_step * 1e3, r.wall_time, node_steps / r.wall_time,
                  100.0 * (r.metrics.top_tension_max / ref.metrics.top_tension_max - 1.0),
                  100.0 * (r.metrics.top_tension_std / ref.metrics.top_tension_std - 1.0),
                  r.status == cable::RunStatus::ok ? "ok" : r.message.c_str());
    }
  }
  return 0;
}

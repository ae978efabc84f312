// SPDX-License-Identifier: MIT
// Bending stiffness (issue 19): what it costs per step on issue 3's benchmark wire (the same line with and
// without EI, each integrator at its automatic step), and the shipped jumper studies' 107 s runs, implicit
// at the automatic step and at 2.5 ms and explicit at 0.5 ms, with their top tension figures. Prints tables.
// Usage: bench_bending [duration_s]   (benchmark-line duration, 600 by default)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/cable/statics.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/study/run_case.hpp"

using namespace seacable;

namespace {

/// Best of three wall times of a run [s] (the machine is shared), and that run.
cable::RunResult best_of_three(const auto& run) {
  cable::RunResult best = run();
  for (int k = 0; k < 2; ++k) {
    cable::RunResult r = run();
    if (r.wall_time < best.wall_time) best = std::move(r);
  }
  return best;
}

/// Wall time of one Newton iteration's work [us]: the loads with their tangent, the implicit Newton matrix
/// (2 M + dt^2 K at rho_inf = 0 and dt = 0.1 s), its factorisation and the solve, on the benchmark line at
/// its static equilibrium, best of five batches of 2000.
double newton_iteration_us(const model::Model& m) {
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  cable::Loads loads = system.make_loads();
  cable::BlockSolver solver(system.free_count(), system.edges());
  cable::BlockSystem matrix;
  matrix.resize(system.free_count(), system.edges());
  const Eigen::Matrix3Xd x = cable::solve_statics(system).x;
  const Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, x.cols());
  Eigen::Matrix3Xd rhs(3, x.cols());
  double best = 1e300;
  for (int batch = 0; batch < 5; ++batch) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 2000; ++k) {
      system.evaluate(1.0, x, v, true, loads);
      for (std::size_t f = 0; f < matrix.diagonal.size(); ++f)
        matrix.diagonal[f] = 2.0 * loads.mass[f] + 0.01 * loads.stiffness.diagonal[f];
      for (std::size_t e = 0; e < matrix.coupling.size(); ++e)
        matrix.coupling[e] = 0.01 * loads.stiffness.coupling[e];
      if (solver.factorize(matrix).singular) return -1.0;
      rhs = loads.force;
      solver.solve(rhs);
    }
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 2000);
  }
  return 1e6 * best;
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 600.0;
  const waves::StillWater water;
  // EI of a light umbilical of the wire's size (47 mm): 2 kN m^2 makes every interior node a hinge and the
  // implicit pattern block-pentadiagonal, which is what is measured.
  const double ei = 2.0e3;
  std::printf("benchmark wire (110 m, heaved fairlead), %g s, with and without EI = %g N m^2\n", duration,
              ei);
  std::printf("one Newton iteration (loads and tangent, factorisation, solve) at the static equilibrium\n");
  std::printf("%8s %14s %14s %12s\n", "segments", "us EI=0", "us EI", "extra [%]");
  for (const std::int64_t segments : {50, 200}) {
    model::Model m = bench::benchmark_case(segments, model::Integrator::implicit, std::nullopt, duration);
    const double plain = newton_iteration_us(m);
    m.line_types[0].ei = ei;
    const double bent = newton_iteration_us(m);
    std::printf("%8lld %14.2f %14.2f %12.1f\n", static_cast<long long>(segments), plain, bent,
                100.0 * (bent / plain - 1.0));
  }
  std::printf("\nwhole runs, per step (split steps counted in the wall time, not in the steps)\n");
  std::printf("%-9s %8s %10s %12s %12s %12s %14s %10s\n", "scheme", "segments", "dt [ms]", "us/step EI=0",
              "us/step EI", "extra [%]", "split EI=0/EI", "status");
  for (const std::int64_t segments : {50, 200}) {
    for (const auto scheme : {model::Integrator::explicit_, model::Integrator::implicit}) {
      double per_step[2] = {0.0, 0.0};
      long long split[2] = {0, 0};
      std::string status = "ok";
      double dt = 0.0;
      for (int with_ei = 0; with_ei < 2; ++with_ei) {
        model::Model m = bench::benchmark_case(segments, scheme, std::nullopt, duration);
        if (with_ei == 1) m.line_types[0].ei = ei;
        // The same step for both, the one without EI chose: the comparison is per step.
        if (with_ei == 1) m.simulation.time_step = dt;
        const auto r = best_of_three([&] { return cable::simulate(m, water, {.record_series = false}); });
        if (with_ei == 0) dt = r.time_step;
        per_step[with_ei] = 1e6 * r.wall_time / static_cast<double>(r.steps);
        split[with_ei] = r.substeps;
        if (r.status != cable::RunStatus::ok) status = r.message;
      }
      const std::string splits = std::to_string(split[0]) + "/" + std::to_string(split[1]);
      std::printf("%-9s %8lld %10.3f %12.2f %12.2f %12.1f %14s %10s\n",
                  scheme == model::Integrator::implicit ? "implicit" : "explicit",
                  static_cast<long long>(segments), dt * 1e3, per_step[0], per_step[1],
                  100.0 * (per_step[1] / per_step[0] - 1.0), splits.c_str(), status.c_str());
    }
  }

  std::printf("\njumper studies (studies/jumper_*.toml, 107 s)\n");
  std::printf("%-6s %-9s %9s %9s %12s %12s %12s %12s %8s\n", "study", "scheme", "dt [ms]", "wall [s]",
              "static [kN]", "max [kN]", "min [kN]", "std [kN]", "status");
  for (const char axis : {'x', 'y', 'z'}) {
    const std::filesystem::path file =
        std::filesystem::path(SEACABLE_SOURCE_DIR) / "studies" / (std::string("jumper_") + axis + ".toml");
    const model::Model base = io::load_model(file.string()).model;
    struct Variant {
      model::Integrator scheme;
      std::optional<double> dt;
    };
    for (const Variant v :
         {Variant{model::Integrator::implicit, std::nullopt}, Variant{model::Integrator::implicit, 0.0025},
          Variant{model::Integrator::explicit_, 0.0005}}) {
      model::Model m = base;
      m.simulation.integrator = v.scheme;
      m.simulation.time_step = v.dt;
      const auto r = best_of_three([&] { return study::run_model(m, file.parent_path(), {}, false); });
      std::printf("%-6s %-9s %9.2f %9.3f %12.3f %12.3f %12.3f %12.4f %8s\n",
                  (std::string("jumper_") + axis).c_str(), r.integrator.c_str(), r.time_step * 1e3,
                  r.wall_time, r.static_top_tension / 1e3, r.metrics.top_tension_max / 1e3,
                  r.metrics.top_tension_min / 1e3, r.metrics.top_tension_std / 1e3,
                  r.status == cable::RunStatus::ok ? "ok" : r.message.c_str());
    }
  }
  return 0;
}

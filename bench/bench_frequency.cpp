// SPDX-License-Identifier: MIT
// Frequency domain: (1) the buoy study of Mavrakos & Chatjigeorgiou (1997), the top tension amplitude per
// metre of fairlead motion against frequency for no buoy and 1, 2, 3 buoys of Table 2; (2) the cost of a
// frequency-domain evaluation of one sea state against one 600 s time-domain run of the same lift, with the
// errors of sigma and MPM beside it, and the phases of an evaluation timed apart.
//   build/bench/bench_frequency [--realisations N]   (default 4)
//     --large-amplitude  also (3) seed 001's Fig. 12, frequency against time domain at 1 m and 10 m of
//                        fairlead motion (24 time-domain runs)
//     --two-buoys        also (4) seed 001's Fig. 11, two buoys, the tension below each against the time
//                        domain at 1 m and 10 m (14 time-domain runs)
//     --sea-states       also (5) the cost of (2) in 15 sea states (Tp 6-14 s, 0-90 degrees; 15
//                        time-domain runs)
//     --near-slack       also (6) the lift of (2) in beam seas of growing Hs until it goes slack, against
//                        the time domain (7 x N time-domain runs)
//   build/bench/bench_frequency --profile-runs N    only N study evaluations of the lift (for perf)
//   build/bench/bench_frequency --grid-study [--all-grids] [--dump-spectrum]
//                        only the automatic frequency grid's convergence (with more grids; with the
//                        reference top-tension spectrum printed)
// Prints tables. Asserts nothing.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <utility>

#include "mavrakos_variants.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/frequency/frequency_run.hpp"
#include "seacable/frequency/spectral_response.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/study/run_case.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sea_from_model.hpp"
#include "seacable/waves/water_kinematics.hpp"

using namespace seacable;
using clock_type = std::chrono::steady_clock;

namespace {

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

int point_index(const model::Model& m, const std::string& name) {
  for (std::size_t p = 0; p < m.points.size(); ++p)
    if (m.points[p].name == name) return static_cast<int>(p);
  return -1;
}

void buoy_study() {
  const auto input =
      io::load_model(std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/mavrakos_buoys_fd.toml");
  std::vector<double> omega;
  for (int k = 1; k <= 100; ++k)
    omega.push_back(0.02 * k);
  std::printf(
      "Mavrakos & Chatjigeorgiou (1997): top tension amplitude per metre of fairlead motion [kN/m]\n");
  std::printf("%-10s %6s %9s | %8s %8s | %8s %8s | %8s %8s | %7s %9s | %6s %7s\n", "variant", "NB %", "H MN",
              "w_min", "T_min", "w_max", "T_max", "T@0.344", "T@1.0", "max/min", "max@0-2", "w_dip", "T_dip");
  std::printf(
      "(w_min, T_min, w_max, T_max over 0.1-1.2 rad/s; max@0-2 over the whole sweep; w_dip, T_dip: "
      "the lowest amplitude over 0.3-2 rad/s)\n");
  const int fairlead = point_index(input.model, "fairlead");
  for (const auto& v : mavrakos::variants()) {
    const auto lm = frequency::linearise(mavrakos::with_buoys(input.model, v));
    const auto t0 = clock_type::now();
    const auto amp = mavrakos::top_tension_sweep(lm, fairlead, omega);
    const double sweep_time = seconds_since(t0);
    // The wave band the paper's findings are about: 0.1 to 1.2 rad/s (Fig. 11's range).
    const auto lo = std::min_element(amp.begin() + 4, amp.begin() + 60);
    const auto hi = std::max_element(amp.begin() + 4, amp.begin() + 60);
    const double peak = *std::max_element(amp.begin(), amp.end());
    // The anti-resonance of the top tension (the first elastic mode's minimum, Fig. 3) over 0.3-2 rad/s.
    const auto dip = std::min_element(amp.begin() + 14, amp.end());
    const auto& d = lm.discretisation;
    const auto top = static_cast<std::size_t>(d.line_segments.front().back());
    const Eigen::Vector3d t =
        (lm.positions.col(d.segments[top].b) - lm.positions.col(d.segments[top].a)).normalized();
    const double h = lm.statics.tension[static_cast<Eigen::Index>(top)] * t.x();
    const auto at = [&](double w) {
      std::vector<double> a = mavrakos::top_tension_sweep(lm, fairlead, {w});
      return a[0];
    };
    std::printf(
        "%-10s %6.1f %9.3f | %8.2f %8.1f | %8.2f %8.1f | %8.1f %8.1f | %7.2f %9.1f | %6.2f %7.1f (%.1f ms, "
        "%zu freqs)\n",
        v.label.c_str(), v.total_net_buoyancy, h / 1e6, omega[static_cast<std::size_t>(lo - amp.begin())],
        *lo / 1e3, omega[static_cast<std::size_t>(hi - amp.begin())], *hi / 1e3, at(0.344) / 1e3,
        at(1.0) / 1e3, *hi / *lo, peak / 1e3, omega[static_cast<std::size_t>(dip - amp.begin())], *dip / 1e3,
        1e3 * sweep_time, omega.size());
  }
}

/// The first harmonic amplitude of a sampled signal over its last `periods` whole periods.
double first_harmonic(const std::vector<double>& t, const std::vector<double>& y, double period,
                      int periods) {
  const double omega = 2.0 * std::numbers::pi / period, start = t.back() - periods * period;
  std::complex<double> sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {  // the last sample repeats the first of the window
    if (t[k] < start - 1e-9) continue;
    sum += y[k] * std::exp(std::complex<double>(0.0, -omega * t[k]));
    ++n;
  }
  return 2.0 * std::abs(sum) / n;
}

/// The unit tangent of the first line's top segment at equilibrium: the fairlead motion's direction.
Eigen::Vector3d top_tangent(const frequency::LinearModel& lm) {
  const auto& d = lm.discretisation;
  const cable::Segment& top = d.segments[static_cast<std::size_t>(d.line_segments.front().back())];
  return (lm.positions.col(top.b) - lm.positions.col(top.a)).normalized();
}

/// The time domain's run of `base` with point `fairlead` moving by `amplitude` sin(2 pi t / period): a
/// ramp of 2 periods, 8 in all, 64 samples per period; first_harmonic over its last 4.
cable::RunResult harmonic_run(const model::Model& base, int fairlead, const Eigen::Vector3d& amplitude,
                              double period) {
  model::Model m = base;
  m.points[static_cast<std::size_t>(fairlead)].motion =
      model::RegularMotion{.amplitude = amplitude, .period = period};
  m.simulation.ramp = 2.0 * period;
  m.simulation.duration = 8.0 * period;
  m.simulation.output_interval = period / 64.0;
  return cable::simulate(m, waves::StillWater{});
}

/// Seed 001's Fig. 12: one Type I buoy at 2100 m (50 %) and no buoy, fairlead motion of 1 m and 10 m
/// along the static top tangent, the frequency domain's top tension amplitude per metre against the time
/// domain's first harmonic (over the last 4 of 8 periods, 2 of them the ramp) on the same model.
void large_amplitude() {
  const auto input =
      io::load_model(std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/mavrakos_buoys_fd.toml");
  const int fairlead = point_index(input.model, "fairlead");
  const std::vector<double> omega{0.1, 0.2, 0.344, 0.5, 0.7, 1.0};
  std::printf(
      "\nMavrakos & Chatjigeorgiou (1997) Fig. 12: top tension amplitude per metre of fairlead motion "
      "[kN/m], frequency domain (FD) against time domain (TD, first harmonic)\n");
  std::printf("%-14s %6s |", "variant", "a m");
  for (const double w : omega)
    std::printf(" %7.3g rad/s FD/TD    ", w);
  std::printf("\n");
  for (const mavrakos::Variant& v :
       {mavrakos::Variant{"no buoy", -1, {}, 0.0}, mavrakos::Variant{"1 x I at 2100", 0, {2100.0}, 50.0}}) {
    const model::Model base = mavrakos::with_buoys(input.model, v);
    const auto lm = frequency::linearise(base);
    const Eigen::Vector3d tangent = top_tangent(lm);
    for (const double a : {1.0, 10.0}) {
      const auto fd = mavrakos::top_tension_sweep(lm, fairlead, omega, a);
      std::printf("%-14s %6.0f |", v.label.c_str(), a);
      for (std::size_t k = 0; k < omega.size(); ++k) {
        const double period = 2.0 * std::numbers::pi / omega[k];
        const auto td = harmonic_run(base, fairlead, a * tangent, period);
        const double td_amplitude = td.status == cable::RunStatus::ok
                                        ? first_harmonic(td.series.time, td.series.top_tension, period, 4) / a
                                        : NAN;
        std::printf(" %8.1f / %8.1f (%+4.0f%%)", fd[k] / 1e3, td_amplitude / 1e3,
                    100.0 * (fd[k] / td_amplitude - 1.0));
      }
      std::printf("\n");
    }
  }
}

/// Seed 001's Fig. 11: two Type V buoys at 2100 and 2850 m (35 %), fairlead motion of 1 m and 10 m along the
/// static top tangent: the dynamic tension amplitude per metre at the top and in the segments just below
/// (on the anchor side of) each buoy, frequency domain against the time domain's first harmonic (over the
/// last 4 of 8 periods, 2 of them the ramp) on the same model.
void two_buoys() {
  const auto input =
      io::load_model(std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/mavrakos_buoys_fd.toml");
  const int fairlead = point_index(input.model, "fairlead");
  const std::vector<double> omega{0.1, 0.2, 0.344, 0.5, 0.7, 1.0, 1.2};
  const mavrakos::Variant v{"2 x V", 4, {2100.0, 2850.0}, 35.0};
  const model::Model base = mavrakos::with_buoys(input.model, v);
  const auto lm = frequency::linearise(base);
  const auto& d = lm.discretisation;
  // The segments that end at each buoy's node, coming from the anchor (end A).
  std::vector<std::size_t> below;
  for (std::size_t si = 0; si < d.segments.size(); ++si)
    if (d.nodes[static_cast<std::size_t>(d.segments[si].b)].buoy >= 0) below.push_back(si);
  const Eigen::Vector3d tangent = top_tangent(lm);
  std::printf(
      "\nMavrakos & Chatjigeorgiou (1997) Fig. 11: two Type V buoys at 2100 and 2850 m (35 %%), dynamic "
      "tension amplitude per metre of fairlead motion [kN/m], frequency domain (FD) / time domain (TD, first "
      "harmonic): at the top (load cell), below buoy 1 (2100 m), below buoy 2 (2850 m)\n");
  std::printf("%6s %6s | %-26s | %-26s | %-26s\n", "a m", "w", "top FD / TD", "below buoy 1 FD / TD",
              "below buoy 2 FD / TD");
  frequency::HarmonicSolver solver(lm);
  for (const double a : {1.0, 10.0})
    for (const double w : omega) {
      const auto fd = solver.solve(w, {{fairlead, (a * tangent).cast<std::complex<double>>()}});
      const double period = 2.0 * std::numbers::pi / w;
      const auto td = harmonic_run(base, fairlead, a * tangent, period);
      const auto harmonic = [&](const std::vector<double>& y) {
        return td.status == cable::RunStatus::ok ? first_harmonic(td.series.time, y, period, 4) / a : NAN;
      };
      const auto column = [&](std::size_t si) {
        std::vector<double> y(static_cast<std::size_t>(td.series.tension.rows()));
        for (std::size_t k = 0; k < y.size(); ++k)
          y[k] = td.series.tension(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(si));
        return y;
      };
      const auto cell = [](double f, double t) {
        std::printf(" | %7.1f / %7.1f (%+4.0f%%)  ", f / 1e3, t / 1e3, 100.0 * (f / t - 1.0));
      };
      std::printf("%6.0f %6.3f", a, w);
      cell(std::abs(fd.top_tension) / a, harmonic(td.series.top_tension));
      for (const std::size_t si : below)
        cell(std::abs(fd.tension[static_cast<Eigen::Index>(si)]) / a,
             td.series.tension.rows() > 0 ? harmonic(column(si)) : NAN);
      std::printf("\n");
    }
}

/// Mean wall time of `f` over `repeats` calls.
template <class F>
double timed(int repeats, F&& f) {
  const auto t0 = clock_type::now();
  for (int r = 0; r < repeats; ++r)
    f();
  return seconds_since(t0) / repeats;
}

void cost(int realisations) {
  const std::filesystem::path file = std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/lift_in_waves.toml";
  const auto input = io::load_model(file);
  const model::Model& m = input.model;
  const auto spectrum = waves::make_spectrum(*m.sea->spectrum, m.environment.gravity);
  const double heading = m.sea->spectrum->heading;
  const double duration = m.simulation.duration - m.simulation.metrics_start();
  const int tip = point_index(m, m.vessel->point);
  constexpr int repeats = 200;  // 0.1 s of each phase: a loaded machine's noise averages out
  // The phases of one evaluation, each timed on its own.
  frequency::PointTransfer transfer;
  const double rao_time =
      timed(repeats, [&] { transfer = frequency::vessel_point_transfer(m, file.parent_path(), heading); });
  const double band_time =
      timed(repeats, [&] { (void)frequency::excitation_band(*spectrum, transfer, 1e-4); });
  frequency::LinearModel lm;
  const double linearise_time = timed(repeats, [&] { lm = frequency::linearise(m); });
  frequency::HarmonicSolver solver(lm);
  frequency::SpectralResponse fd;
  const double spectral_time = timed(repeats, [&] {
    fd = frequency::spectral_response(solver, tip, *spectrum, transfer, {.duration = duration});
  });
  const double solve_time = timed(repeats * 5, [&] {
    (void)solver.solve_linear(fd.omega[fd.omega.size() / 2], {{tip, transfer(fd.omega[fd.omega.size() / 2])}},
                              std::vector<double>(lm.drag.size(), 1.0));
  });
  // Two frequencies at once, as the drag passes solve them (in lanes where the axes are apart).
  const std::vector<frequency::PointExcitation> exc_a{{tip, transfer(fd.omega[fd.omega.size() / 2])}},
      exc_b{{tip, transfer(fd.omega[fd.omega.size() / 2 + 1])}};
  frequency::HarmonicResponse pair_a, pair_b;
  const std::vector<double> unit_damping(lm.drag.size(), 1.0);
  const double pair_time = timed(repeats * 5, [&] {
    solver.solve_linear_pair({fd.omega[fd.omega.size() / 2], fd.omega[fd.omega.size() / 2 + 1]},
                             {&exc_a, &exc_b}, unit_damping, {&pair_a, &pair_b});
  });
  // What a study's run costs: evaluate_frequency_run reads the RAO file, linearises and solves.
  const double run_time =
      timed(repeats, [&] { (void)frequency::evaluate_frequency_run(m, file.parent_path()); });

  double td_time = 0.0, sigma = 0.0, max_mean = 0.0;
  for (int r = 0; r < realisations; ++r) {
    const auto key = waves::realisation_key(m.sea->realisation, 0, static_cast<std::uint64_t>(r), 0);
    const auto t0 = clock_type::now();
    const auto run = study::run_model(m, file.parent_path(), key, false);
    td_time += seconds_since(t0) / realisations;
    sigma += run.metrics.top_tension_std / realisations;
    max_mean += run.metrics.top_tension_max / realisations;
  }
  std::printf("\nOne sea state of studies/lift_in_waves.toml (Hs 2.5 m, Tp 9 s; %zu frequencies)\n",
              fd.omega.size());
  std::printf(
      "phases: RAO table %.3g ms, statics and linearisation %.3g ms, the excitation's band %.3g ms, one "
      "complex solve %.3g us, a pair %.3g us\n",
      1e3 * rao_time, 1e3 * linearise_time, 1e3 * band_time, 1e6 * solve_time, 1e6 * pair_time);
  std::printf("%-58s %10s %9s %9s %9s %8s %8s\n", "", "wall s", "speed-up", "sigma kN", "MPM kN", "sigma %",
              "MPM %");
  const auto row = [&](const std::string& label, double wall, const frequency::SpectralResponse& r) {
    std::printf("%-58s %10.4g %9.0f %9.4g %9.4g %+8.1f %+8.1f\n", label.c_str(), wall, td_time / wall,
                r.top_tension.sigma / 1e3, r.top_tension.mpm / 1e3,
                100.0 * (r.top_tension.sigma / sigma - 1.0), 100.0 * (r.top_tension.mpm / max_mean - 1.0));
  };
  row("FD: linearisation + " + std::to_string(fd.omega.size()) + " frequencies, " +
          std::to_string(fd.iterations + 1) + " drag passes, " + std::to_string(fd.solves) + " solves",
      linearise_time + spectral_time, fd);
  row("FD as a study runs it (evaluate_frequency_run)", run_time, fd);
  std::printf("%-58s %10.4g %9s %9.4g %9.4g\n",
              ("time domain, mean of " + std::to_string(realisations) + " x 600 s").c_str(), td_time, "1",
              sigma / 1e3, max_mean / 1e3);
  std::printf(
      "(speed-up: the time-domain run's wall over the row's; errors against the time domain's mean "
      "sigma and mean maximum)\n");
}

/// Composite Gauss-Legendre of `per_panel` points on the panels between `edges`.
template <int N>
void gauss_panels(const std::vector<double>& edges, std::vector<double>& x, std::vector<double>& w) {
  using rule = boost::math::quadrature::gauss<double, N>;
  x.clear();
  w.clear();
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const double c = 0.5 * (edges[p] + edges[p + 1]), h = 0.5 * (edges[p + 1] - edges[p]);
    std::vector<std::pair<double, double>> pts;
    for (std::size_t k = 0; k < rule::abscissa().size(); ++k) {
      const double a = rule::abscissa()[k], wk = rule::weights()[k];
      pts.emplace_back(c - h * a, h * wk);
      if (a != 0.0) pts.emplace_back(c + h * a, h * wk);
    }
    std::sort(pts.begin(), pts.end());
    for (const auto& [a, b] : pts)
      x.push_back(a), w.push_back(b);
  }
}

/// Sigma of the lift's top tension on several frequency grids against a converged uniform reference.
/// n points from a to b, evenly spaced (uniform) or in a constant ratio (geometric), ends included.
std::vector<double> uniform_points(double a, double b, int n) {
  std::vector<double> x;
  for (int k = 0; k < n; ++k)
    x.push_back(a + (b - a) * k / (n - 1));
  return x;
}
std::vector<double> geometric_points(double a, double b, int n) {
  std::vector<double> x;
  for (int k = 0; k < n; ++k)
    x.push_back(a * std::pow(b / a, double(k) / (n - 1)));
  return x;
}

/// The lift of studies/lift_in_waves.toml linearised in one sea state, with what the grid studies evaluate
/// its spectral response by. Not movable: the solver holds the linear model.
struct LinearLift {
  LinearLift(const model::Model& m, const std::filesystem::path& base_directory)
      : spectrum(waves::make_spectrum(*m.sea->spectrum, m.environment.gravity)),
        transfer(frequency::vessel_point_transfer(m, base_directory, m.sea->spectrum->heading)),
        lm(frequency::linearise(m)),
        solver(lm),
        tip(point_index(m, m.vessel->point)),
        wave_band(waves::energy_band(*spectrum, 1e-4)) {}
  LinearLift(const LinearLift&) = delete;
  LinearLift& operator=(const LinearLift&) = delete;
  [[nodiscard]] frequency::SpectralResponse response(const frequency::SpectralOptions& options) {
    return frequency::spectral_response(solver, tip, *spectrum, transfer, options);
  }
  std::shared_ptr<const waves::Spectrum> spectrum;
  frequency::PointTransfer transfer;
  frequency::LinearModel lm;
  frequency::HarmonicSolver solver;
  int tip;
  std::pair<double, double> wave_band;  ///< rad/s: the wave spectrum's band, 1e-4 in each tail
};

struct GridStudyOptions {
  bool all_grids = false;      ///< also the uniform, log-uniform and Gauss-Legendre grids over the wave band
  bool dump_spectrum = false;  ///< print the reference top-tension spectrum (every 4th of 512 points)
};

void grid_study(const GridStudyOptions& options) {
  const std::filesystem::path file = std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/lift_in_waves.toml";
  const auto input = io::load_model(file);
  LinearLift lift(input.model, file.parent_path());
  const auto& spectrum = lift.spectrum;
  const auto& transfer = lift.transfer;
  const auto [lo, hi] = lift.wave_band;
  const auto run = [&](const std::vector<double>& x, const std::vector<double>& w) {
    return lift.response({.omega = x, .weights = w});
  };
  std::vector<double> fine;  // the converged reference: 512 points over the wave spectrum's whole band
  for (int k = 0; k < 512; ++k)
    fine.push_back(lo + (hi - lo) * k / 511.0);
  const auto ref = lift.response({.omega = fine});
  if (options.dump_spectrum)
    for (std::size_t k = 0; k < ref.omega.size(); k += 4)
      std::printf("%.4f %.6g %.6g\n", ref.omega[k], ref.top_tension_spectrum[k], ref.wave_spectrum[k]);
  std::printf("band %.4f-%.4f rad/s; reference sigma %.2f N (512 uniform), passes %d\n", lo, hi,
              ref.top_tension.sigma, ref.iterations + 1);
  const auto report = [&](const char* label, const std::vector<double>& x, const std::vector<double>& w) {
    const auto r = run(x, w);
    std::printf("%-34s n %3zu passes %d sigma %+8.3f %% tz %+8.3f %% heave %+8.3f %%\n", label, x.size(),
                r.iterations + 1, 100 * (r.top_tension.sigma / ref.top_tension.sigma - 1),
                100 * (r.top_tension.tz / ref.top_tension.tz - 1),
                100 * (r.payload_sigma.z() / ref.payload_sigma.z() - 1));
  };
  if (options.all_grids)
    for (const int n : {16, 24, 32, 48, 64, 128}) {
      report("uniform trapezoid", uniform_points(lo, hi, n), {});
      report("log-uniform trapezoid", geometric_points(lo, hi, n), {});
    }
  for (const int n : {24, 32, 40, 48, 64})
    report(("default grid, " + std::to_string(n)).c_str(), lift.response({.frequencies = n}).omega, {});
  // The band of the excitation: the crane tip's displacement spectrum below, its acceleration's above.
  std::vector<double> pre, disp, acc;
  for (int k = 0; k <= 256; ++k) {
    const double wk = lo + (hi - lo) * k / 256.0;
    const double e = transfer(wk).squaredNorm() * spectrum->density(wk);
    pre.push_back(wk), disp.push_back(e), acc.push_back(wk * wk * wk * wk * e);
  }
  const auto quantile = [&](const std::vector<double>& f, double q) {
    std::vector<double> c(f.size(), 0.0);
    for (std::size_t k = 1; k < f.size(); ++k)
      c[k] = c[k - 1] + 0.5 * (f[k] + f[k - 1]) * (pre[k] - pre[k - 1]);
    const double t = q * c.back();
    for (std::size_t k = 1; k < f.size(); ++k)
      if (c[k] >= t) return pre[k - 1] + (pre[k] - pre[k - 1]) * (t - c[k - 1]) / (c[k] - c[k - 1]);
    return pre.back();
  };
  for (const double tail : {1e-4, 1e-5, 1e-6}) {
    const double tlo = quantile(disp, tail), thi = quantile(acc, 1.0 - tail);
    std::printf("tip band (tail %g) %.4f-%.4f\n", tail, tlo, thi);
    for (const int n : {16, 24, 32, 40, 48})
      report("tip band uniform trapezoid", uniform_points(tlo, thi, n), {});
    for (const int panels : {2, 3, 4, 5, 6}) {
      std::vector<double> x, w;
      gauss_panels<8>(uniform_points(tlo, thi, panels + 1), x, w);
      report("tip band GL8 uniform panels", x, w);
      gauss_panels<8>(geometric_points(tlo, thi, panels + 1), x, w);
      report("tip band GL8 log panels", x, w);
    }
  }
  if (options.all_grids)
    for (const int panels : {2, 3, 4, 6, 8, 12}) {
      const auto edges = uniform_points(lo, hi, panels + 1), log_edges = geometric_points(lo, hi, panels + 1);
      std::vector<double> x, w;
      gauss_panels<8>(edges, x, w);
      report("GL8 uniform panels", x, w);
      gauss_panels<8>(log_edges, x, w);
      report("GL8 log panels", x, w);
      gauss_panels<4>(log_edges, x, w);
      report("GL4 log panels", x, w);
    }
}

/// The lift in the grid study's 15 sea states: Hs 2.5 m, Tp 6-14 s, 0, 30 and 90 degrees off the bow.
template <class F>
void for_each_sea_state(const model::Model& base, F&& f) {
  for (const double tp : {6.0, 8.0, 9.0, 11.0, 14.0})
    for (const double heading : {0.0, 30.0, 90.0}) {
      model::Model m = base;
      m.sea->spectrum->tp = tp;
      m.sea->spectrum->heading = heading * std::numbers::pi / 180.0;
      f(m, tp, heading);
    }
}

/// The automatic grid's error in sigma of the top tension against a converged one (512 frequencies over the
/// wave band) for the lift in other sea states.
void grid_sea_states() {
  const std::filesystem::path file = std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/lift_in_waves.toml";
  const auto input = io::load_model(file);
  std::printf(
      "\nautomatic grid against 512 frequencies over the wave band: error of sigma [%%]; the 64 and 256 "
      "points over the wave band, then the automatic grid with at least 24 ... 64 points (default 40)\n");
  std::printf("%6s %6s %6s %10s |", "Hs m", "Tp s", "dir", "sigma kN");
  const std::vector<int> counts{24, 32, 40, 48, 64};
  for (const int n : counts)
    std::printf(" %7d", n);
  std::printf("\n");
  for_each_sea_state(input.model, [&](model::Model& m, double tp, double heading) {
    LinearLift lift(m, file.parent_path());
    const auto [lo, hi] = lift.wave_band;
    std::vector<double> fine;
    for (int k = 0; k < 512; ++k)
      fine.push_back(lo + (hi - lo) * k / 511.0);
    const double ref = lift.response({.omega = fine}).top_tension.sigma;
    const auto wave_grid = [&](int n) {
      std::vector<double> x;
      for (int k = 0; k < n; ++k)
        x.push_back(lo + (hi - lo) * k / (n - 1.0));
      return lift.response({.omega = x}).top_tension.sigma;
    };
    const auto band = frequency::excitation_band(*lift.spectrum, lift.transfer, 1e-4);
    std::printf(
        "%6.1f %6.1f %6.0f %10.4g | wave band %5.2f-%5.2f: 64 %+7.3f 256 %+7.3f | tip band %5.2f-%5.2f:",
        m.sea->spectrum->hs, tp, heading, ref / 1e3, lo, hi, 100.0 * (wave_grid(64) / ref - 1.0),
        100.0 * (wave_grid(256) / ref - 1.0), band.low, band.high);
    for (const int n : counts)
      std::printf(" %+7.3f", 100.0 * (lift.response({.frequencies = n}).top_tension.sigma / ref - 1.0));
    std::printf("\n");
  });
}

/// The cost of (2) in the grid study's 15 sea states: a study's frequency-domain run
/// (evaluate_frequency_run, the mean of 100) against one 600 s time-domain run of the same sea state
/// (realisation 0; its sigma is one realisation's, beside the frequency domain's for reference only).
void cost_sea_states() {
  const std::filesystem::path file = std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/lift_in_waves.toml";
  const auto input = io::load_model(file);
  std::printf("\nThe cost in other sea states (Hs 2.5 m; one 600 s time-domain run each)\n");
  std::printf("%6s %6s | %11s %6s | %9s %8s %9s | %12s %12s\n", "Tp s", "dir", "frequencies", "solves",
              "FD ms", "TD s", "speed-up", "sigma FD kN", "sigma TD kN");
  std::vector<double> speed_up;
  for_each_sea_state(input.model, [&](model::Model& m, double tp, double heading) {
    const auto spectrum = waves::make_spectrum(*m.sea->spectrum, m.environment.gravity);
    const auto lm = frequency::linearise(m);
    frequency::HarmonicSolver solver(lm);
    const auto fd = frequency::spectral_response(
        solver, point_index(m, m.vessel->point), *spectrum,
        frequency::vessel_point_transfer(m, file.parent_path(), m.sea->spectrum->heading),
        {.duration = m.simulation.duration - m.simulation.metrics_start()});
    const double fd_time =
        timed(100, [&] { (void)frequency::evaluate_frequency_run(m, file.parent_path()); });
    const auto key = waves::realisation_key(m.sea->realisation, 0, 0, 0);
    const auto t0 = clock_type::now();
    const auto td = study::run_model(m, file.parent_path(), key, false);
    const double td_time = seconds_since(t0);
    speed_up.push_back(td_time / fd_time);
    std::printf("%6.1f %6.0f | %11zu %6d | %9.4f %8.3f %9.0f | %12.4g %12.4g\n", tp, heading, fd.omega.size(),
                fd.solves, 1e3 * fd_time, td_time, td_time / fd_time, fd.top_tension.sigma / 1e3,
                td.metrics.top_tension_std / 1e3);
  });
  std::sort(speed_up.begin(), speed_up.end());
  std::printf("speed-up over the 15: least %.0f, median %.0f, most %.0f\n", speed_up.front(),
              speed_up[speed_up.size() / 2], speed_up.back());
}

/// Where the linearisation breaks: the lift of (2) in beam seas of growing Hs (Tp 9 s) until its wire goes
/// slack, the frequency domain against the mean of `realisations` 600 s time-domain runs per sea state.
/// The Gaussian tension has P(T < 0) > 0 for any Hs, and a linear line cannot go slack: near slack the
/// time domain's tension is skewed (its troughs cut off at 0, its crests steeper), which no variance of a
/// linear response shows.
void near_slack(int realisations) {
  const std::filesystem::path file = std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/lift_in_waves.toml";
  const auto input = io::load_model(file);
  std::printf("\nNear slack: the lift in beam seas, Tp 9 s, growing Hs; time domain: mean of %d x 600 s\n",
              realisations);
  std::printf("%5s | %9s %9s %6s | %9s %9s %6s | %9s %9s | %10s %10s\n", "Hs m", "sigma FD", "sigma TD", "%",
              "max FD", "max TD", "%", "min FD", "min TD", "slack FD", "slack TD");
  std::printf("%5s | %9s %9s %6s | %9s %9s %6s | %9s %9s | %10s %10s\n", "", "kN", "kN", "", "kN", "kN", "",
              "kN", "kN", "P(T<0)", "time share");
  for (const double hs : {2.5, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0}) {
    model::Model m = input.model;
    m.sea->spectrum->hs = hs;
    m.sea->spectrum->heading = 0.5 * std::numbers::pi;
    const auto fd = frequency::evaluate_frequency_run(m, file.parent_path());
    double sigma = 0.0, maximum = 0.0, minimum = 0.0, slack = 0.0;
    int ok = 0;
    for (int r = 0; r < realisations; ++r) {
      const auto key = waves::realisation_key(m.sea->realisation, 0, static_cast<std::uint64_t>(r), 0);
      const auto td = study::run_model(m, file.parent_path(), key, false);
      if (td.status != cable::RunStatus::ok) continue;
      ++ok;
      sigma += td.metrics.top_tension_std;
      maximum += td.metrics.top_tension_max;
      minimum += td.metrics.top_tension_min;
      slack += td.metrics.slack_time_fraction;
    }
    if (ok == 0 || fd.status != cable::RunStatus::ok) {
      std::printf("%5.1f | a run failed (frequency domain: %s)\n", hs, fd.message.c_str());
      continue;
    }
    sigma /= ok, maximum /= ok, minimum /= ok, slack /= ok;
    const auto& f = fd.metrics;
    std::printf("%5.1f | %9.2f %9.2f %+6.1f | %9.2f %9.2f %+6.1f | %9.2f %9.2f | %10.2e %10.2e\n", hs,
                f.top_tension_std / 1e3, sigma / 1e3, 100.0 * (f.top_tension_std / sigma - 1.0),
                f.top_tension_max / 1e3, maximum / 1e3, 100.0 * (f.top_tension_max / maximum - 1.0),
                f.top_tension_min / 1e3, minimum / 1e3, f.slack_time_fraction, slack);
  }
  std::printf(
      "(max FD: the Rayleigh MPM over the duration; min FD: the mean less the same multiple of sigma; "
      "TD: the means of the runs' extremes)\n");
}

/// Only `runs` study evaluations of the lift, nothing else: a loop for a profiler (perf record).
void profile_runs(int runs) {
  const std::filesystem::path file = std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/lift_in_waves.toml";
  const auto input = io::load_model(file);
  const double wall =
      timed(runs, [&] { (void)frequency::evaluate_frequency_run(input.model, file.parent_path()); });
  std::printf("evaluate_frequency_run on studies/lift_in_waves.toml: %.4g ms per run (%d runs)\n", 1e3 * wall,
              runs);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Frequency domain: the buoy study of seed 001, the cost against the time domain, the grids"};
  int realisations = 4, profile = 0;
  bool large_amplitude_study = false, two_buoy_study = false, sea_states = false, grids = false;
  GridStudyOptions grid_options;
  app.add_option("--realisations", realisations, "time-domain runs the cost is averaged over")
      ->check(CLI::PositiveNumber);
  app.add_flag("--large-amplitude", large_amplitude_study, "seed 001's Fig. 12 (24 time-domain runs)");
  app.add_flag("--two-buoys", two_buoy_study, "seed 001's Fig. 11 (14 time-domain runs)");
  app.add_flag("--sea-states", sea_states, "the cost in 15 sea states (15 time-domain runs)");
  bool slack = false;
  app.add_flag("--near-slack", slack,
               "the lift in beam seas of growing Hs against the time domain (7 x realisations runs)");
  app.add_option("--profile-runs", profile, "only N study evaluations of the lift (for perf)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--grid-study", grids, "only the automatic frequency grid's convergence");
  app.add_flag("--all-grids", grid_options.all_grids, "with --grid-study: more grids over the wave band");
  app.add_flag("--dump-spectrum", grid_options.dump_spectrum,
               "with --grid-study: print the reference top-tension spectrum");
  CLI11_PARSE(app, argc, argv);
  if (grids) {
    grid_study(grid_options);
    grid_sea_states();
    return 0;
  }
  if (profile > 0) {
    profile_runs(profile);
    return 0;
  }
  buoy_study();
  if (large_amplitude_study) large_amplitude();
  if (two_buoy_study) two_buoys();
  cost(realisations);
  if (sea_states) cost_sea_states();
  if (slack) near_slack(realisations);
  return 0;
}

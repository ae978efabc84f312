// SPDX-License-Identifier: MIT
// Cost of the sea and the ship per run: one 3-hour realisation of crane-tip motion at 0.1 s, and wave
// kinematics per node and time step. Issue 4's target: together under 10 % of a 50-segment cable run.
// Run from the source root (reads studies/data/generic_ocv_rao.csv) or pass that file. Prints tables; the
// last is the share of the sea and the ship in issue 3's 50-segment cable run, with the waves on and off.
// Usage: bench_sea [rao_file] [cable_duration_s]   (600 s by default, as bench_cable)
// Times are the thread's CPU time, less disturbed than wall time on a shared machine.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/vessel/crane_tip_series.hpp"
#include "seacable/vessel/rao_response.hpp"
#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/sampled_kinematics.hpp"
#include "seacable/waves/sea_kinematics.hpp"

using namespace seacable;

namespace {
/// CPU time of this thread [s].
struct Clock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};
double since(double start) {
  return Clock::now() - start;
}

/// Issue 3's benchmark case, 50 segments; here the fairlead follows the ship.
model::Model cable_case(model::Integrator integrator, double duration) {
  return bench::benchmark_case(50, integrator, std::nullopt, duration);
}

/// Passes calls on to the water it wraps and records the first `limit` calls of its moving-point evaluator
/// (point, position, time; and the resets), so that the kinematics part of a run can be replayed and timed
/// alone, by that evaluator and by the stateless at(). Consecutive calls, because the evaluator's cost
/// depends on how far each point moved since its last call. For one thread: the bench only.
class RecordingWater final : public waves::WaterKinematics {
 public:
  RecordingWater(const waves::WaterKinematics& water, std::uint64_t limit) : water_(water), limit_(limit) {}
  waves::WaterMotion at(const Eigen::Vector3d& p, double t) const override { return water_.at(p, t); }
  double elevation(double x, double y, double t) const override { return water_.elevation(x, y, t); }
  std::unique_ptr<waves::MovingPointKinematics> track(std::size_t points) const override {
    calls_recorded_.push_back({resize, Eigen::Vector3d::Zero(), static_cast<double>(points)});
    return std::make_unique<Points>(*this, water_.track(points));
  }
  struct Replay {
    double per_call = 0.0;      ///< s: CPU time per call
    double interpolated = 0.0;  ///< share of the calls a sampler answered by interpolation
    double samples = 0.0;       ///< a sampler's samples per call
  };
  /// CPU time per call of `water`'s moving-point evaluator over the recorded calls, and what a sampler did.
  [[nodiscard]] Replay replay_tracked(const waves::WaterKinematics& water, double& sink) const {
    const double start = Clock::now();
    std::unique_ptr<waves::MovingPointKinematics> points;
    for (const auto& [slot, p, t] : calls_recorded_) {
      if (slot == resize) {
        if (points == nullptr)
          points = water.track(static_cast<std::size_t>(t));
        else
          points->reset(static_cast<std::size_t>(t));
      } else {
        sink += points->at(slot, p, t).velocity.x();
      }
    }
    Replay r{since(start) / recorded()};
    if (const auto* sampled = dynamic_cast<const waves::SampledPointKinematics*>(points.get())) {
      const auto calls = static_cast<double>(sampled->interpolated_count() + sampled->exact_count());
      r.interpolated = static_cast<double>(sampled->interpolated_count()) / calls;
      r.samples = static_cast<double>(sampled->sample_count()) / calls;
    }
    return r;
  }
  [[nodiscard]] double calls() const { return static_cast<double>(calls_); }

 private:
  static constexpr std::size_t resize = static_cast<std::size_t>(-1);
  struct Call {
    std::size_t slot;  ///< or `resize` (then t is the number of points)
    Eigen::Vector3d position;
    double t;
  };
  class Points final : public waves::MovingPointKinematics {
   public:
    Points(const RecordingWater& owner, std::unique_ptr<waves::MovingPointKinematics> inner)
        : owner_(owner), inner_(std::move(inner)) {}
    waves::WaterMotion at(std::size_t slot, const Eigen::Vector3d& p, double t) override {
      if (owner_.calls_++ < owner_.limit_) owner_.calls_recorded_.push_back({slot, p, t});
      return inner_->at(slot, p, t);
    }
    void reset(std::size_t points) override {
      owner_.calls_recorded_.push_back({resize, Eigen::Vector3d::Zero(), static_cast<double>(points)});
      inner_->reset(points);
    }

   private:
    const RecordingWater& owner_;
    std::unique_ptr<waves::MovingPointKinematics> inner_;
  };
  [[nodiscard]] double recorded() const {
    double n = 0.0;
    for (const auto& c : calls_recorded_)
      n += c.slot != resize ? 1.0 : 0.0;
    return n;
  }
  const waves::WaterKinematics& water_;
  std::uint64_t limit_;
  mutable std::uint64_t calls_ = 0;
  mutable std::vector<Call> calls_recorded_;
};

/// The sea and the ship in the cable run: JONSWAP Hs 3 m, Tp 9 s, 100 m of water; the fairlead 5 m below
/// the RAO reference point of the generic vessel. "still" is the same run in still water (the fairlead
/// still on the ship); "ship" is the realisation and the crane-tip series (at vessel::sample_interval, as a
/// study takes it); "kinematics" is the run's calls of the water replayed alone through the moving-point
/// evaluator the run uses (a lower bound: in the run the wave arrays also compete with the solver for the
/// cache), and "waves - still" an upper bound (it includes
/// the solver's extra work in waves). share = (ship + kinematics) / the run in waves. Each case runs with
/// every call evaluated ("exact") and sampled in time at the tolerance shown (SampledPointKinematics); the
/// sampled run's top-tension maximum and standard deviation are compared with the exact run's, and
/// "interp" is the share of its calls answered by interpolation, "samples" the samples per call.
void cable_share(const vessel::RaoTable& rao, double duration, double& sink) {
  std::printf(
      "\nShare of the sea and the ship in issue 3's 50-segment cable run, %g s, fairlead on the ship\n",
      duration);
  std::printf("%-9s %5s %9s %8s %8s %7s %8s %9s %7s %6s %6s %9s %9s %7s %8s\n", "scheme", "comps",
              "kinematics", "still s", "waves s", "ship s", "kinem s", "calls", "ns/call", "share", "upper",
              "dTmax", "dTstd", "interp", "samples");
  const double depth = 100.0, g = 9.80665;
  const waves::StillWater still;
  for (const auto scheme : {model::Integrator::implicit, model::Integrator::explicit_}) {
    for (const std::size_t n : {50u, 100u, 200u}) {
      if (scheme == model::Integrator::explicit_ && n != 200) continue;  // 30 s a run: the 200 case only
      waves::Discretisation d;
      d.duration = duration;
      d.components = n;
      // The ship's cost per run, as in a study: the FFTW plan for this length is made on the first call
      // and kept (cached per size), so the second of two calls is timed.
      double ship_time = 0.0;
      std::shared_ptr<const vessel::SampledPointMotion> tip;
      waves::WaveComponents components;
      for (int repeat = 0; repeat < 2; ++repeat) {
        const auto start = Clock::now();
        const waves::RandomSea sea(std::make_shared<waves::Jonswap>(3.0, 9.0), waves::Spreading(), 0.0, d,
                                   depth, g);
        components = sea.realise({1, 0, 0, 0});
        // As a study samples it: at the longest interval that keeps its acceleration within
        // vessel::crane_tip_tolerance (1/3 s in this sea).
        const double h = vessel::sample_interval(components, rao, {{0, 0, 0}, 0.0}, {0, 0, -5});
        tip = std::make_shared<const vessel::SampledPointMotion>(
            vessel::crane_tip_series(components, rao, {{0, 0, 0}, 0.0}, {0, 0, -5}, h, duration));
        ship_time = since(start);
      }
      const auto model = cable_case(scheme, duration);
      cable::SimulateOptions options{
          .record_series = false, .steady_water = &still, .point_motions = {{1, tip}}};
      // This machine is shared: the implicit runs (a quarter of a second) are timed three times and the
      // fastest kept; the explicit ones (seconds) twice, so that "upper", a difference of two runs, is not
      // one run's noise.
      const int repeats = scheme == model::Integrator::implicit ? 3 : 2;
      const auto fastest = [repeats](auto&& run) {
        double best = std::numeric_limits<double>::infinity();
        for (int r = 0; r < repeats; ++r) {
          const auto begin = Clock::now();
          run();
          best = std::min(best, since(begin));
        }
        return best;
      };
      cable::RunResult calm;
      const double still_time = fastest([&] { calm = cable::simulate(model, still, options); });
      cable::RunMetrics reference;
      for (const double tolerance : {0.0, 1e-3, 1e-2}) {
        auto start = Clock::now();
        std::shared_ptr<const waves::SamplingPlan> plan;
        if (tolerance > 0.0) plan = std::make_shared<const waves::SamplingPlan>(components, tolerance);
        const waves::WavesAndCurrent water(std::make_shared<const waves::AiryWaves>(components),
                                           waves::CurrentField(model::Current{}, depth), plan);
        const double plan_time = since(start);
        // Explicit: the first 2e6 of 2.5e7 calls (the first 48 s), to keep the record under 100 MB.
        const RecordingWater recording(water, scheme == model::Integrator::explicit_ ? 2000000 : 100000000);
        cable::RunResult rough;
        const double waves_time = fastest([&] { rough = cable::simulate(model, water, options); });
        (void)cable::simulate(model, recording, options);  // records the run's calls of the water
        RecordingWater::Replay replay;
        replay.per_call = std::numeric_limits<double>::infinity();
        for (int r = 0; r < repeats; ++r) {
          const auto once = recording.replay_tracked(water, sink);
          if (once.per_call < replay.per_call) replay = once;
        }
        const double kinematics = replay.per_call * recording.calls();
        const double share = (ship_time + plan_time + kinematics) / waves_time;
        const double upper = (ship_time + plan_time + waves_time - still_time) / waves_time;
        if (tolerance == 0.0) reference = rough.metrics;
        const auto& m = rough.metrics;
        char name[16];
        std::snprintf(name, sizeof name, tolerance > 0.0 ? "%.0e" : "exact", tolerance);
        std::printf(
            "%-9s %5zu %9s %8.3f %8.3f %7.3f %8.3f %9.3g %7.0f %5.1f%% %5.0f%% %9.1e %9.1e %6.1f%% %8.3f%s\n",
            rough.integrator.c_str(), n, name, still_time, waves_time, ship_time, kinematics,
            recording.calls(), 1e9 * replay.per_call, 100.0 * share, 100.0 * upper,
            m.top_tension_max / reference.top_tension_max - 1.0,
            m.top_tension_std / reference.top_tension_std - 1.0, 100.0 * replay.interpolated, replay.samples,
            rough.status == cable::RunStatus::ok && calm.status == cable::RunStatus::ok ? "" : " (diverged)");
        sink += m.top_tension_max + calm.metrics.top_tension_max;
      }
    }
  }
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
  const double cable_duration = argc > 2 ? std::atof(argv[2]) : 600.0;
  double sink = 0.0;  // keeps the work observable

  std::printf("3-hour crane-tip realisation, JONSWAP Hs 3 m Tp 9 s, dt %.1f s (%zu samples x 18 series)\n",
              dt, static_cast<std::size_t>(duration / dt) + 1);
  std::printf("(and at the interval a study takes, vessel::sample_interval: crane_tip_tolerance %.0e)\n",
              vessel::crane_tip_tolerance);
  std::printf("%-12s %14s %14s %16s %14s %12s %16s\n", "components", "sea state ms", "realise ms",
              "crane tip ms", "total ms", "interval s", "crane tip ms");
  for (std::size_t n : {100u, 200u, 400u}) {
    waves::Discretisation d;
    d.components = n;
    d.duration = duration;
    auto start = Clock::now();
    const waves::RandomSea sea(std::make_shared<waves::Jonswap>(3.0, 9.0), waves::Spreading(), 2.8, d, depth,
                               g);
    const double prepare = since(start);
    const int repeats = 5;
    double realise = 0.0, tip_time = 0.0, auto_time = 0.0, interval = 0.0;
    for (int r = 0; r < repeats; ++r) {
      start = Clock::now();
      const auto w = sea.realise({1, 0, static_cast<std::uint64_t>(r), 0});
      realise += since(start);
      start = Clock::now();
      const auto motion = vessel::crane_tip_series(w, rao, ship, tip, dt, duration);
      tip_time += since(start);
      sink += motion.at(1234.5).position.z();
      start = Clock::now();
      interval = vessel::sample_interval(w, rao, ship, tip);
      const auto sampled = vessel::crane_tip_series(w, rao, ship, tip, interval, duration);
      auto_time += since(start);
      sink += sampled.at(1234.5).position.z();
    }
    std::printf("%-12zu %14.2f %14.3f %16.1f %14.1f %12.3f %16.1f\n", n, 1e3 * prepare,
                1e3 * realise / repeats, 1e3 * tip_time / repeats, 1e3 * (realise + tip_time) / repeats,
                interval, 1e3 * auto_time / repeats);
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
  cable_share(rao, cable_duration, sink);
  std::printf("\n(checksum %g)\n", sink);
  return 0;
}

// SPDX-License-Identifier: MIT
// Run metrics from the linearised model's response.
#include "seacable/frequency/frequency_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "seacable/frequency/spectral_response.hpp"
#include "seacable/waves/sea_from_model.hpp"

namespace seacable::frequency {
namespace {

constexpr double pi = std::numbers::pi;

int point_index(const model::Model& m, const std::string& name) {
  for (std::size_t p = 0; p < m.points.size(); ++p)
    if (m.points[p].name == name) return static_cast<int>(p);
  return -1;
}

/// Metrics of a Gaussian response (the spectral case): extremes at the Rayleigh MPM over the duration.
void spectral_metrics(const SpectralResponse& r, double duration, double output_interval,
                      cable::RunMetrics& out) {
  const double n = r.top_tension.tz > 0.0 ? duration / r.top_tension.tz : 1.0;
  const double k = std::sqrt(2.0 * std::log(std::max(n, 1.0)));
  out.top_tension_mean = r.top_tension.mean;
  out.top_tension_std = r.top_tension.sigma;
  out.top_tension_max = r.top_tension.mpm;
  out.top_tension_min = r.top_tension.mean - k * r.top_tension.sigma;
  out.top_tension_tz = r.top_tension.tz;
  out.max_tension = (r.tension_mean + k * r.tension_sigma).maxCoeff();
  out.min_tension = std::max(0.0, (r.tension_mean - k * r.tension_sigma).minCoeff());
  // A time share the time domain could not see (below half an output sample over the duration) is none:
  // a study counts a run with any slack as slack, and the Gaussian tail is never exactly 0.
  out.slack_time_fraction =
      r.slack_probability * duration / output_interval >= 0.5 ? r.slack_probability : 0.0;
  if (r.payload_node >= 0) {
    out.payload_heave_std = r.payload_sigma.z();
    out.payload_heave_max = k * r.payload_sigma.z();
    out.payload_max_displacement = k * r.payload_sigma.norm();
    // The velocity and acceleration peak faster than the top tension; the MPM factor of its Tz is kept,
    // which errs low by a few per cent at most (sqrt(2 ln N) grows slowly with N).
    out.payload_max_velocity = k * r.payload_velocity_sigma.norm();
    out.payload_max_acceleration = k * r.payload_acceleration_sigma.norm();
  }
}

/// Metrics of a harmonic response of frequency omega: exact extremes of the sinusoids.
void harmonic_metrics(const LinearModel& lm, const HarmonicResponse& h, double omega, int payload,
                      cable::RunMetrics& out) {
  const double mean = static_end_tension(lm, 0, true), a = std::abs(h.top_tension);
  out.top_tension_mean = mean;
  out.top_tension_std = a / std::sqrt(2.0);
  out.top_tension_max = mean + a;
  out.top_tension_min = mean - a;
  out.top_tension_tz = 2.0 * pi / omega;
  const Eigen::VectorXd amplitude = h.tension.cwiseAbs();
  out.max_tension = (lm.statics.tension + amplitude).maxCoeff();
  out.min_tension = std::max(0.0, (lm.statics.tension - amplitude).minCoeff());
  // The share of a cycle that T0 + A cos(theta) spends below 0, for the segment that spends the most.
  for (Eigen::Index s = 0; s < amplitude.size(); ++s)
    if (amplitude[s] > lm.statics.tension[s])
      out.slack_time_fraction =
          std::max(out.slack_time_fraction, std::acos(lm.statics.tension[s] / amplitude[s]) / pi);
  if (payload >= 0) {
    const Eigen::Vector3cd u = h.node_motion.col(payload);
    out.payload_heave_std = std::abs(u.z()) / std::sqrt(2.0);
    out.payload_heave_max = std::abs(u.z());
    out.payload_max_displacement = u.norm();  // bounds the largest |u(t)| from above (equal on one axis)
    out.payload_max_velocity = omega * u.norm();
    out.payload_max_acceleration = omega * omega * u.norm();
  }
}

}  // namespace

cable::RunResult evaluate_frequency_run(const model::Model& m, const std::filesystem::path& base_directory) {
  const auto start = std::chrono::steady_clock::now();
  cable::RunResult result;
  result.integrator = "frequency";
  try {
    const LinearModel lm = linearise(m);
    result.statics = lm.statics;
    result.static_top_tension = static_end_tension(lm, 0, true);
    HarmonicSolver solver(lm);
    const double duration = m.simulation.duration - m.simulation.metrics_start();
    int payload = -1;
    double heaviest = 0.0;
    for (const int i : lm.discretisation.free_nodes) {
      const auto& node = lm.discretisation.nodes[static_cast<std::size_t>(i)];
      if (node.point >= 0 && node.body_mass > heaviest) heaviest = node.body_mass, payload = i;
    }
    const bool rao = m.vessel && !m.vessel->rao_file.empty() && m.sea;
    if (rao && m.sea->spectrum) {
      const int tip = point_index(m, m.vessel->point);
      const auto spectrum = waves::make_spectrum(*m.sea->spectrum, m.environment.gravity);
      const auto r = spectral_response(solver, tip, *spectrum,
                                       vessel_point_transfer(m, base_directory, m.sea->spectrum->heading),
                                       {.duration = duration});
      if (!r.converged) throw std::runtime_error("frequency domain: the drag linearisation did not converge");
      spectral_metrics(r, duration, m.simulation.output_interval, result.metrics);
    } else if (rao && m.sea->regular_wave) {
      const auto& w = *m.sea->regular_wave;
      const double omega = 2.0 * pi / w.period;
      const Eigen::Vector3cd x = 0.5 * w.height * std::polar(1.0, w.phase) *
                                 vessel_point_transfer(m, base_directory, w.heading)(omega);
      const auto h = solver.solve(omega, {{point_index(m, m.vessel->point), x}});
      if (!h.converged) throw std::runtime_error("frequency domain: the drag linearisation did not converge");
      harmonic_metrics(lm, h, omega, payload, result.metrics);
    } else {
      // The prescribed points' own regular motions, a_k sin(w t + phi_k) = Re{a_k e^(i (phi_k - pi/2)) e^(i w
      // t)}; they must share one period to be one harmonic response.
      std::vector<PointExcitation> excitation;
      double period = 0.0;
      for (std::size_t p = 0; p < m.points.size(); ++p) {
        const auto& motion = m.points[p].motion;
        if (m.points[p].kind != model::PointKind::prescribed || !motion || motion->amplitude.isZero())
          continue;
        if (period > 0.0 && std::abs(motion->period - period) > 1e-9 * period)
          throw std::runtime_error("frequency domain: prescribed motions of different periods");
        period = motion->period;
        PointExcitation e{static_cast<int>(p), {}};
        for (int k = 0; k < 3; ++k)
          e.amplitude[k] = std::polar(motion->amplitude[k], motion->phase[k] - 0.5 * pi);
        excitation.push_back(e);
      }
      if (excitation.empty()) {
        result.metrics.top_tension_mean = result.metrics.top_tension_max = result.metrics.top_tension_min =
            result.static_top_tension;
        result.metrics.max_tension = lm.statics.tension.maxCoeff();
        result.metrics.min_tension = std::max(0.0, lm.statics.tension.minCoeff());
      } else {
        const double omega = 2.0 * pi / period;
        const auto h = solver.solve(omega, excitation);
        if (!h.converged)
          throw std::runtime_error("frequency domain: the drag linearisation did not converge");
        harmonic_metrics(lm, h, omega, payload, result.metrics);
      }
    }
  } catch (const std::exception& e) {
    result.status = cable::RunStatus::diverged;
    result.message = e.what();
  }
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

bool estimates_metric(std::string_view name) noexcept {
  static constexpr std::array<std::string_view, 15> estimated = {"static_top_tension",
                                                                 "dynamic_amplification",
                                                                 "top_tension_rayleigh_mpm",
                                                                 "top_tension_max",
                                                                 "top_tension_min",
                                                                 "top_tension_mean",
                                                                 "top_tension_std",
                                                                 "top_tension_tz",
                                                                 "max_tension",
                                                                 "min_tension",
                                                                 "payload_max_displacement",
                                                                 "payload_max_velocity",
                                                                 "payload_max_acceleration",
                                                                 "payload_heave_std",
                                                                 "payload_heave_max"};
  return std::find(estimated.begin(), estimated.end(), name) != estimated.end();
}

}  // namespace seacable::frequency

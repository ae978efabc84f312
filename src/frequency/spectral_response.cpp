// SPDX-License-Identifier: MIT
// Response spectra by one harmonic solve per frequency, the drag linearised to the RMS relative velocity.
#include "seacable/frequency/spectral_response.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "seacable/frequency/drag_linearisation.hpp"
#include "seacable/vessel/vessel_from_model.hpp"
#include "seacable/waves/random_sea.hpp"

namespace seacable::frequency {
namespace {

/// Trapezoidal weights of a grid.
std::vector<double> weights(const std::vector<double>& x) {
  std::vector<double> w(x.size(), 0.0);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double h = 0.5 * (x[k + 1] - x[k]);
    w[k] += h;
    w[k + 1] += h;
  }
  return w;
}

/// The share of the excitation's energy left out below and above the automatic grid.
constexpr double band_tail = 1e-4;
/// The share of the crane tip's displacement variance above the automatic grid's uniform part.
constexpr double displacement_tail = 1e-6;
/// The most points the automatic grid takes (its spacing rule on a very wide band).
constexpr int max_frequencies = 512;

/// Where along an ascending grid x the trapezoidal cumulative integral of f reaches `share` of its total.
double cumulative_quantile(const std::vector<double>& x, const std::vector<double>& f, double share) {
  std::vector<double> c(x.size(), 0.0);
  for (std::size_t k = 1; k < x.size(); ++k)
    c[k] = c[k - 1] + 0.5 * (f[k] + f[k - 1]) * (x[k] - x[k - 1]);
  const double target = share * c.back();
  for (std::size_t k = 1; k < x.size(); ++k)
    if (c[k] >= target && c[k] > c[k - 1])
      return x[k - 1] + (x[k] - x[k - 1]) * (target - c[k - 1]) / (c[k] - c[k - 1]);
  return x.back();
}

}  // namespace

ExcitationBand excitation_band(const waves::Spectrum& spectrum, const PointTransfer& transfer, double tail) {
  const auto closed = spectrum.band_in_closed_form(tail);
  const auto [lo, hi] = closed ? *closed : waves::energy_band(spectrum, tail);
  constexpr int n = 129;
  std::vector<double> x(n), displacement(n), acceleration(n);
  ExcitationBand out{lo, hi, lo};
  double largest = -1.0;
  for (int k = 0; k < n; ++k) {
    const auto u = static_cast<std::size_t>(k);
    x[u] = lo + (hi - lo) * k / (n - 1);
    const double density = spectrum.density(x[u]);
    if (density > largest) largest = density, out.peak = x[u];
    displacement[u] = transfer(x[u]).squaredNorm() * density;
    acceleration[u] = x[u] * x[u] * x[u] * x[u] * displacement[u];
  }
  // A spectrum's features are its peaks (or a table's nodes, where its largest value is): exact peaks.
  for (const double f : spectrum.features())
    if (f >= lo && f <= hi && spectrum.density(f) > largest) largest = spectrum.density(f), out.peak = f;
  const double low = cumulative_quantile(x, displacement, tail);
  const double high = cumulative_quantile(x, acceleration, 1.0 - tail);
  if (high > low) out.low = low, out.high = high;
  out.displacement_high =
      std::clamp(cumulative_quantile(x, displacement, 1.0 - displacement_tail), out.low, out.high);
  return out;
}

PointTransfer vessel_point_transfer(const model::Model& model, const std::filesystem::path& base_directory,
                                    double wave_heading) {
  const model::Vessel& v = *model.vessel;
  // The time domain's cache: parsing the CSV per run was a third of a study's frequency-domain run.
  const auto rao = vessel::vessel_rao_table(v, base_directory);
  const double heading = v.heading, c = std::cos(heading), s = std::sin(heading);
  const Eigen::Vector3d offset = v.point_offset;
  return [rao, heading, c, s, offset, wave_heading](double omega) {
    const vessel::Rao6 h = rao->at(omega, wave_heading - heading);
    const Eigen::Vector3cd xi(h[0], h[1], h[2]), theta(h[3], h[4], h[5]);
    // theta x r written out: Eigen's cross of complex vectors is not needed and its conventions vary.
    const Eigen::Vector3cd local = xi + Eigen::Vector3cd(theta[1] * offset[2] - theta[2] * offset[1],
                                                         theta[2] * offset[0] - theta[0] * offset[2],
                                                         theta[0] * offset[1] - theta[1] * offset[0]);
    return Eigen::Vector3cd(c * local[0] - s * local[1], s * local[0] + c * local[1], local[2]);
  };
}

ResponseStatistics response_statistics(const std::vector<double>& omega, const std::vector<double>& s,
                                       double mean, double duration) {
  return response_statistics(omega, weights(omega), s, mean, duration);
}

ResponseStatistics response_statistics(const std::vector<double>& omega, const std::vector<double>& w,
                                       const std::vector<double>& s, double mean, double duration) {
  double m0 = 0.0, m2 = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    m0 += w[k] * s[k];
    m2 += w[k] * omega[k] * omega[k] * s[k];
  }
  ResponseStatistics r;
  r.mean = mean;
  r.sigma = std::sqrt(m0);
  r.tz = m2 > 0.0 ? 2.0 * std::numbers::pi * std::sqrt(m0 / m2) : 0.0;
  // Rayleigh peaks: the most probable largest of N = duration / Tz is sigma sqrt(2 ln N) above the mean.
  const double n = r.tz > 0.0 ? duration / r.tz : 1.0;
  r.mpm = mean + r.sigma * std::sqrt(2.0 * std::log(std::max(n, 1.0)));
  return r;
}

SpectralResponse spectral_response(HarmonicSolver& solver, int point, const waves::Spectrum& spectrum,
                                   const PointTransfer& transfer, const SpectralOptions& options) {
  const LinearModel& lm = solver.model();
  SpectralResponse out;
  out.omega = options.omega;
  if (out.omega.empty()) {
    const ExcitationBand band = excitation_band(spectrum, transfer, band_tail);
    // The spacing must resolve the response where the excitation reaches far above the peak (a vessel
    // that still moves at short waves, or an RAO table that ends): bench_frequency --grid-study.
    const double spacing = options.spacing * band.peak;
    // Uniform up to where the crane tip's displacement has left 1e-6 of its variance; beyond, only the
    // tail of its acceleration, on which the response is smooth and small: there the spacing grows in
    // proportion to the frequency (studies/lift_in_waves.toml in head and beam seas: 66-87 frequencies
    // instead of 99-175, sigma within 0.14 % of the uniform grid's in 15 sea states, bench_frequency
    // --grid-study).
    const double split = band.displacement_high;
    const int n =
        std::clamp(static_cast<int>(std::ceil((split - band.low) / spacing)) + 1,
                   std::max(options.frequencies, 8), std::max(options.frequencies, max_frequencies));
    for (int k = 0; k < n; ++k)
      out.omega.push_back(band.low + (split - band.low) * k / (n - 1));
    if (band.high > split) {
      const double ratio = 1.0 + options.tail_spacing;
      const int m = static_cast<int>(std::ceil(std::log(band.high / split) / std::log(ratio)));
      for (int k = 1; k <= m; ++k)
        out.omega.push_back(split * std::pow(band.high / split, static_cast<double>(k) / m));
    }
  }
  const std::size_t nw = out.omega.size();
  const auto w = options.weights.size() == nw ? options.weights : weights(out.omega);
  out.wave_spectrum.resize(nw);
  std::vector<PointExcitation> excitation(nw);
  std::vector<std::vector<PointExcitation>> excite(nw);  // each alone, as solve_linear takes them
  for (std::size_t k = 0; k < nw; ++k) {
    out.wave_spectrum[k] = spectrum.density(out.omega[k]);
    excitation[k] = {point, transfer(out.omega[k])};
    excite[k] = {excitation[k]};
  }
  // The payload: the heaviest free body that is a model point.
  double heaviest = 0.0;
  for (const int i : lm.discretisation.free_nodes) {
    const auto& node = lm.discretisation.nodes[static_cast<std::size_t>(i)];
    if (node.point >= 0 && node.body_mass > heaviest) heaviest = node.body_mass, out.payload_node = i;
  }

  // First guess of each drag term's RMS relative velocity: the excited point's RMS velocity along the
  // term's direction (the line moving with its top).
  Eigen::Matrix3d point_velocity = Eigen::Matrix3d::Zero();  // covariance
  for (std::size_t k = 0; k < nw; ++k) {
    const Eigen::Vector3cd& x = excitation[k].amplitude;
    point_velocity += (w[k] * out.omega[k] * out.omega[k] * out.wave_spectrum[k]) * (x * x.adjoint()).real();
  }
  std::vector<double> c(lm.drag.size());
  for (std::size_t j = 0; j < c.size(); ++j) {
    const Eigen::Vector3d& e = lm.drag[j].direction;
    c[j] = lm.drag[j].coefficient *
           stochastic_drag_damping(lm.drag[j].current, std::sqrt(std::max(0.0, e.dot(point_velocity * e))));
  }

  // The first passes only set the drag's damping for the next, from the relative velocities' variance, and
  // coarser grids do for that: the first pass takes every fourth frequency, the second every other, the
  // rest the whole grid, on which alone convergence is tested. On studies/lift_in_waves.toml the first
  // guess is 33 % off, the damping after the quarter grid 0.19 % (of the largest term; 0.18 % after a
  // pass on the whole grid), after the half grid 0.05 %, within the tolerance of 0.1 %: 10 + 21 + 40
  // solves instead of 3 x 40, and sigma within 1e-5 of it.
  std::vector<std::vector<std::size_t>> grids(3);  // every 4th, every 2nd, all; each ends at the last
  std::vector<std::vector<double>> grid_weights(3);
  for (std::size_t level = 0; level < 3; ++level) {
    const std::size_t stride = std::size_t{4} >> level;
    std::vector<double> x;
    for (std::size_t k = 0; k < nw; k += stride)
      grids[level].push_back(k);
    if (grids[level].back() != nw - 1) grids[level].push_back(nw - 1);
    for (const std::size_t k : grids[level])
      x.push_back(out.omega[k]);
    grid_weights[level] = level == 2 ? w : weights(x);
  }

  // A pair's responses: each is taken into the sums below as it is solved, so that the buffers of two serve
  // every frequency and pass (42 responses kept for a pass had cost 2 allocations each per evaluation).
  std::array<HarmonicResponse, 2> h;
  std::vector<Eigen::Index> drag_node(lm.drag.size());  // each drag term's node in the discretisation
  // Each term's axis where it acts along one (+-1 there, 0 elsewhere: |e . u|^2 = |u_axis|^2 exactly, in
  // a third of the operations), else -1.
  std::vector<int> drag_axis(lm.drag.size(), -1);
  for (std::size_t j = 0; j < drag_node.size(); ++j) {
    drag_node[j] = lm.discretisation.free_nodes[static_cast<std::size_t>(lm.drag[j].free)];
    const Eigen::Vector3d& e = lm.drag[j].direction;
    for (int k = 0; k < 3; ++k)
      if (std::abs(e[k]) == 1.0 && e[(k + 1) % 3] == 0.0 && e[(k + 2) % 3] == 0.0) drag_axis[j] = k;
  }
  std::vector<double> drag_variance;
  // The statistics of the response, summed on each pass over the whole grid; the last one's are kept.
  out.top_tension_spectrum.resize(nw);
  if (out.payload_node >= 0) out.payload_heave_spectrum.resize(nw);
  const auto segments = static_cast<Eigen::Index>(lm.discretisation.segments.size());
  Eigen::VectorXd variance = Eigen::VectorXd::Zero(segments);
  Eigen::Vector3d payload_variance = Eigen::Vector3d::Zero(), velocity_variance = Eigen::Vector3d::Zero(),
                  acceleration_variance = Eigen::Vector3d::Zero();
  out.converged = lm.drag.empty();
  // Each term's damping and target on the last pass, for the secant step below (read only after a pass
  // has set them; copies of c for their size: GCC 12's -Wfree-nonheap-object misfired on (n, 0.0) here).
  std::vector<double> previous_c = c, previous_t = c;
  bool previous_whole = false;
  for (int it = 0; it <= options.iteration.max_iterations; ++it) {
    const std::size_t level =
        lm.drag.empty() || nw < 16 ? 2 : std::min<std::size_t>(2, static_cast<std::size_t>(it));
    const std::vector<std::size_t>& grid = grids[level];
    const std::vector<double>& grid_w = grid_weights[level];
    const bool whole = level == 2;
    // Each term's variance of the relative velocity (still water apart from the current), summed over the
    // grid in its order.
    drag_variance.assign(c.size(), 0.0);
    if (whole) {
      variance.setZero();
      payload_variance.setZero();
      velocity_variance.setZero();
      acceleration_variance.setZero();
    }
    const auto take = [&](std::size_t g, const HarmonicResponse& r) {
      const std::size_t k = grid[g];
      const double weight = grid_w[g] * out.wave_spectrum[k] * (out.omega[k] * out.omega[k]);
      for (std::size_t j = 0; j < c.size(); ++j) {
        if (drag_axis[j] >= 0) {
          drag_variance[j] += weight * std::norm(r.node_motion(drag_axis[j], drag_node[j]));
          continue;
        }
        // |omega e . u|^2 with e real: the projections of the real and imaginary parts.
        const auto u = r.node_motion.col(drag_node[j]);
        const Eigen::Vector3d& e = lm.drag[j].direction;
        const double re = e.dot(u.real()), im = e.dot(u.imag());
        drag_variance[j] += weight * (re * re + im * im);
      }
      if (!whole) return;
      out.top_tension_spectrum[k] = std::norm(r.top_tension) * out.wave_spectrum[k];
      variance += w[k] * out.wave_spectrum[k] * r.tension.cwiseAbs2();
      if (out.payload_node >= 0) {
        const Eigen::Vector3cd u = r.node_motion.col(out.payload_node);
        out.payload_heave_spectrum[k] = std::norm(u[2]) * out.wave_spectrum[k];
        payload_variance += w[k] * out.wave_spectrum[k] * u.cwiseAbs2();
        const double w2 = out.omega[k] * out.omega[k];
        velocity_variance += w[k] * out.wave_spectrum[k] * w2 * u.cwiseAbs2();
        acceleration_variance += w[k] * out.wave_spectrum[k] * w2 * w2 * u.cwiseAbs2();
      }
    };
    // The coarse grids' passes only set the damping of the next from the node motion: no tensions. Every
    // frequency is solved again on the whole grid. In pairs: on a plumb line a pair costs about one solve
    // (HarmonicSolver::solve_linear_pair).
    std::size_t pair = 0;
    for (; pair + 1 < grid.size(); pair += 2) {
      const std::size_t k0 = grid[pair], k1 = grid[pair + 1];
      solver.solve_linear_pair({out.omega[k0], out.omega[k1]}, {&excite[k0], &excite[k1]}, c, {&h[0], &h[1]},
                               whole);
      take(pair, h[0]);
      take(pair + 1, h[1]);
    }
    if (pair < grid.size()) {
      solver.solve_linear(out.omega[grid[pair]], excite[grid[pair]], c, h[0], whole);
      take(pair, h[0]);
    }
    out.solves += static_cast<int>(grid.size());
    out.iterations = it;
    if (lm.drag.empty()) break;
    double change = 0.0, scale = 0.0;
    // A term whose damping swings about its fixed point from pass to pass (in beam seas the largest do,
    // each swing -0.5 to -0.75 times the last: 5 to 9 passes on the whole grid) takes the step that would
    // land on it were it alone, 1 / (1 - s) of the way to its target, s the secant of its target over its
    // damping from the last two passes on the whole grid (the same grid: the coarse grids' fixed points
    // differ from it by their quadrature). Only shortened, to no less than a quarter: where s > 0 (a
    // term converging from one side) the step stays whole, as without it. bench_frequency --sea-states.
    const bool secant = whole && previous_whole;
    for (std::size_t j = 0; j < c.size(); ++j) {
      const DragTerm& term = lm.drag[j];
      const double target =
          term.coefficient * stochastic_drag_damping(term.current, std::sqrt(drag_variance[j]));
      double step = options.iteration.relaxation;
      if (secant) {
        const double dc = c[j] - previous_c[j], dt = target - previous_t[j];
        if (dc != 0.0) {
          const double slope = dt / dc;
          if (slope < 0.0) step *= std::max(0.25, 1.0 / (1.0 - slope));
        }
      }
      previous_c[j] = c[j];
      previous_t[j] = target;
      change = std::max(change, std::abs(target - c[j]));
      scale = std::max(scale, target);
      c[j] += step * (target - c[j]);
    }
    previous_whole = whole;
    if (whole && change <= options.iteration.tolerance * std::max(scale, 1e-300)) {
      out.converged = true;
      break;
    }
  }

  out.payload_sigma = payload_variance.cwiseSqrt();
  out.payload_velocity_sigma = velocity_variance.cwiseSqrt();
  out.payload_acceleration_sigma = acceleration_variance.cwiseSqrt();
  // The static top tension as the time domain measures it: the load cell of end B of the first line.
  const double static_top = static_end_tension(lm, 0, true);
  out.top_tension = response_statistics(out.omega, w, out.top_tension_spectrum, static_top, options.duration);
  out.tension_mean = lm.statics.tension;
  out.tension_sigma = variance.cwiseSqrt();
  for (Eigen::Index s = 0; s < segments; ++s)
    if (out.tension_sigma[s] > 0.0)
      out.slack_probability =
          std::max(out.slack_probability,
                   0.5 * std::erfc(out.tension_mean[s] / (out.tension_sigma[s] * std::numbers::sqrt2)));
  return out;
}

}  // namespace seacable::frequency

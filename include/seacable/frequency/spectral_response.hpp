// SPDX-License-Identifier: MIT
// Response of the linearised line to an irregular sea through a vessel's RAOs: the response spectra of the
// top tension, the tension along the line and the payload motion, with the drag linearised stochastically
// (Borgman) to the RMS relative velocity; sigma, Tz, the Rayleigh MPM over a duration, P(slack).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <vector>

#include "seacable/frequency/harmonic_response.hpp"
#include "seacable/model/model.hpp"
#include "seacable/waves/spectrum.hpp"

namespace seacable::frequency {

/// The complex motion of the excited point per metre of wave amplitude at omega [m/m].
using PointTransfer = std::function<Eigen::Vector3cd(double omega)>;

/// The transfer of the model's vessel point (model.vessel with an RAO file) for waves travelling towards
/// `wave_heading` [rad], linear in the rotations: Rz(ship heading) (xi + theta x r). Relative file names
/// from `base_directory`. Throws std::runtime_error for an unreadable RAO file.
[[nodiscard]] PointTransfer vessel_point_transfer(const model::Model& model,
                                                  const std::filesystem::path& base_directory,
                                                  double wave_heading);

struct SpectralOptions {
  std::vector<double> omega{};  ///< rad/s ascending; empty: `frequencies` points over the excitation band
  /// rad/s: quadrature weights of `omega` (its size); empty: the trapezoidal rule on `omega`
  std::vector<double> weights{};
  /// -: the fewest points of the automatic grid's uniform part, over the band of the excited point's motion
  /// (excitation_band, 1e-4 in each tail) up to where its displacement leaves 1e-6 of its variance above,
  /// and more where `spacing` asks (up to 512); beyond, `tail_spacing`'s geometric grid. The trapezoid's
  /// error wanders with the kinks of a linearly interpolated RAO table, so the spacing should stay under the
  /// table's (0.05 rad/s for studies/data/generic_ocv_rao.csv).
  int frequencies = 40;
  /// -: the largest spacing of the automatic grid over the wave spectrum's peak frequency. With 40 points
  /// at least, sigma of the lift's top tension in 15 sea states (Tp 6-14 s, 0-90 degrees) is within 0.2 % of
  /// a converged grid but at Tp 6 s in head seas (-1.7 %, where the crane tip's RAO falls tenfold across
  /// the spectral peak), against up to 5.4 % off with the 64 points over the wave band of before; 0.03
  /// holds all 15 within 0.14 % (bench_frequency --grid-study, measured with the grid uniform to the top).
  double spacing = 0.045;
  /// -: beyond ExcitationBand::displacement_high (the excitation's acceleration tail), the automatic grid's
  /// spacing over the frequency: 0.02 to 0.05 give sigma to 4 digits in the grid study's 15 sea states.
  double tail_spacing = 0.05;
  double duration = 3 * 3600.0;  ///< s: for the MPM, the most probable largest of the Rayleigh peaks
  /// The stochastic fixed point converges without relaxation where the RMS velocity falls smoothly as the
  /// damping grows (the shipped lift); where a term's damping swings about it instead (beam seas),
  /// spectral_response shortens that term's step by the secant of its last two passes. 1e-3 of the
  /// damping changes sigma by less than 1e-4.
  DragIteration iteration{.tolerance = 1e-3, .max_iterations = 200, .relaxation = 1.0};
};

/// The band of the excited point's motion [rad/s]: from where its displacement spectrum |X|^2 S leaves
/// `tail` of its variance below, to where its acceleration spectrum w^4 |X|^2 S leaves `tail` above (a
/// line's tension follows its top's acceleration at high frequency, its displacement at low), found on 129
/// points over the wave spectrum's own band (Spectrum::band_in_closed_form, else waves::energy_band). A
/// vessel filters the short waves out: on studies/lift_in_waves.toml the wave band is 0.42-7.4 rad/s, the
/// crane tip's 0.42-1.68, where the response is (its spectrum is below 1e-7 of its peak above 2.2 rad/s).
/// Without motion: the wave band.
struct ExcitationBand {
  double low = 0.0, high = 0.0;  ///< rad/s
  double peak = 0.0;  ///< rad/s: where the wave spectrum is largest, of the 129 points and its features
  /// rad/s: where the displacement spectrum leaves 1e-6 of its variance above (within low-high): beyond
  /// it the band holds only the acceleration's tail
  double displacement_high = 0.0;
};
[[nodiscard]] ExcitationBand excitation_band(const waves::Spectrum& spectrum, const PointTransfer& transfer,
                                             double tail);

/// Statistics of one Gaussian response about its static value.
struct ResponseStatistics {
  double mean = 0.0;   ///< the static value
  double sigma = 0.0;  ///< sqrt(m0)
  double tz = 0.0;     ///< s: 2 pi sqrt(m0 / m2)
  double mpm = 0.0;    ///< mean + sigma sqrt(2 ln(duration / tz)): the most probable maximum
};

struct SpectralResponse {
  std::vector<double> omega;                    ///< rad/s
  std::vector<double> wave_spectrum;            ///< m^2 s/rad
  std::vector<double> top_tension_spectrum;     ///< N^2 s/rad
  ResponseStatistics top_tension;               ///< N
  Eigen::VectorXd tension_mean, tension_sigma;  ///< N: per segment
  /// -: the largest over segments of P(T < 0) = Phi(-mean / sigma) at any instant (Gaussian tension)
  double slack_probability = 0.0;
  int payload_node = -1;                       ///< node of the payload (the heaviest free body), or -1
  std::vector<double> payload_heave_spectrum;  ///< m^2 s/rad
  Eigen::Vector3d payload_sigma = Eigen::Vector3d::Zero();               ///< m: per global axis
  Eigen::Vector3d payload_velocity_sigma = Eigen::Vector3d::Zero();      ///< m/s: per global axis
  Eigen::Vector3d payload_acceleration_sigma = Eigen::Vector3d::Zero();  ///< m/s^2: per global axis
  int iterations = 0;
  int solves = 0;  ///< complex solves over all drag passes (the first passes take coarser grids)
  bool converged = true;
};

/// The response to the sea of spectrum `spectrum` moving model point `point` by `transfer`.
[[nodiscard]] SpectralResponse spectral_response(HarmonicSolver& solver, int point,
                                                 const waves::Spectrum& spectrum,
                                                 const PointTransfer& transfer,
                                                 const SpectralOptions& options = {});

/// Statistics of a response spectrum s on the grid omega (trapezoidal moments).
[[nodiscard]] ResponseStatistics response_statistics(const std::vector<double>& omega,
                                                     const std::vector<double>& s, double mean,
                                                     double duration);
/// The same with quadrature weights w [rad/s] of the grid.
[[nodiscard]] ResponseStatistics response_statistics(const std::vector<double>& omega,
                                                     const std::vector<double>& w,
                                                     const std::vector<double>& s, double mean,
                                                     double duration);

}  // namespace seacable::frequency

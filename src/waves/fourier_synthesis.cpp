// SPDX-License-Identifier: MIT
// FFTW c2r synthesis of harmonic sums; FFTW stays private to this file.
#include "seacable/waves/fourier_synthesis.hpp"

#include <fftw3.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace seacable::waves {

std::uint64_t five_smooth_at_least(std::uint64_t n) {
  std::uint64_t best = std::numeric_limits<std::uint64_t>::max();
  for (std::uint64_t p2 = 1; p2 < best; p2 *= 2)
    for (std::uint64_t p3 = p2; p3 < best; p3 *= 3)
      for (std::uint64_t p5 = p3; p5 < best; p5 *= 5)
        if (p5 >= n) {
          best = p5;
          break;
        }
  return best;
}

namespace {
/// FFTW's planner (plan creation and destruction) is the one part of FFTW that is not thread-safe.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

/// One plan per transform size for the whole process, made once under the planner's mutex and then run
/// by any thread on its own arrays (fftw_execute_dft_c2r is thread-safe, and arrays from fftw_malloc have
/// the alignment the plan was made for). Planning again for every run serialised a study's threads on the
/// mutex. Plans live until exit: a study has a handful of sizes.
fftw_plan shared_plan(std::size_t n, fftw_complex* spectrum, double* samples) {
  struct Plans {
    std::unordered_map<std::size_t, fftw_plan> by_size;
    ~Plans() {
      for (auto& [size, plan] : by_size)
        fftw_destroy_plan(plan);
    }
  };
  static Plans plans;
  const std::lock_guard lock(planner_mutex());
  auto it = plans.by_size.find(n);
  if (it == plans.by_size.end())
    it = plans.by_size.emplace(n, fftw_plan_dft_c2r_1d(static_cast<int>(n), spectrum, samples, FFTW_ESTIMATE))
             .first;
  return it->second;
}
}  // namespace

struct FourierSynthesiser::Plan {
  fftw_complex* spectrum = nullptr;  // n/2 + 1 coefficients, fftw_malloc'd so that alignment never varies
  double* samples = nullptr;         // n samples
  fftw_plan plan = nullptr;
};

FourierSynthesiser::FourierSynthesiser(double repeat_period, double dt)
    : repeat_period_(repeat_period), dt_(dt), plan_(std::make_unique<Plan>()) {
  if (!(repeat_period > 0.0) || !(dt > 0.0))
    throw std::invalid_argument("Fourier synthesis: period and dt > 0");
  const double ratio = repeat_period / dt;
  n_ = static_cast<std::size_t>(std::llround(ratio));
  if (n_ < 2 || std::abs(ratio - static_cast<double>(n_)) > 1e-9 * ratio)
    throw std::invalid_argument("Fourier synthesis: the repeat period (" + std::to_string(repeat_period) +
                                " s) must be a whole number of time steps (" + std::to_string(dt) + " s)");
  plan_->spectrum = fftw_alloc_complex(n_ / 2 + 1);
  plan_->samples = fftw_alloc_real(n_);
  if (!plan_->spectrum || !plan_->samples) throw std::bad_alloc();
  plan_->plan = shared_plan(n_, plan_->spectrum, plan_->samples);
}

FourierSynthesiser::~FourierSynthesiser() {
  fftw_free(plan_->spectrum);
  fftw_free(plan_->samples);
}

void FourierSynthesiser::synthesise(std::span<const double> omega, std::span<const std::complex<double>> c,
                                    std::span<double> out) {
  if (omega.size() != c.size())
    throw std::invalid_argument("Fourier synthesis: one coefficient per frequency");
  if (out.size() > n_ + 1)
    throw std::invalid_argument("Fourier synthesis: more samples than one repeat period");
  const std::size_t half = n_ / 2 + 1;
  for (std::size_t m = 0; m < half; ++m)
    plan_->spectrum[m][0] = plan_->spectrum[m][1] = 0.0;
  const double d_omega = 2.0 * std::numbers::pi / repeat_period_;
  for (std::size_t j = 0; j < omega.size(); ++j) {
    const double index = omega[j] / d_omega;
    const auto m = static_cast<std::size_t>(std::llround(index));
    if (std::abs(index - static_cast<double>(m)) > 1e-6 || m == 0 || 2 * m >= n_)
      throw std::invalid_argument("Fourier synthesis: frequency " + std::to_string(omega[j]) +
                                  " rad/s is off the grid or not below the Nyquist frequency");
    // c2r computes sum_m Y_m e^{2 pi i m n / N} over the full Hermitian spectrum, so Y_m = c / 2.
    plan_->spectrum[m][0] += 0.5 * c[j].real();
    plan_->spectrum[m][1] += 0.5 * c[j].imag();
  }
  fftw_execute_dft_c2r(plan_->plan, plan_->spectrum, plan_->samples);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = plan_->samples[i % n_];
}

std::vector<double> elevation_series(const WaveComponents& sea, double x, double y, double dt,
                                     std::size_t count) {
  FourierSynthesiser synthesiser(sea.repeat_period, dt);
  std::vector<double> omega;
  std::vector<std::complex<double>> c;
  for (const auto& w : sea.components) {
    omega.push_back(w.omega);
    const double phase = w.phase - w.k * (x * std::cos(w.heading) + y * std::sin(w.heading));
    c.push_back(std::polar(w.amplitude, phase));
  }
  std::vector<double> out(count);
  synthesiser.synthesise(omega, c, out);
  return out;
}

}  // namespace seacable::waves

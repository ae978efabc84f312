// SPDX-License-Identifier: MIT
// Gumbel extremes of a case with percentile-bootstrap intervals drawn from a counter-based Philox stream.
#include <Random123/philox.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "seacable/study/statistics.hpp"

namespace seacable::study {

namespace {

// Second key word of the bootstrap stream ("bootstrp" in ASCII): the same seed given to the waves (whose key
// is (study seed, design)) or to any later use gives unrelated numbers.
constexpr std::uint64_t bootstrap_stream_tag = 0x626f6f7473747270ULL;

// Sample indices [4 block, 4 block + 4) of resample r: Philox4x64-10 on counter (r, block), each output's
// top 53 bits as a uniform in [0, 1) scaled to [0, n). The bias of the scaling is below n / 2^53.
std::array<std::size_t, 4> resample_indices(std::uint64_t seed, std::uint64_t r, std::uint64_t block,
                                            std::size_t n) {
  using Philox = r123::Philox4x64;
  const Philox::key_type key = {{seed, bootstrap_stream_tag}};
  const Philox::ctr_type ctr = {{r, block, 0, 0}};
  const Philox::ctr_type out = Philox()(ctr, key);
  std::array<std::size_t, 4> idx{};
  for (int i = 0; i < 4; ++i) {
    const double u = static_cast<double>(out[i] >> 11) * 0x1.0p-53;
    idx[i] = std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
  }
  return idx;
}

}  // namespace

GumbelExtremes gumbel_extremes(std::span<const double> maxima, std::uint64_t seed, int resamples,
                               double confidence) {
  GumbelExtremes e;
  e.fit = fit_gumbel(maxima);
  if (!e.fit.converged) return e;
  e.mpm = e.fit.location;
  e.p90 = gumbel_quantile(e.fit, 0.9);
  if (resamples < 2 || !(confidence > 0.0 && confidence < 1.0)) return e;

  // Resample only the finite values, as the fit itself does: a NaN in the sample is not a realisation.
  std::vector<double> x;
  x.reserve(maxima.size());
  for (double v : maxima)
    if (std::isfinite(v)) x.push_back(v);
  const std::size_t n = x.size();

  std::vector<double> sample(n), mpm, p90;
  mpm.reserve(static_cast<std::size_t>(resamples));
  p90.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t j = 0; j < n; j += 4) {
      const auto idx = resample_indices(seed, static_cast<std::uint64_t>(r), j / 4, n);
      for (std::size_t k = 0; k < 4 && j + k < n; ++k)
        sample[j + k] = x[idx[k]];
    }
    // A resample that repeats one value has no spread and no fit: it is left out, and counted.
    const GumbelFit f = fit_gumbel(sample);
    if (!f.converged) continue;
    mpm.push_back(f.location);
    p90.push_back(gumbel_quantile(f, 0.9));
  }
  e.resamples_used = static_cast<int>(mpm.size());
  if (mpm.size() < 2) return e;

  std::sort(mpm.begin(), mpm.end());
  std::sort(p90.begin(), p90.end());
  const double tail = 0.5 * (1.0 - confidence);
  e.mpm_ci = {sorted_quantile(mpm, tail), sorted_quantile(mpm, 1.0 - tail)};
  e.p90_ci = {sorted_quantile(p90, tail), sorted_quantile(p90, 1.0 - tail)};
  return e;
}

}  // namespace seacable::study

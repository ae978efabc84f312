// SPDX-License-Identifier: MIT
// Building spectra, realisations and water kinematics from the input values.
#include "seacable/waves/sea_from_model.hpp"

#include <limits>
#include <stdexcept>

#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/sampled_kinematics.hpp"
#include "seacable/waves/sea_kinematics.hpp"
#include "seacable/waves/tabulated_spectrum.hpp"
#include "seacable/waves/torsethaugen.hpp"

namespace seacable::waves {
namespace {

std::pair<double, PeriodKind> period_of(const model::WaveSpectrum& s) {
  if (s.tp) return {*s.tp, PeriodKind::tp};
  if (s.tz) return {*s.tz, PeriodKind::tz};
  if (s.t1) return {*s.t1, PeriodKind::t1};
  throw std::invalid_argument("sea spectrum: one of tp, tz and t1 is needed");
}

SpreadingKind spreading_kind(model::SpreadingKind k) {
  switch (k) {
    case model::SpreadingKind::cos_2s:
      return SpreadingKind::cos_2s;
    case model::SpreadingKind::cos_n:
      return SpreadingKind::cos_n;
    case model::SpreadingKind::none:
      break;
  }
  return SpreadingKind::none;
}

double depth_of(const model::Sea& sea, const model::Environment& environment) {
  return sea.infinite_depth ? std::numeric_limits<double>::infinity() : environment.water_depth;
}

}  // namespace

std::shared_ptr<const Spectrum> make_spectrum(const model::WaveSpectrum& s, double gravity) {
  switch (s.kind) {
    case model::SpectrumKind::table:
      return std::make_shared<TabulatedSpectrum>(s.table);
    case model::SpectrumKind::torsethaugen:
      if (!s.tp) throw std::invalid_argument("Torsethaugen spectrum: tp is needed");
      return std::make_shared<Torsethaugen>(s.hs, *s.tp, gravity);
    case model::SpectrumKind::pierson_moskowitz: {
      const auto [period, kind] = period_of(s);
      return std::make_shared<Jonswap>(pierson_moskowitz(s.hs, period, kind));
    }
    case model::SpectrumKind::jonswap: {
      const auto [period, kind] = period_of(s);
      return std::make_shared<Jonswap>(Jonswap::from_mean_period(s.hs, period, kind, s.gamma));
    }
  }
  throw std::invalid_argument("sea spectrum: unknown kind");
}

RealisationKey realisation_key(const model::WaveRealisation& settings, std::uint64_t sea_state,
                               std::uint64_t realisation, std::uint64_t design) {
  return {static_cast<std::uint64_t>(settings.seed), sea_state, realisation,
          settings.decorrelate_designs ? design + 1 : 0};
}

WaveComponents realise_sea(const model::Sea& sea, const model::Environment& environment, double duration,
                           const RealisationKey& key) {
  const double depth = depth_of(sea, environment);
  if (sea.regular_wave) {
    const auto& w = *sea.regular_wave;
    return regular_wave(w.height, w.period, w.heading, w.phase, depth, environment.gravity);
  }
  if (!sea.spectrum) return {{}, duration, depth, environment.gravity};
  const auto& s = *sea.spectrum;
  Discretisation d;
  d.components = static_cast<std::size_t>(sea.realisation.components);
  d.duration = duration;
  d.omega_min = sea.realisation.omega_min;
  d.omega_max = sea.realisation.omega_max;
  d.rayleigh_amplitudes = sea.realisation.rayleigh_amplitudes;
  const RandomSea random(make_spectrum(s, environment.gravity),
                         Spreading(spreading_kind(s.spreading), s.spreading_exponent), s.heading, d, depth,
                         environment.gravity);
  return random.realise(key);
}

std::shared_ptr<const WaterKinematics> make_water(const model::Sea& sea,
                                                  const model::Environment& environment,
                                                  const WaveComponents& waves) {
  const auto stretching =
      sea.stretching == model::WaveStretching::wheeler ? Stretching::wheeler : Stretching::vertical;
  std::shared_ptr<const SamplingPlan> sampling;
  static_assert(SamplingPlan::min_tolerance == model::Sea::min_kinematics_tolerance);
  if (sea.kinematics_tolerance > 0.0 && !waves.components.empty())
    sampling = std::make_shared<const SamplingPlan>(waves, sea.kinematics_tolerance);
  return std::make_shared<WavesAndCurrent>(std::make_shared<AiryWaves>(waves, stretching),
                                           CurrentField(environment.current, environment.water_depth),
                                           std::move(sampling));
}

}  // namespace seacable::waves

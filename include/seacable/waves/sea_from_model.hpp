// SPDX-License-Identifier: MIT
// From the input values (model::Sea, model::Environment) to the waves of one run.
#pragma once

#include <memory>

#include "seacable/model/environment.hpp"
#include "seacable/model/sea.hpp"
#include "seacable/waves/random_sea.hpp"
#include "seacable/waves/water_kinematics.hpp"

namespace seacable::waves {

/// The spectrum of a sea state: JONSWAP from tp, or from tz / t1 by the DNV fits (automatic gamma when none
/// is given); Pierson-Moskowitz with its exact period ratios; Torsethaugen from tp; or the table.
[[nodiscard]] std::shared_ptr<const Spectrum> make_spectrum(const model::WaveSpectrum& spectrum,
                                                            double gravity);

/// The key of a run's sea: (seed, sea_state, realisation) and, when the user decorrelates designs,
/// design + 1 (else 0, so that every design meets the same seas).
[[nodiscard]] RealisationKey realisation_key(const model::WaveRealisation& settings, std::uint64_t sea_state,
                                             std::uint64_t realisation, std::uint64_t design);

/// The wave components of a run of `duration` [s] (no repetition within it): the irregular sea realised
/// for `key`, the regular wave, or none (still water). Depth from the environment, or infinite.
[[nodiscard]] WaveComponents realise_sea(const model::Sea& sea, const model::Environment& environment,
                                         double duration, const RealisationKey& key);

/// The water the cable sees: these waves (stretched as the input says) plus the environment's current.
[[nodiscard]] std::shared_ptr<const WaterKinematics> make_water(const model::Sea& sea,
                                                                const model::Environment& environment,
                                                                const WaveComponents& waves);

}  // namespace seacable::waves

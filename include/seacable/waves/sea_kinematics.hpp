// SPDX-License-Identifier: MIT
// The water the cable sees: wave kinematics plus the steady current, the current stretched to the surface.
#pragma once

#include <memory>

#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/current.hpp"

namespace seacable::waves {

/// Waves plus current. Under a crest or trough the current profile is stretched like the waves
/// (evaluated at the same z'), so that the surface speed is found at the moving surface and the seabed
/// speed at the seabed; above the surface there is no water and no motion.
class SamplingPlan;

class WavesAndCurrent final : public WaterKinematics {
 public:
  /// With a `sampling` plan, moving points sample the kinematics in time and interpolate between samples
  /// (SampledPointKinematics); without, every call is evaluated.
  WavesAndCurrent(std::shared_ptr<const AiryWaves> waves, CurrentField current,
                  std::shared_ptr<const SamplingPlan> sampling = nullptr);
  [[nodiscard]] WaterMotion at(const Eigen::Vector3d& position, double t) const override;
  [[nodiscard]] double elevation(double x, double y, double t) const override;
  /// The waves by an AiryPointTracker, the current added at each point's stretched depth; sampled in time
  /// when a sampling plan was given.
  [[nodiscard]] std::unique_ptr<MovingPointKinematics> track(std::size_t points) const override;

 private:
  std::shared_ptr<const AiryWaves> waves_;
  CurrentField current_;
  std::shared_ptr<const SamplingPlan> sampling_;
};

}  // namespace seacable::waves

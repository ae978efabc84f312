// SPDX-License-Identifier: MIT
// Waves and current summed, with one elevation evaluation per point.
#include "seacable/waves/sea_kinematics.hpp"

#include <algorithm>

#include "seacable/waves/airy_tracker.hpp"
#include "seacable/waves/sampled_kinematics.hpp"

namespace seacable::waves {
namespace {

class TrackedWavesAndCurrent final : public SurfacePointKinematics {
 public:
  TrackedWavesAndCurrent(const AiryWaves& waves, const CurrentField& current, std::size_t points)
      : waves_(waves, points), current_(current) {}
  SurfaceSample with_elevation(std::size_t slot, const Eigen::Vector3d& p, double t, std::size_t components,
                               double anchor_radius) override {
    auto [m, eta] = waves_.with_elevation(slot, p, t, components, anchor_radius);
    if (p.z() > eta) return {WaterMotion{}, eta};
    const Eigen::Vector3d stretched(p.x(), p.y(), std::min(waves_.waves().stretched_z(p.z(), eta), 0.0));
    const Eigen::Vector3d current = current_.at(stretched, t).velocity;
    m.velocity += current;
    return {m, eta, current};
  }
  void reset(std::size_t points) override { waves_.reset(points); }

 private:
  AiryPointTracker waves_;
  const CurrentField& current_;
};

}  // namespace

WavesAndCurrent::WavesAndCurrent(std::shared_ptr<const AiryWaves> waves, CurrentField current,
                                 std::shared_ptr<const SamplingPlan> sampling)
    : waves_(std::move(waves)), current_(std::move(current)), sampling_(std::move(sampling)) {}

double WavesAndCurrent::elevation(double x, double y, double t) const {
  return waves_->elevation(x, y, t);
}

WaterMotion WavesAndCurrent::at(const Eigen::Vector3d& p, double t) const {
  auto [m, eta] = waves_->with_elevation(p, t);
  if (p.z() > eta) return {};
  const Eigen::Vector3d stretched(p.x(), p.y(), std::min(waves_->stretched_z(p.z(), eta), 0.0));
  m.velocity += current_.at(stretched, t).velocity;
  return m;
}

std::unique_ptr<MovingPointKinematics> WavesAndCurrent::track(std::size_t points) const {
  auto exact = std::make_unique<TrackedWavesAndCurrent>(*waves_, current_, points);
  if (sampling_ == nullptr) return exact;
  return std::make_unique<SampledPointKinematics>(std::move(exact), sampling_, points);
}

}  // namespace seacable::waves

// SPDX-License-Identifier: MIT
// Waves and current summed, with one elevation evaluation per point.
#include "seacable/waves/sea_kinematics.hpp"

#include <algorithm>

#include "seacable/waves/airy_tracker.hpp"

namespace seacable::waves {
namespace {

class TrackedWavesAndCurrent final : public MovingPointKinematics {
 public:
  TrackedWavesAndCurrent(const AiryWaves& waves, const CurrentField& current, std::size_t points)
      : waves_(waves, points), current_(current) {}
  WaterMotion at(std::size_t slot, const Eigen::Vector3d& p, double t) override {
    auto [m, eta] = waves_.with_elevation(slot, p, t);
    if (p.z() > eta) return {};
    const Eigen::Vector3d stretched(p.x(), p.y(), std::min(waves_.waves().stretched_z(p.z(), eta), 0.0));
    m.velocity += current_.at(stretched, t).velocity;
    return m;
  }
  void reset(std::size_t points) override { waves_.reset(points); }

 private:
  AiryPointTracker waves_;
  const CurrentField& current_;
};

}  // namespace

WavesAndCurrent::WavesAndCurrent(std::shared_ptr<const AiryWaves> waves, CurrentField current)
    : waves_(std::move(waves)), current_(std::move(current)) {}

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
  return std::make_unique<TrackedWavesAndCurrent>(*waves_, current_, points);
}

}  // namespace seacable::waves

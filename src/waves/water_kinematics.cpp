// SPDX-License-Identifier: MIT
// The stateless evaluator of moving points: every call is a fresh evaluation.
#include "seacable/waves/water_kinematics.hpp"

namespace seacable::waves {
namespace {

class StatelessPoints final : public MovingPointKinematics {
 public:
  explicit StatelessPoints(const WaterKinematics& water) : water_(water) {}
  WaterMotion at(std::size_t, const Eigen::Vector3d& position, double t) override {
    return water_.at(position, t);
  }
  void reset(std::size_t) override {}

 private:
  const WaterKinematics& water_;
};

}  // namespace

std::unique_ptr<MovingPointKinematics> WaterKinematics::track(std::size_t) const {
  return std::make_unique<StatelessPoints>(*this);
}

}  // namespace seacable::waves

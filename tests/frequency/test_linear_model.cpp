// SPDX-License-Identifier: MIT
// A prescribed point's coupling to the free nodes (frequency::linearise: the tangent's blocks, the current's
// drag through the neighbour's tangent, the wet weight of a segment through the surface) against central
// differences of the nodal forces of the same CableSystem.
#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "../cable/cable_test_support.hpp"
#include "seacable/frequency/linear_model.hpp"
#include "seacable/waves/current.hpp"

using namespace seacable;

namespace {

/// A prescribed point held at one position and velocity.
class HeldPoint final : public vessel::PointMotion {
 public:
  explicit HeldPoint(const vessel::PointState& s) : state_(s) {}
  [[nodiscard]] vessel::PointState at(double) const override { return state_; }

 private:
  vessel::PointState state_;
};

struct CouplingError {
  double force = 0.0, damping = 0.0;  ///< max |linearised - difference| over max |difference|
  int points = 0;
};

/// Central differences of the free nodes' forces (statics' water, the free nodes at equilibrium and at rest)
/// in each prescribed point's position (step h) and velocity (step w), against lm's coupling.
CouplingError coupling_error(const model::Model& m, const frequency::LinearModel& lm, double h, double w) {
  cable::Discretisation d = cable::discretise(m);
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    if (d.nodes[i].kind == cable::NodeKind::prescribed)
      d.motions[i] = std::make_shared<vessel::Stationary>(d.nodes[i].initial_position);
  const waves::CurrentField current(m.environment.current, m.environment.water_depth);
  cable::CableSystem system(d, m.environment, current);
  system.set_static(true);
  cable::Loads loads = system.make_loads();
  const Eigen::Matrix3Xd still = Eigen::Matrix3Xd::Zero(3, system.free_count());
  CouplingError e;
  for (const auto& pc : lm.prescribed) {
    auto& motion = system.mutable_discretisation().motions[static_cast<std::size_t>(pc.node)];
    const Eigen::Vector3d r0 = d.nodes[static_cast<std::size_t>(pc.node)].initial_position;
    const auto force_at = [&](const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
      motion = std::make_shared<HeldPoint>(vessel::PointState{r, v, {0, 0, 0}});
      system.evaluate(0.0, lm.statics.x, still, false, loads);
      return Eigen::Map<const Eigen::VectorXd>(loads.force.data(), loads.force.size()).eval();
    };
    Eigen::MatrixXd k(pc.force.rows(), 3), c(pc.force.rows(), 3);
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(a);
      k.col(a) = (force_at(r0 + h * u, zero) - force_at(r0 - h * u, zero)) / (2.0 * h);
      c.col(a) = (force_at(r0, w * u) - force_at(r0, -w * u)) / (2.0 * w);
    }
    e.force = std::max(e.force, (pc.force - k).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff());
    e.damping = std::max(e.damping, (pc.damping - c).cwiseAbs().maxCoeff() / c.cwiseAbs().maxCoeff());
    ++e.points;
  }
  return e;
}

/// 100 m of damped wire (20 segments) from a prescribed tip at `tip_z` down to a 2 t payload.
model::Model lift(double tip_z, double current) {
  model::Model m;
  m.environment.water_depth = 300.0;
  m.environment.current.surface_speed = current;
  auto wire = testing::wire(1.2, 0.008);
  wire.axial_damping = 2e5;  // N s
  m.line_types.push_back(wire);
  m.points.push_back({.name = "tip", .kind = model::PointKind::prescribed, .position = {0, 0, tip_z}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, tip_z - 100.0},
                      .mass = 2000.0,
                      .volume = 0.2,
                      .added_mass = {1000, 1000, 1000},
                      .drag_area = {2, 2, 2}});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "tip",
                     .length = 100.0,
                     .segments = 20});
  return m;
}

/// lift(-5, current) with a buoy of 1 m^3 on the wire's node next to the tip, 5 m below it.
model::Model buoyed_lift(double current) {
  model::Model m = lift(-5.0, current);
  m.buoys.push_back({.name = "buoy",
                     .line = "wire",
                     .arc_length = 95.0,
                     .mass = 200.0,
                     .volume = 1.0,
                     .added_mass = 1025.0,
                     .drag_area = 1.0,
                     .cd = 0.8});
  return m;
}

/// Two sagging lines with bending stiffness from fixed feet to one prescribed top, one ending there (end B)
/// and one starting there (end A), so that the top is each end of a hinge chain.
model::Model bent_lines() {
  model::Model m;
  m.environment.water_depth = 100.0;
  m.line_types.push_back({.name = "flexible",
                          .diameter = 0.25,
                          .mass_per_length = 80.0,
                          .ea = 2e8,
                          .mbl = 1e7,
                          .axial_damping = 2e6,
                          .ei = 5e4,
                          .cd_normal = 1.0,
                          .cd_tangential = 0.0});
  m.points.push_back({.name = "top", .kind = model::PointKind::prescribed, .position = {0, 0, -10}});
  m.points.push_back({.name = "foot_a", .kind = model::PointKind::fixed, .position = {-60, 0, -80}});
  m.points.push_back({.name = "foot_b", .kind = model::PointKind::fixed, .position = {40, 10, -80}});
  m.lines.push_back({.name = "to_top",
                     .line_type = "flexible",
                     .end_a = "foot_a",
                     .end_b = "top",
                     .length = 100.0,
                     .segments = 25});
  m.lines.push_back({.name = "from_top",
                     .line_type = "flexible",
                     .end_a = "top",
                     .end_b = "foot_b",
                     .length = 90.0,
                     .segments = 18});
  return m;
}

}  // namespace

TEST_CASE("linearise: a prescribed point's coupling against central differences of the nodal forces",
          "[frequency]") {
  // The differences' error is their O(h^2) truncation: measured 2.0e-10 of the largest entry (EA / l) on
  // the axial cases and 3.4e-10 with bending at h = 0.1 mm, 100 times that at 1 mm (h = 1 cm slackens the
  // top segment, stretched 8 mm); round-off, eps |F| / h, is 2e-11. 1e-8 holds them with a margin of 30,
  // and is far below a term left out: without the current's drag through the neighbour's tangent the
  // current cases are off by 2.8e-6, without the top segment's wetted fraction the first by 1.7e-6. The
  // damping is linear in the point's velocity: round-off only, measured 2.4e-14 or less.
  const double h = 1e-4, w = 1e-3;  // m, m/s
  const auto [name, model] = GENERATE(table<std::string, model::Model>({
      {"axial only, in still water, the tip 2 m above it (the top segment through the surface)",
       lift(2.0, 0.0)},
      {"axial only, the tip 5 m down in a 0.8 m/s current", lift(-5.0, 0.8)},
      {"bending stiffness to the prescribed point, at either end of a line", bent_lines()},
      {"a buoy on the tip's neighbour, in a 0.8 m/s current", buoyed_lift(0.8)},
  }));
  const auto lm = frequency::linearise(model);
  const CouplingError e = coupling_error(model, lm, h, w);
  INFO(name << ": force " << e.force << ", damping " << e.damping);
  REQUIRE(e.points == 1);
  CHECK(e.force < 1e-8);
  CHECK(e.damping < 1e-12);
}

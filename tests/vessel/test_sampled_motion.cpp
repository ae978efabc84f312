// SPDX-License-Identifier: MIT
// Sampled point motion: quintic interpolation, splines through positions, and the motion file reader.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "seacable/vessel/sampled_point_motion.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using namespace seacable::vessel;

namespace {
PointState harmonic(double t) {
  const double w = 0.7;
  return {{std::sin(w * t), 0.5 * std::cos(w * t), 2.0 * std::sin(w * t + 1.0)},
          {w * std::cos(w * t), -0.5 * w * std::sin(w * t), 2.0 * w * std::cos(w * t + 1.0)},
          {-w * w * std::sin(w * t), -0.5 * w * w * std::cos(w * t), -2.0 * w * w * std::sin(w * t + 1.0)}};
}
}  // namespace

TEST_CASE("quintic interpolation: exact at samples, derivatives consistent, accurate between",
          "[vessel][sampled]") {
  std::vector<double> t;
  std::vector<PointState> s;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(0.25 * i);
    s.push_back(harmonic(t.back()));
  }
  const SampledPointMotion m(t, s);
  CHECK((m.at(10.0).position - harmonic(10.0).position).norm() < 1e-15);
  const double h = 1e-5;
  for (double x : {0.1, 7.77, 33.3, 49.9}) {
    const auto a = m.at(x - h), b = m.at(x + h), c = m.at(x);
    CHECK(((b.position - a.position) / (2 * h) - c.velocity).norm() < 1e-8);
    CHECK(((b.velocity - a.velocity) / (2 * h) - c.acceleration).norm() < 1e-8);
    // Interpolation error of the quintic, ~ (w dt)^6 / 1440 of the amplitude: ~5e-8 m.
    CHECK((c.position - harmonic(x).position).norm() < 1e-6);
  }
  CHECK(m.at(-1.0).position == s.front().position);  // clamped outside the record
  CHECK(m.at(60.0).position == s.back().position);
}

TEST_CASE("positions only: the natural cubic spline supplies velocity and acceleration",
          "[vessel][sampled]") {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(0.1 * i + (i % 3 == 0 ? 0.0 : 0.02));  // not uniform
    p.push_back(harmonic(t.back()).position);
  }
  const auto m = from_positions(t, p);
  for (double x : {5.0, 20.05, 33.333}) {
    // Away from the ends (natural end conditions) the spline's velocity is O(dt^3) accurate, its
    // acceleration O(dt^2): here ~1e-4 and ~5e-3.
    CHECK((m.at(x).position - harmonic(x).position).norm() < 1e-4);
    CHECK((m.at(x).velocity - harmonic(x).velocity).norm() < 1e-3);
    CHECK((m.at(x).acceleration - harmonic(x).acceleration).norm() < 1e-2);
  }
}

TEST_CASE("a motion file gives displacements about the point's position; bad files name the line",
          "[vessel][sampled]") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto good = dir / "seacable_test_motion.csv";
  std::ofstream(good) << "# heave of a crane tip\nt,dx,dy,dz\n0,0,0,0\n1,0,0,1\n2,0,0,0\n3,0,0,-1\n4,0,0,0\n";
  const auto m = read_motion_csv(good, {1.0, 2.0, 30.0});
  CHECK_THAT(m.at(1.0).position.z(), WithinAbs(31.0, 1e-15));
  CHECK_THAT(m.at(3.0).position.x(), WithinAbs(1.0, 1e-15));
  CHECK(m.end() == 4.0);
  const auto bad = dir / "seacable_test_motion_bad.csv";
  std::ofstream(bad) << "t,dx,dy,dz\n0,0,0,0\n1,0,0,1\n1,0,0,2\n";
  CHECK_THROWS_WITH(read_motion_csv(bad, {0, 0, 0}), Contains(bad.string() + ":4: t must increase"));
  std::ofstream(bad) << "t,x,y,z\n0,0,0,0\n";
  CHECK_THROWS_WITH(read_motion_csv(bad, {0, 0, 0}), Contains(":1: expected the header t,dx,dy,dz"));
}

// SPDX-License-Identifier: MIT
// Quintic Hermite interpolation of sampled motion, natural cubic splines for position-only samples, and the
// motion file reader.
#include "seacable/vessel/sampled_point_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "csv_rows.hpp"

namespace seacable::vessel {

SampledPointMotion::SampledPointMotion(std::vector<double> times, std::vector<PointState> states)
    : times_(std::move(times)), states_(std::move(states)) {
  if (times_.size() < 2 || states_.size() != times_.size())
    throw std::invalid_argument("sampled motion: at least 2 samples, one state per time");
  for (std::size_t i = 1; i < times_.size(); ++i)
    if (!(times_[i] > times_[i - 1]))
      throw std::invalid_argument("sampled motion: times must increase strictly");
  const double h = (times_.back() - times_.front()) / static_cast<double>(times_.size() - 1);
  uniform_ = true;
  for (std::size_t i = 1; i < times_.size() && uniform_; ++i)
    uniform_ = std::abs(times_[i] - times_[i - 1] - h) <= 1e-9 * h;
}

PointState SampledPointMotion::at(double t) const {
  if (t <= times_.front()) return states_.front();
  if (t >= times_.back()) return states_.back();
  std::size_t i;
  if (uniform_) {
    const double h = (times_.back() - times_.front()) / static_cast<double>(times_.size() - 1);
    i = std::min(static_cast<std::size_t>((t - times_.front()) / h), times_.size() - 2);
    if (t < times_[i]) --i;  // rounding at a sample
    if (t >= times_[i + 1]) ++i;
  } else {
    i = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
  }
  const double h = times_[i + 1] - times_[i];
  const double s = (t - times_[i]) / h, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // Quintic Hermite basis on [0, 1] for p0, v0 h, a0 h^2, p1, v1 h, a1 h^2, with first and second
  // derivatives.
  const double b[6] = {
      1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5,
      10 * s3 - 15 * s4 + 6 * s5,     -4 * s3 + 7 * s4 - 3 * s5,    0.5 * s3 - s4 + 0.5 * s5};
  const double d[6] = {-30 * s2 + 60 * s3 - 30 * s4,     1 - 18 * s2 + 32 * s3 - 15 * s4,
                       s - 4.5 * s2 + 6 * s3 - 2.5 * s4, 30 * s2 - 60 * s3 + 30 * s4,
                       -12 * s2 + 28 * s3 - 15 * s4,     1.5 * s2 - 4 * s3 + 2.5 * s4};
  const double dd[6] = {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3,
                        1 - 9 * s + 18 * s2 - 10 * s3, 60 * s - 180 * s2 + 120 * s3,
                        -24 * s + 84 * s2 - 60 * s3,   3 * s - 12 * s2 + 10 * s3};
  const PointState& p = states_[i];
  const PointState& q = states_[i + 1];
  const Eigen::Vector3d c[6] = {p.position, p.velocity * h, p.acceleration * h * h,
                                q.position, q.velocity * h, q.acceleration * h * h};
  PointState out;
  out.position.setZero();
  for (int k = 0; k < 6; ++k) {
    out.position += b[k] * c[k];
    out.velocity += d[k] / h * c[k];
    out.acceleration += dd[k] / (h * h) * c[k];
  }
  return out;
}

SampledPointMotion from_positions(std::vector<double> times, const std::vector<Eigen::Vector3d>& positions) {
  const std::size_t n = times.size();
  if (n < 2 || positions.size() != n) throw std::invalid_argument("sampled motion: at least 2 positions");
  // Natural cubic spline: second derivatives M with M_0 = M_{n-1} = 0, by the Thomas algorithm.
  std::vector<Eigen::Vector3d> m(n, Eigen::Vector3d::Zero());
  if (n > 2) {
    std::vector<double> diag(n), upper(n);
    std::vector<Eigen::Vector3d> rhs(n, Eigen::Vector3d::Zero());
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = times[i] - times[i - 1], h1 = times[i + 1] - times[i];
      if (!(h0 > 0.0) || !(h1 > 0.0))
        throw std::invalid_argument("sampled motion: times must increase strictly");
      diag[i] = 2.0 * (h0 + h1);
      upper[i] = h1;
      rhs[i] = 6.0 * ((positions[i + 1] - positions[i]) / h1 - (positions[i] - positions[i - 1]) / h0);
      if (i > 1) {  // eliminate the sub-diagonal entry h0
        const double f = h0 / diag[i - 1];
        diag[i] -= f * upper[i - 1];
        rhs[i] -= f * rhs[i - 1];
      }
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
      m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
      if (i == 1) break;
    }
  }
  std::vector<PointState> states(n);
  for (std::size_t i = 0; i < n; ++i) {
    states[i].position = positions[i];
    states[i].acceleration = m[i];
    if (i + 1 < n) {
      const double h = times[i + 1] - times[i];
      states[i].velocity = (positions[i + 1] - positions[i]) / h - h * (2.0 * m[i] + m[i + 1]) / 6.0;
    } else {
      const double h = times[i] - times[i - 1];
      states[i].velocity = (positions[i] - positions[i - 1]) / h + h * (m[i - 1] + 2.0 * m[i]) / 6.0;
    }
  }
  return SampledPointMotion(std::move(times), std::move(states));
}

SampledPointMotion read_motion_csv(const std::filesystem::path& file, const Eigen::Vector3d& mean_position) {
  const auto rows = detail::read_numeric_csv(file, {"t", "dx", "dy", "dz"});
  if (rows.size() < 2)
    throw std::runtime_error(detail::at_line(file, rows.front().line, "at least 2 rows are needed"));
  std::vector<double> times;
  std::vector<Eigen::Vector3d> positions;
  for (const auto& r : rows) {
    if (!times.empty() && !(r.values[0] > times.back()))
      throw std::runtime_error(detail::at_line(file, r.line, "t must increase from row to row"));
    times.push_back(r.values[0]);
    positions.push_back(mean_position + Eigen::Vector3d(r.values[1], r.values[2], r.values[3]));
  }
  return from_positions(std::move(times), positions);
}

}  // namespace seacable::vessel

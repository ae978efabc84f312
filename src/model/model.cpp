// SPDX-License-Identifier: MIT
// Look-ups by name in a model.
#include "seacable/model/model.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace seacable::model {
namespace {
template <class T>
const T* find_named(const std::vector<T>& items, const std::string& name) {
  const auto it = std::find_if(items.begin(), items.end(), [&](const T& x) { return x.name == name; });
  return it == items.end() ? nullptr : &*it;
}
}  // namespace

const LineType* Model::find_line_type(const std::string& name) const {
  return find_named(line_types, name);
}
const Point* Model::find_point(const std::string& name) const {
  return find_named(points, name);
}
const Line* Model::find_line(const std::string& name) const {
  return find_named(lines, name);
}
const Body* Model::find_body(const std::string& name) const {
  return find_named(bodies, name);
}

std::pair<const Body*, const Connection*> Model::find_connection(const std::string& end) const {
  const auto dot = end.find('.');
  if (dot == std::string::npos) return {nullptr, nullptr};
  const Body* body = find_body(end.substr(0, dot));
  if (body == nullptr) return {nullptr, nullptr};
  const Connection* c = find_named(body->connections, end.substr(dot + 1));
  return {c == nullptr ? nullptr : body, c};
}

std::optional<Eigen::Vector3d> Model::end_position(const std::string& end) const {
  if (const Point* p = find_point(end)) return p->position;
  const auto [body, connection] = find_connection(end);
  if (connection == nullptr) return std::nullopt;
  const Eigen::Vector3d& o = body->orientation;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(o.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(o.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(o.x(), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return Eigen::Vector3d(body->position + r * connection->position);
}

}  // namespace seacable::model

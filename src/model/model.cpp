// SPDX-License-Identifier: MIT
// Look-ups by name in a model.
#include "seacable/model/model.hpp"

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

}  // namespace seacable::model

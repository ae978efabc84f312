// SPDX-License-Identifier: MIT
// Paths and descriptions of objects, the "where" of every error message.
#include "seacable/io/hdf5/object.hpp"

namespace seacable::io::hdf5 {

std::string Object::describe() const {
  return "'" + path_ + "' in '" + file_name_ + "'";
}

std::string Object::child_path(std::string_view name) const {
  std::string child = path_;
  if (child.empty() || child.back() != '/') child += '/';
  child.append(name);
  return child;
}

std::string Object::describe_child(std::string_view name) const {
  return "'" + child_path(name) + "' in '" + file_name_ + "'";
}

}  // namespace seacable::io::hdf5

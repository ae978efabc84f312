// SPDX-License-Identifier: MIT
// Typed attributes (numbers, strings, arrays) on any object; an existing attribute is replaced.
#include <string>
#include <vector>

#include "detail.hpp"
#include "seacable/io/hdf5/object.hpp"

namespace seacable::io::hdf5 {
namespace {

/// Creates (or replaces) the attribute `name` on `object` and writes `data` if there is any.
void write_attribute(const Object& object, std::string_view name, hid_t file_type, hid_t memory_type,
                     const Handle& space, const void* data) {
  detail::silence_error_printing();
  const std::string attribute_name(name);
  const std::string what = "write attribute '" + attribute_name + "' on";
  const std::string where = object.describe();
  const hid_t location = object.handle().id();
  const htri_t exists = H5Aexists(location, attribute_name.c_str());
  detail::check(exists, what, where);
  if (exists > 0) detail::check(H5Adelete(location, attribute_name.c_str()), what, where);
  Handle attribute = detail::own(
      H5Acreate2(location, attribute_name.c_str(), file_type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
      HandleKind::attribute, what, where);
  if (data != nullptr) detail::check(H5Awrite(attribute.id(), memory_type, data), what, where);
  attribute.close(where);
}

Handle scalar_space(std::string_view where) {
  return detail::own(H5Screate(H5S_SCALAR), HandleKind::dataspace, "create dataspace for", where);
}

}  // namespace

void Object::set_attribute(std::string_view name, double value) {
  write_attribute(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalar_space(describe()), &value);
}

void Object::set_attribute(std::string_view name, std::int64_t value) {
  write_attribute(*this, name, H5T_STD_I64LE, H5T_NATIVE_INT64, scalar_space(describe()), &value);
}

void Object::set_attribute(std::string_view name, std::string_view value) {
  const std::string text(value);  // HDF5 wants a NUL-terminated string
  const char* data = text.c_str();
  const Handle type = detail::vlen_string_type(describe());
  write_attribute(*this, name, type.id(), type.id(), scalar_space(describe()), &data);
}

void Object::set_attribute(std::string_view name, std::span<const double> values) {
  const Handle space = detail::simple_space({values.size()}, describe());
  write_attribute(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space,
                  values.empty() ? nullptr : values.data());
}

void Object::set_attribute(std::string_view name, std::span<const std::string> values) {
  std::vector<const char*> data;
  data.reserve(values.size());
  for (const auto& value : values)
    data.push_back(value.c_str());
  const Handle type = detail::vlen_string_type(describe());
  const Handle space = detail::simple_space({values.size()}, describe());
  write_attribute(*this, name, type.id(), type.id(), space, data.empty() ? nullptr : data.data());
}

}  // namespace seacable::io::hdf5

// SPDX-License-Identifier: MIT
// Reading attributes back: a resumed study checks that its .partial file belongs to it, and `seacable info`
// describes a results file.
#include <string>
#include <vector>

#include "detail.hpp"
#include "seacable/io/hdf5/object.hpp"

namespace seacable::io::hdf5 {
namespace {

Handle open_attribute(const Object& object, std::string_view name) {
  detail::silence_error_printing();
  const std::string attribute_name(name);
  return detail::own(H5Aopen(object.handle().id(), attribute_name.c_str(), H5P_DEFAULT),
                     HandleKind::attribute, "open attribute '" + attribute_name + "' on", object.describe());
}

/// The number of elements of an attribute (1 for a scalar).
hssize_t element_count(const Handle& attribute, std::string_view where) {
  const Handle space =
      detail::own(H5Aget_space(attribute.id()), HandleKind::dataspace, "get the dataspace of", where);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id());
  detail::check(n < 0 ? -1 : 0, "count the elements of", where);
  return n;
}

template <class T>
T read_scalar(const Object& object, std::string_view name, hid_t memory_type) {
  const Handle attribute = open_attribute(object, name);
  const std::string where = "attribute '" + std::string(name) + "' on " + object.describe();
  if (element_count(attribute, where) != 1) throw ResultsError(where + " is not a single value");
  T value{};
  detail::check(H5Aread(attribute.id(), memory_type, &value), "read", where);
  return value;
}

std::vector<std::string> read_strings(const Object& object, std::string_view name) {
  const Handle attribute = open_attribute(object, name);
  const std::string where = "attribute '" + std::string(name) + "' on " + object.describe();
  const Handle file_type =
      detail::own(H5Aget_type(attribute.id()), HandleKind::datatype, "get the type of", where);
  if (H5Tget_class(file_type.id()) != H5T_STRING) throw ResultsError(where + " is not a string");
  const auto n = static_cast<std::size_t>(element_count(attribute, where));
  std::vector<std::string> out;
  // An empty list (a study without factors): HDF5 rejects a read into no buffer.
  if (n == 0) return out;
  if (H5Tis_variable_str(file_type.id()) > 0) {
    const Handle type = detail::vlen_string_type(where);
    std::vector<char*> data(n, nullptr);
    detail::check(H5Aread(attribute.id(), type.id(), data.data()), "read", where);
    for (char* p : data)
      out.emplace_back(p != nullptr ? p : "");
    const Handle space =
        detail::own(H5Aget_space(attribute.id()), HandleKind::dataspace, "get the dataspace of", where);
    H5Dvlen_reclaim(type.id(), space.id(), H5P_DEFAULT, data.data());
  } else {
    const std::size_t size = H5Tget_size(file_type.id());
    std::vector<char> data(n * size + 1, '\0');
    detail::check(H5Aread(attribute.id(), file_type.id(), data.data()), "read", where);
    for (std::size_t i = 0; i < n; ++i) {
      std::string s(data.data() + i * size, size);
      out.push_back(s.substr(0, s.find('\0')));
    }
  }
  return out;
}

}  // namespace

bool Object::has_attribute(std::string_view name) const {
  detail::silence_error_printing();
  const std::string attribute_name(name);
  const htri_t exists = H5Aexists(handle().id(), attribute_name.c_str());
  detail::check(exists, "look up attribute '" + attribute_name + "' on", describe());
  return exists > 0;
}

double Object::double_attribute(std::string_view name) const {
  return read_scalar<double>(*this, name, H5T_NATIVE_DOUBLE);
}

std::int64_t Object::int_attribute(std::string_view name) const {
  return read_scalar<std::int64_t>(*this, name, H5T_NATIVE_INT64);
}

std::string Object::string_attribute(std::string_view name) const {
  auto values = read_strings(*this, name);
  if (values.size() != 1)
    throw ResultsError("attribute '" + std::string(name) + "' on " + describe() + " is not a single string");
  return values.front();
}

std::vector<std::string> Object::strings_attribute(std::string_view name) const {
  return read_strings(*this, name);
}

std::vector<double> Object::doubles_attribute(std::string_view name) const {
  const Handle attribute = open_attribute(*this, name);
  const std::string where = "attribute '" + std::string(name) + "' on " + describe();
  std::vector<double> out(static_cast<std::size_t>(element_count(attribute, where)));
  if (!out.empty()) detail::check(H5Aread(attribute.id(), H5T_NATIVE_DOUBLE, out.data()), "read", where);
  return out;
}

}  // namespace seacable::io::hdf5

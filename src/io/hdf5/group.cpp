// SPDX-License-Identifier: MIT
// Groups: subgroups, lookups, and datasets written in one go (numbers and strings).
#include "seacable/io/hdf5/group.hpp"

#include <string>
#include <vector>

#include "detail.hpp"

namespace seacable::io::hdf5 {
namespace {

void check_fills(Dims2 dims, std::size_t n_values, std::string_view where) {
  if (dims.rows * dims.cols != n_values) {
    throw ResultsError("cannot write 2-D dataset " + std::string(where) + ": " + std::to_string(n_values) +
                       " values do not fill " + std::to_string(dims.rows) + " x " +
                       std::to_string(dims.cols));
  }
}

}  // namespace

namespace detail {

Handle write_new_dataset(const Object& parent, std::string_view name, hid_t file_type, hid_t memory_type,
                         const Handle& space, const void* data) {
  silence_error_printing();
  const std::string where = parent.describe_child(name);
  const std::string dataset_name(name);
  const Handle plist = dataset_creation_plist(where);
  Handle dataset = own(H5Dcreate2(parent.handle().id(), dataset_name.c_str(), file_type, space.id(),
                                  H5P_DEFAULT, plist.id(), H5P_DEFAULT),
                       HandleKind::dataset, "create dataset", where);
  if (data != nullptr && H5Sget_simple_extent_npoints(space.id()) > 0) {
    check(H5Dwrite(dataset.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset", where);
  }
  return dataset;
}

}  // namespace detail

Group Group::create_group(std::string_view name) {
  detail::silence_error_printing();
  const std::string where = describe_child(name);
  const std::string group_name(name);
  const Handle plist = detail::own(H5Pcreate(H5P_GROUP_CREATE), HandleKind::property_list,
                                   "create group properties for", where);
  detail::check(H5Pset_obj_track_times(plist.id(), 0), "create group properties for", where);
  Handle group =
      detail::own(H5Gcreate2(handle().id(), group_name.c_str(), H5P_DEFAULT, plist.id(), H5P_DEFAULT),
                  HandleKind::group, "create group", where);
  return Group(std::move(group), file_name(), child_path(name));
}

Group Group::open_group(std::string_view name) const {
  detail::silence_error_printing();
  const std::string group_name(name);
  Handle group = detail::own(H5Gopen2(handle().id(), group_name.c_str(), H5P_DEFAULT), HandleKind::group,
                             "open group", describe_child(name));
  return Group(std::move(group), file_name(), child_path(name));
}

Dataset Group::open_dataset(std::string_view name) const {
  detail::silence_error_printing();
  const std::string dataset_name(name);
  Handle dataset = detail::own(H5Dopen2(handle().id(), dataset_name.c_str(), H5P_DEFAULT),
                               HandleKind::dataset, "open dataset", describe_child(name));
  return Dataset(std::move(dataset), file_name(), child_path(name));
}

bool Group::contains(std::string_view name) const {
  detail::silence_error_printing();
  const std::string link_name(name);
  const htri_t exists = H5Lexists(handle().id(), link_name.c_str(), H5P_DEFAULT);
  detail::check(exists, "look up", describe_child(name));
  return exists > 0;
}

Dataset Group::write_dataset(std::string_view name, std::span<const double> values) {
  const Handle space = detail::simple_space({values.size()}, describe_child(name));
  return Dataset(
      detail::write_new_dataset(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space, values.data()),
      file_name(), child_path(name));
}

Dataset Group::write_dataset(std::string_view name, std::span<const std::int64_t> values) {
  const Handle space = detail::simple_space({values.size()}, describe_child(name));
  return Dataset(
      detail::write_new_dataset(*this, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space, values.data()),
      file_name(), child_path(name));
}

Dataset Group::write_dataset(std::string_view name, std::span<const double> values, Dims2 dims) {
  const std::string where = describe_child(name);
  check_fills(dims, values.size(), where);
  const Handle space = detail::simple_space({dims.rows, dims.cols}, where);
  return Dataset(
      detail::write_new_dataset(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space, values.data()),
      file_name(), child_path(name));
}

Dataset Group::write_dataset(std::string_view name, std::span<const std::int64_t> values, Dims2 dims) {
  const std::string where = describe_child(name);
  check_fills(dims, values.size(), where);
  const Handle space = detail::simple_space({dims.rows, dims.cols}, where);
  return Dataset(
      detail::write_new_dataset(*this, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space, values.data()),
      file_name(), child_path(name));
}

Dataset Group::write_strings(std::string_view name, std::span<const std::string> values) {
  const std::string where = describe_child(name);
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const auto& value : values)
    pointers.push_back(value.c_str());
  const Handle type = detail::vlen_string_type(where);
  const Handle space = detail::simple_space({values.size()}, where);
  return Dataset(detail::write_new_dataset(*this, name, type.id(), type.id(), space, pointers.data()),
                 file_name(), child_path(name));
}

}  // namespace seacable::io::hdf5

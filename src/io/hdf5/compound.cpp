// SPDX-License-Identifier: MIT
// Compound types from a CompoundLayout, and the compound tables (fixed and streamed) built on them.
#include <string>
#include <vector>

#include "detail.hpp"
#include "seacable/io/hdf5/group.hpp"

namespace seacable::io::hdf5 {
namespace detail {

Handle member_type(const CompoundMember& member, std::string_view where) {
  const auto copy = [&](hid_t predefined) {
    return detail::own(H5Tcopy(predefined), HandleKind::datatype, "create a member type for", where);
  };
  switch (member.kind) {
    case MemberKind::float64:
      return copy(H5T_NATIVE_DOUBLE);
    case MemberKind::float32:
      return copy(H5T_NATIVE_FLOAT);
    case MemberKind::int32:
      return copy(H5T_NATIVE_INT32);
    case MemberKind::int64:
      return copy(H5T_NATIVE_INT64);
    case MemberKind::uint32:
      return copy(H5T_NATIVE_UINT32);
    case MemberKind::uint64:
      return copy(H5T_NATIVE_UINT64);
    case MemberKind::vlen_string:
      return detail::vlen_string_type(where);
    case MemberKind::fixed_string: {
      Handle type = copy(H5T_C_S1);
      detail::check(H5Tset_size(type.id(), member.size), "create a member type for", where);
      // Zero-padded rather than NUL-terminated, so that a char[N] may be filled to all N bytes.
      detail::check(H5Tset_strpad(type.id(), H5T_STR_NULLPAD), "create a member type for", where);
      detail::check(H5Tset_cset(type.id(), H5T_CSET_UTF8), "create a member type for", where);
      return type;
    }
  }
  throw ResultsError("unknown compound member kind for " + std::string(where));
}

/// The row struct as it lies in memory, padding included.
Handle memory_type(const CompoundLayout& layout, std::string_view where) {
  Handle type = detail::own(H5Tcreate(H5T_COMPOUND, layout.row_size()), HandleKind::datatype,
                            "create the compound type for", where);
  for (const auto& member : layout.members()) {
    const Handle field = member_type(member, where);
    detail::check(H5Tinsert(type.id(), member.name.c_str(), member.offset, field.id()),
                  "add member '" + member.name + "' to the compound type for", where);
  }
  return type;
}

/// The same fields without the struct's padding: smaller files, and no uninitialised padding bytes on disk
/// (the same results must give the same bytes).
Handle file_type(const Handle& memory, std::string_view where) {
  Handle type =
      detail::own(H5Tcopy(memory.id()), HandleKind::datatype, "create the compound type for", where);
  detail::check(H5Tpack(type.id()), "pack the compound type for", where);
  return type;
}

std::vector<std::string> column_units(const CompoundLayout& layout) {
  std::vector<std::string> units;
  bool any = false;
  for (const auto& member : layout.members()) {
    units.push_back(member.units);
    any = any || !member.units.empty();
  }
  if (!any) units.clear();
  return units;
}

void check_layout(const CompoundLayout& layout, std::string_view where) {
  if (layout.members().empty()) {
    throw ResultsError("cannot create compound table " + std::string(where) + ": the type has no members");
  }
}

}  // namespace detail

using detail::check_layout;
using detail::column_units;
using detail::file_type;
using detail::memory_type;

Dataset Group::write_compound(std::string_view name, const CompoundLayout& layout, const void* rows,
                              std::size_t n_rows) {
  detail::silence_error_printing();
  const std::string path = child_path(name);
  const std::string where = describe_child(name);
  check_layout(layout, where);
  const Handle memory = memory_type(layout, where);
  const Handle file = file_type(memory, where);
  const Handle space = detail::simple_space({n_rows}, where);
  Dataset dataset(detail::write_new_dataset(*this, name, file.id(), memory.id(), space, rows), file_name(),
                  path);
  if (const auto units = column_units(layout); !units.empty()) dataset.set_attribute("units", units);
  return dataset;
}

AppendableDataset Group::create_appendable_table(std::string_view name, const CompoundLayout& layout,
                                                 const StreamOptions& options) {
  detail::silence_error_printing();
  const std::string path = child_path(name);
  const std::string where = describe_child(name);
  check_layout(layout, where);
  Handle memory = memory_type(layout, where);
  const Handle file = file_type(memory, where);
  AppendableDataset dataset(detail::create_extendible_dataset(*this, name, file.id(), 0, options),
                            std::move(memory), 0, file_name(), path);
  if (const auto units = column_units(layout); !units.empty()) dataset.set_attribute("units", units);
  return dataset;
}

}  // namespace seacable::io::hdf5

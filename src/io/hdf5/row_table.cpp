// SPDX-License-Identifier: MIT
// Fixed-size, early-allocated datasets written and read by rows at any index.
#include "seacable/io/hdf5/row_table.hpp"

#include <limits>
#include <string>

#include "detail.hpp"
#include "seacable/io/hdf5/group.hpp"

namespace seacable::io::hdf5 {
namespace {

/// Contiguous storage allocated at creation and filled then: afterwards a row write touches raw data only.
Handle early_allocation_plist(std::string_view where) {
  Handle plist = detail::dataset_creation_plist(where);
  detail::check(H5Pset_layout(plist.id(), H5D_CONTIGUOUS), "set the layout of", where);
  detail::check(H5Pset_alloc_time(plist.id(), H5D_ALLOC_TIME_EARLY), "set the allocation time of", where);
  detail::check(H5Pset_fill_time(plist.id(), H5D_FILL_TIME_ALLOC), "set the fill time of", where);
  return plist;
}

/// The file dataspace with rows [first, first + count) selected, and the matching memory space.
std::pair<Handle, Handle> select_rows(const Handle& dataset, std::uint64_t first, std::uint64_t count,
                                      std::size_t columns, std::uint64_t rows, std::string_view where) {
  if (first > rows || count > rows - first) {
    throw ResultsError("rows " + std::to_string(first) + " to " + std::to_string(first + count) +
                       " are outside " + std::string(where) + ", which has " + std::to_string(rows));
  }
  Handle file_space =
      detail::own(H5Dget_space(dataset.id()), HandleKind::dataspace, "get the dataspace of", where);
  const hsize_t start[2] = {first, 0};
  const hsize_t extent[2] = {count, columns};
  detail::check(H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start, nullptr, extent, nullptr),
                "select rows of", where);
  Handle memory_space =
      columns == 0 ? detail::simple_space({count}, where) : detail::simple_space({count, columns}, where);
  return {std::move(file_space), std::move(memory_space)};
}

}  // namespace

void RowStore::write_rows(std::uint64_t first, std::uint64_t count, const void* data) {
  if (count == 0) return;
  detail::silence_error_printing();
  const auto [file_space, memory_space] = select_rows(handle(), first, count, columns_, rows_, describe());
  detail::check(
      H5Dwrite(handle().id(), memory_type_.id(), memory_space.id(), file_space.id(), H5P_DEFAULT, data),
      "write rows of", describe());
}

void RowStore::read_rows(std::uint64_t first, std::uint64_t count, void* data) const {
  if (count == 0) return;
  detail::silence_error_printing();
  const auto [file_space, memory_space] = select_rows(handle(), first, count, columns_, rows_, describe());
  detail::check(
      H5Dread(handle().id(), memory_type_.id(), memory_space.id(), file_space.id(), H5P_DEFAULT, data),
      "read rows of", describe());
}

void RowMatrix::write(std::uint64_t row, std::span<const double> values) {
  if (values.size() != columns()) {
    throw ResultsError("cannot write a row of " + std::to_string(values.size()) + " values to " + describe() +
                       ", which has " + std::to_string(columns()) + " columns");
  }
  write_rows(row, 1, values.data());
}

std::vector<double> RowMatrix::read(std::uint64_t first, std::uint64_t count) const {
  std::vector<double> out(count * columns());
  read_rows(first, count, out.data());
  return out;
}

RowStore Group::create_row_store(std::string_view name, const CompoundLayout& layout, std::uint64_t rows) {
  detail::silence_error_printing();
  const std::string where = describe_child(name);
  detail::check_layout(layout, where);
  Handle memory = detail::memory_type(layout, where);
  const Handle file = detail::file_type(memory, where);
  const Handle space = detail::simple_space({rows}, where);
  const Handle plist = early_allocation_plist(where);
  const std::string dataset_name(name);
  Handle dataset = detail::own(H5Dcreate2(handle().id(), dataset_name.c_str(), file.id(), space.id(),
                                          H5P_DEFAULT, plist.id(), H5P_DEFAULT),
                               HandleKind::dataset, "create dataset", where);
  RowStore store(std::move(dataset), std::move(memory), rows, 0, file_name(), child_path(name));
  if (const auto units = detail::column_units(layout); !units.empty()) store.set_attribute("units", units);
  return store;
}

RowMatrix Group::create_row_matrix(std::string_view name, std::uint64_t rows, std::size_t columns) {
  detail::silence_error_printing();
  const std::string where = describe_child(name);
  const Handle space = detail::simple_space({rows, columns}, where);
  const Handle plist = early_allocation_plist(where);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  detail::check(H5Pset_fill_value(plist.id(), H5T_NATIVE_DOUBLE, &nan), "set the fill value of", where);
  const std::string dataset_name(name);
  Handle dataset = detail::own(H5Dcreate2(handle().id(), dataset_name.c_str(), H5T_IEEE_F64LE, space.id(),
                                          H5P_DEFAULT, plist.id(), H5P_DEFAULT),
                               HandleKind::dataset, "create dataset", where);
  Handle memory = detail::own(H5Tcopy(H5T_NATIVE_DOUBLE), HandleKind::datatype, "copy a type for", where);
  return RowMatrix(
      RowStore(std::move(dataset), std::move(memory), rows, columns, file_name(), child_path(name)));
}

RowStore Group::open_row_store(std::string_view name, const CompoundLayout* layout) const {
  detail::silence_error_printing();
  const std::string where = describe_child(name);
  const std::string dataset_name(name);
  Handle dataset = detail::own(H5Dopen2(handle().id(), dataset_name.c_str(), H5P_DEFAULT),
                               HandleKind::dataset, "open dataset", where);
  const Handle space =
      detail::own(H5Dget_space(dataset.id()), HandleKind::dataspace, "get the dataspace of", where);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space.id(), dims, nullptr);
  if (rank != (layout != nullptr ? 1 : 2))
    throw ResultsError(where + " is not a " + (layout != nullptr ? "table" : "matrix"));
  Handle memory = layout != nullptr ? detail::memory_type(*layout, where)
                                    : detail::own(H5Tcopy(H5T_NATIVE_DOUBLE), HandleKind::datatype,
                                                  "copy a type for", where);
  return RowStore(std::move(dataset), std::move(memory), dims[0], layout != nullptr ? 0 : dims[1],
                  file_name(), child_path(name));
}

RowMatrix Group::open_row_matrix(std::string_view name) const {
  return RowMatrix(open_row_store(name, nullptr));
}

}  // namespace seacable::io::hdf5

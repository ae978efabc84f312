// SPDX-License-Identifier: MIT
// A group: creates subgroups and every kind of dataset the results file holds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "seacable/io/hdf5/compound.hpp"
#include "seacable/io/hdf5/dataset.hpp"
#include "seacable/io/hdf5/matrix_stream.hpp"
#include "seacable/io/hdf5/row_table.hpp"
#include "seacable/io/hdf5/table.hpp"

namespace seacable::io::hdf5 {

/// An open group (the root group is a File). Names are single path components, relative to this group.
/// Creating an object whose name exists throws ResultsError.
class Group : public Object {
 public:
  using Object::Object;

  Group create_group(std::string_view name);
  [[nodiscard]] Group open_group(std::string_view name) const;
  [[nodiscard]] Dataset open_dataset(std::string_view name) const;
  /// Whether a link called `name` exists in this group.
  [[nodiscard]] bool contains(std::string_view name) const;

  /// 1-D datasets.
  Dataset write_dataset(std::string_view name, std::span<const double> values);
  Dataset write_dataset(std::string_view name, std::span<const std::int64_t> values);
  /// 2-D row-major datasets; `values.size()` must equal dims.rows * dims.cols.
  Dataset write_dataset(std::string_view name, std::span<const double> values, Dims2 dims);
  Dataset write_dataset(std::string_view name, std::span<const std::int64_t> values, Dims2 dims);
  /// A 1-D dataset of variable-length UTF-8 strings.
  Dataset write_strings(std::string_view name, std::span<const std::string> values);

  /// A compound table written in one go (contiguous, not extendible).
  template <class Row>
  Dataset write_table(std::string_view name, const CompoundType<Row>& type, std::span<const Row> rows) {
    return write_compound(name, type.layout(), rows.data(), rows.size());
  }
  /// An empty compound table that grows by Table::append.
  template <class Row>
  Table<Row> create_table(std::string_view name, const CompoundType<Row>& type,
                          const StreamOptions& options = {}) {
    return Table<Row>(create_appendable_table(name, type.layout(), options));
  }
  /// A table of `rows` rows, allocated now and zero-filled, written in any order (RowTable).
  template <class Row>
  RowTable<Row> create_row_table(std::string_view name, const CompoundType<Row>& type, std::uint64_t rows) {
    return RowTable<Row>(create_row_store(name, type.layout(), rows));
  }
  /// Opens an existing row table; its fields are matched to Row's by name (the file may hold more).
  template <class Row>
  [[nodiscard]] RowTable<Row> open_row_table(std::string_view name, const CompoundType<Row>& type) const {
    return RowTable<Row>(open_row_store(name, &type.layout()));
  }
  /// A `rows` x `columns` double dataset, allocated now and NaN-filled, written by rows in any order.
  RowMatrix create_row_matrix(std::string_view name, std::uint64_t rows, std::size_t columns);
  [[nodiscard]] RowMatrix open_row_matrix(std::string_view name) const;

  /// An empty 2-D double dataset of `columns` columns that grows by MatrixStream::append.
  MatrixStream create_matrix_stream(std::string_view name, std::size_t columns,
                                    const StreamOptions& options = {});

 private:
  Dataset write_compound(std::string_view name, const CompoundLayout& layout, const void* rows,
                         std::size_t n_rows);
  AppendableDataset create_appendable_table(std::string_view name, const CompoundLayout& layout,
                                            const StreamOptions& options);
  RowStore create_row_store(std::string_view name, const CompoundLayout& layout, std::uint64_t rows);
  /// `layout` null: a 2-D double matrix.
  [[nodiscard]] RowStore open_row_store(std::string_view name, const CompoundLayout* layout) const;
};

}  // namespace seacable::io::hdf5

// SPDX-License-Identifier: MIT
// Fixed-size datasets written row by row in any order: the run table of a study, where run r goes to row r
// whenever it finishes, so that the file on disk is its own journal and a resumed study knows what is done.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "seacable/io/hdf5/compound.hpp"
#include "seacable/io/hdf5/dataset.hpp"

namespace seacable::io::hdf5 {

class Group;

/// The untyped core: a contiguous dataset whose storage is allocated (and zero- or NaN-filled) when it is
/// created. Writing a row then changes only raw data, never the file's metadata, so a process killed at
/// any moment leaves a readable file holding every row written before the last flush.
class RowStore : public Dataset {
 public:
  RowStore(Handle dataset, Handle memory_type, std::uint64_t rows, std::size_t columns, std::string file_name,
           std::string path)
      : Dataset(std::move(dataset), std::move(file_name), std::move(path)),
        memory_type_(std::move(memory_type)),
        rows_(rows),
        columns_(columns) {}

  [[nodiscard]] std::uint64_t rows() const noexcept { return rows_; }
  /// Values per row of a matrix; 0 for a table of compound rows.
  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }

 protected:
  /// Writes `count` rows from `data` starting at row `first` (each row: one element, or `columns` values).
  void write_rows(std::uint64_t first, std::uint64_t count, const void* data);
  void read_rows(std::uint64_t first, std::uint64_t count, void* data) const;

 private:
  Handle memory_type_;
  std::uint64_t rows_;
  std::size_t columns_;  ///< 0 for a 1-D dataset of compound rows
};

/// A table of `rows` compound rows of type Row, all present from creation (zero-filled: a row of zeros is
/// "not written yet" when Row's first meaningful field is a status that is never 0 once written).
template <class Row>
class RowTable : public RowStore {
 public:
  void write(std::uint64_t index, const Row& row) { write_rows(index, 1, &row); }
  void write(std::uint64_t first, std::span<const Row> rows) { write_rows(first, rows.size(), rows.data()); }
  [[nodiscard]] std::vector<Row> read(std::uint64_t first, std::uint64_t count) const {
    std::vector<Row> out(count);
    read_rows(first, count, out.data());
    return out;
  }
  [[nodiscard]] std::vector<Row> read_all() const { return read(0, rows()); }

 private:
  friend class Group;
  explicit RowTable(RowStore&& store) : RowStore(std::move(store)) {}
};

/// A rows x columns dataset of doubles, NaN until written, written and read by whole rows.
class RowMatrix : public RowStore {
 public:
  void write(std::uint64_t row, std::span<const double> values);
  [[nodiscard]] std::vector<double> read(std::uint64_t first, std::uint64_t count) const;

 private:
  friend class Group;
  explicit RowMatrix(RowStore&& store) : RowStore(std::move(store)) {}
};

}  // namespace seacable::io::hdf5

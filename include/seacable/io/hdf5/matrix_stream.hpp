// SPDX-License-Identifier: MIT
// A streamed 2-D dataset of doubles with a fixed number of columns (e.g. time series, one row per sample).
#pragma once

#include <cstddef>
#include <span>
#include <utility>

#include "seacable/io/hdf5/appendable.hpp"

namespace seacable::io::hdf5 {

class Group;

/// Rows of `columns()` doubles appended at the end; created by Group::create_matrix_stream.
class MatrixStream : public AppendableDataset {
 public:
  /// Appends whole rows, row-major; `values.size()` must be a multiple of columns().
  void append(std::span<const double> values);
  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }

 private:
  // Only Group makes streams, so that the dataset's memory type is always double.
  friend class Group;
  MatrixStream(AppendableDataset&& dataset, std::size_t columns)
      : AppendableDataset(std::move(dataset)), columns_(columns) {}

  std::size_t columns_;
};

}  // namespace seacable::io::hdf5

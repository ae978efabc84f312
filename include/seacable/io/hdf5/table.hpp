// SPDX-License-Identifier: MIT
// A streamed compound table: a 1-D extendible dataset of row structs (one row per run, per case, ...).
#pragma once

#include <span>
#include <utility>

#include "seacable/io/hdf5/appendable.hpp"

namespace seacable::io::hdf5 {

class Group;

/// Rows of type Row appended in chunks; created by Group::create_table with a CompoundType<Row>.
template <class Row>
class Table : public AppendableDataset {
 public:
  void append(std::span<const Row> rows) { append_rows(rows.data(), rows.size()); }
  void append(const Row& row) { append(std::span<const Row>(&row, 1)); }

 private:
  // Only Group makes tables, so that the dataset's memory type is always the one of Row.
  friend class Group;
  explicit Table(AppendableDataset&& dataset) : AppendableDataset(std::move(dataset)) {}
};

}  // namespace seacable::io::hdf5

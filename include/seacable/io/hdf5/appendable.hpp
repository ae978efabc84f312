// SPDX-License-Identifier: MIT
// The common core of datasets that grow by rows as a study streams results: chunked, unlimited, optionally
// compressed.
#pragma once

#include <cstddef>
#include <cstdint>

#include "seacable/io/hdf5/dataset.hpp"

namespace seacable::io::hdf5 {

/// How a streamed dataset is stored.
struct StreamOptions {
  /// Rows per chunk, >= 1. HDF5 reads, writes and compresses whole chunks, so aim for 10 KiB to 1 MiB per
  /// chunk; a chunk is also the smallest unit that reaches the disk on flush. Default: 1024.
  std::size_t chunk_rows = 1024;
  /// zlib (deflate) level: 0 = no compression, 1 (fastest) to 9 (smallest). When > 0 the byte-shuffle filter
  /// runs first, which makes doubles compress far better. Default: 0.
  int deflate_level = 0;
  /// Writes appended rows straight to the file, bypassing HDF5's chunk cache and never writing fill values
  /// (appended rows are always written, and no row past them can be read). For streams appended a whole
  /// chunk of rows at a time, this spares HDF5's fill and copy of every chunk (measured: a quarter of the
  /// cost of writing a run's series). Ignored with compression, whose filter needs the whole chunk.
  bool direct = false;
};

/// A dataset whose first dimension is unlimited. Rows are appended at the end; nothing is rewritten.
/// Derived classes give the typed append.
class AppendableDataset : public Dataset {
 public:
  /// Adopts an open dataset and the in-memory type of one element (used by Group).
  AppendableDataset(Handle dataset, Handle memory_type, std::size_t columns, std::string file_name,
                    std::string path)
      : Dataset(std::move(dataset), std::move(file_name), std::move(path)),
        memory_type_(std::move(memory_type)),
        columns_(columns) {}

  /// Rows written so far.
  [[nodiscard]] std::uint64_t rows() const noexcept { return rows_; }

 protected:
  /// Extends the dataset by `n_rows` and writes them from `data`, laid out as `n_rows` x columns elements
  /// of the memory type (columns = 0 for a 1-D dataset).
  void append_rows(const void* data, std::size_t n_rows);

 private:
  Handle memory_type_;
  std::size_t columns_;
  std::uint64_t rows_ = 0;
};

}  // namespace seacable::io::hdf5

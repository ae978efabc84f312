// SPDX-License-Identifier: MIT
// Streaming a run's time series into its results-file group while the run records them.
#pragma once

#include <optional>
#include <vector>

#include "seacable/cable/simulation.hpp"
#include "seacable/io/hdf5/group.hpp"

namespace seacable::io {

/// A cable::SeriesSink that writes `time_series` under a run's group (the layout write_run gives, see
/// docs/results-format.md) in bounded memory: the 2-D series go to chunked streams a block of rows at a
/// time from buffers reused all run long; the 1-D series (time, top tension, line length: three doubles a
/// sample) are kept and written by finish(). Nothing is written before the run's first sample (statics that
/// fail leave no time_series group).
class SeriesWriter final : public cable::SeriesSink {
 public:
  /// `run_group` must outlive the writer.
  SeriesWriter(hdf5::Group& run_group, double output_interval);

  void begin(std::size_t segment_columns, std::size_t node_columns, bool payload,
             std::size_t body_columns) override;
  void sample(const cable::SeriesSample& sample) override;
  /// Writes the rows still buffered and the 1-D series; call once, after the run, before the file closes.
  void finish();

 private:
  /// One 2-D stream and its buffer of whole chunks.
  struct Stream {
    hdf5::MatrixStream dataset;
    std::vector<double> rows;  ///< chunk_rows x columns, filled up to `filled` rows
    std::size_t chunk_rows, filled = 0;
    void push(std::span<const double> row);
    void flush();
  };
  Stream make_stream(const char* name, std::size_t columns, const char* units);

  hdf5::Group& run_group_;
  double output_interval_;
  std::optional<hdf5::Group> group_;
  std::vector<Stream> streams_;  ///< tension, node_positions, then payload_position and body_pose if any
  int payload_stream_ = -1, body_stream_ = -1;  ///< their indices in streams_ (-1: none)
  std::vector<double> time_, top_tension_, line_length_;
};

}  // namespace seacable::io

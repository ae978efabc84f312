// SPDX-License-Identifier: MIT
// A run's time series streamed into the results file.
#include "seacable/io/series_writer.hpp"

#include <algorithm>
#include <utility>

namespace seacable::io {
namespace {

/// About 256 KiB of doubles a chunk: each block of rows is one write straight to the file (direct
/// streams), and the buffers stay small enough that first-touching them costs little (a 600 s run at
/// 0.05 s has 12 001 rows of 153 node columns).
constexpr std::size_t chunk_bytes = 256 * 1024;

}  // namespace

SeriesWriter::SeriesWriter(hdf5::Group& run_group, double output_interval)
    : run_group_(run_group), output_interval_(output_interval) {}

SeriesWriter::Stream SeriesWriter::make_stream(const char* name, std::size_t columns, const char* units) {
  const std::size_t chunk_rows =
      std::max<std::size_t>(1, chunk_bytes / (sizeof(double) * std::max<std::size_t>(1, columns)));
  auto dataset = group_->create_matrix_stream(name, columns,
                                              {.chunk_rows = chunk_rows, .deflate_level = 0, .direct = true});
  dataset.set_attribute("units", units);
  Stream s{std::move(dataset), {}, chunk_rows};
  s.rows.reserve(chunk_rows * columns);
  return s;
}

void SeriesWriter::begin(std::size_t segment_columns, std::size_t node_columns, bool payload,
                         std::size_t body_columns) {
  group_ = run_group_.create_group("time_series");
  group_->set_attribute("output_interval", output_interval_);
  streams_.clear();
  streams_.push_back(make_stream("tension", segment_columns, "N"));
  streams_.push_back(make_stream("node_positions", node_columns, "m"));
  payload_stream_ = body_stream_ = -1;
  if (payload) {
    payload_stream_ = static_cast<int>(streams_.size());
    streams_.push_back(make_stream("payload_position", 3, "m"));
  }
  if (body_columns > 0) {
    body_stream_ = static_cast<int>(streams_.size());
    streams_.push_back(make_stream("body_pose", body_columns, "m, rad"));
  }
}

void SeriesWriter::Stream::push(std::span<const double> row) {
  rows.insert(rows.end(), row.begin(), row.end());
  if (++filled == chunk_rows) flush();
}

void SeriesWriter::Stream::flush() {
  if (filled == 0) return;
  dataset.append(rows);
  rows.clear();  // keeps its capacity: the next block reuses the memory
  filled = 0;
}

void SeriesWriter::sample(const cable::SeriesSample& s) {
  time_.push_back(s.time);
  top_tension_.push_back(s.top_tension);
  line_length_.push_back(s.line_length);
  streams_[0].push(s.tension);
  streams_[1].push(s.node_positions);
  if (payload_stream_ >= 0) streams_[static_cast<std::size_t>(payload_stream_)].push(s.payload_position);
  if (body_stream_ >= 0) streams_[static_cast<std::size_t>(body_stream_)].push(s.body_pose);
}

void SeriesWriter::finish() {
  if (!group_) return;
  for (auto& stream : streams_)
    stream.flush();
  group_->write_dataset("time", time_).set_attribute("units", "s");
  group_->write_dataset("top_tension", top_tension_).set_attribute("units", "N");
  group_->write_dataset("line_length", line_length_).set_attribute("units", "m");
}

}  // namespace seacable::io

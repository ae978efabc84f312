// SPDX-License-Identifier: MIT
// A dataset written in one go (1-D or 2-D numbers, strings, a fixed compound table).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "seacable/io/hdf5/object.hpp"

namespace seacable::io::hdf5 {

/// The shape of a row-major 2-D dataset: `rows` x `cols` values, row after row.
struct Dims2 {
  std::size_t rows = 0;
  std::size_t cols = 0;
};

/// An open dataset. Put its SI unit in a `units` attribute (see docs/results-format.md).
class Dataset : public Object {
 public:
  using Object::Object;
  /// The current extent of each dimension (rows first).
  [[nodiscard]] std::vector<std::uint64_t> dims() const;
};

}  // namespace seacable::io::hdf5

// SPDX-License-Identifier: MIT
// The one exception type of the results-file layer, so that the CLI can catch every output failure at once.
#pragma once

#include <stdexcept>
#include <string>

namespace seacable::io {

/// A results file could not be created, written, flushed or renamed, or the layer was misused (wrong
/// sizes, unsupported shapes). The message names the operation, the object path and the file, and, when
/// HDF5 failed, HDF5's own most specific reason.
class ResultsError : public std::runtime_error {
 public:
  explicit ResultsError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace seacable::io

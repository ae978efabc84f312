// SPDX-License-Identifier: MIT
// Input errors with their place in the file: every message names file, line, key, value and expectation.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace seacable::io {

/// One problem found in an input file, formatted as `file:line: key = value: message`.
struct Diagnostic {
  std::string file;
  std::size_t line = 0;  ///< 1-based; 0 when the problem is with the file as a whole
  std::string key;       ///< key path, e.g. "lines[0].segments"; empty for syntax errors
  std::string value;     ///< the offending value as written; empty when the key is missing
  std::string message;   ///< e.g. "expected an integer >= 1"

  [[nodiscard]] std::string text() const;
};

/// Collects every problem of a file, so that all are reported at once and not only the first.
class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  [[nodiscard]] std::size_t size() const { return items_.size(); }
  /// The problems in file and line order (stable for ties).
  [[nodiscard]] std::vector<Diagnostic> sorted() const;
  /// One line per problem, in file and line order.
  [[nodiscard]] std::string text() const;

 private:
  std::vector<Diagnostic> items_;
};

/// Thrown when an input file is rejected; the program turns it into exit status 2 without writing anything.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics diagnostics);
  [[nodiscard]] const Diagnostics& diagnostics() const noexcept { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

}  // namespace seacable::io

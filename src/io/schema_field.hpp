// SPDX-License-Identifier: MIT
// The pieces a schema is made of: the reading context, value ranges and a key's documentation.
// Private to io: nothing outside the module sees toml++.
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "seacable/io/diagnostics.hpp"

namespace seacable::io::detail {

/// Where values are read from and where problems and key lines go.
struct Context {
  std::string file;
  Diagnostics* diagnostics = nullptr;
  /// Line of every key path read, so that cross-key checks on the finished model can name the line.
  std::unordered_map<std::string, std::size_t>* key_lines = nullptr;

  void error(std::size_t line, std::string key, std::string value, std::string message) const {
    diagnostics->add({file, line, std::move(key), std::move(value), std::move(message)});
  }
  void record(const std::string& key, std::size_t line) const { key_lines->emplace(key, line); }
};

/// An interval of allowed values, each end open, closed or absent.
struct Range {
  std::optional<double> low, high;
  bool low_closed = true, high_closed = true;

  [[nodiscard]] bool contains(double x) const;
  /// e.g. "> 0", ">= 1", "in [0, 1)", "" for no limit.
  [[nodiscard]] std::string text() const;
};

/// The documentation of one key, from which docs/input-format.md is generated.
struct KeyDoc {
  std::string key;           ///< path below the table, e.g. "diameter" or "motion.period"
  std::string type;          ///< "number", "integer", "string", "boolean", "[x, y, z]", ...
  std::string unit;          ///< SI unit, "-" for dimensionless, "deg" for angles
  std::string default_text;  ///< "required", "none", or the default value
  std::string allowed;       ///< the range or the choices
  std::string description;
  std::string example;
};

/// The line of a node, or of its enclosing table when the node is absent.
[[nodiscard]] std::size_t line_of(const toml::node& node);

/// The value as the user wrote it, for messages: numbers in shortest form, strings quoted, arrays inline.
[[nodiscard]] std::string value_text(const toml::node& node);

/// A number for messages and docs, "%.6g".
[[nodiscard]] std::string number_text(double x);

/// A double from a TOML float or integer, or nothing if the node is neither.
[[nodiscard]] std::optional<double> as_real(const toml::node& node);

/// "a.b", "a[3]" style path joins.
[[nodiscard]] std::string join_key(const std::string& prefix, std::string_view key);
[[nodiscard]] std::string index_key(const std::string& prefix, std::size_t i);

}  // namespace seacable::io::detail

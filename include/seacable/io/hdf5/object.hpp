// SPDX-License-Identifier: MIT
// The common base of files, groups and datasets: an open HDF5 object with a path and typed attributes.
#pragma once

#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "seacable/io/hdf5/handle.hpp"
#include "seacable/io/results_error.hpp"

namespace seacable::io::hdf5 {

/// An open object inside a file. It remembers the file name and its own path so that every error can say
/// where it happened. Setting an attribute that exists replaces it.
class Object {
 public:
  /// Adopts an open handle (used by the layer itself).
  Object(Handle handle, std::string file_name, std::string path)
      : handle_(std::move(handle)), file_name_(std::move(file_name)), path_(std::move(path)) {}

  void set_attribute(std::string_view name, double value);
  void set_attribute(std::string_view name, std::int64_t value);
  /// Stored as a variable-length UTF-8 string, so its length is unlimited (an input file fits).
  void set_attribute(std::string_view name, std::string_view value);
  void set_attribute(std::string_view name, const char* value) {
    set_attribute(name, std::string_view(value));
  }
  void set_attribute(std::string_view name, std::span<const double> values);
  /// A 1-D array of variable-length UTF-8 strings, e.g. one unit per column.
  void set_attribute(std::string_view name, std::span<const std::string> values);
  /// Any other integer (int, std::size_t, ...) is stored as int64; values out of its range are refused.
  template <std::integral I>
  requires(!std::same_as<I, std::int64_t> && !std::same_as<I, bool>) void set_attribute(std::string_view name,
                                                                                        I value) {
    if (!std::in_range<std::int64_t>(value)) {
      throw ResultsError("attribute '" + std::string(name) + "' on " + describe() + " does not fit in int64");
    }
    set_attribute(name, static_cast<std::int64_t>(value));
  }

  /// Whether the attribute `name` exists.
  [[nodiscard]] bool has_attribute(std::string_view name) const;
  /// Reads a scalar attribute; throws ResultsError if it is missing or of another kind.
  [[nodiscard]] double double_attribute(std::string_view name) const;
  [[nodiscard]] std::int64_t int_attribute(std::string_view name) const;
  [[nodiscard]] std::string string_attribute(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> strings_attribute(std::string_view name) const;
  [[nodiscard]] std::vector<double> doubles_attribute(std::string_view name) const;

  /// The path inside the file, e.g. "/runs/tension".
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  /// The file on disk that holds this object.
  [[nodiscard]] const std::string& file_name() const noexcept { return file_name_; }
  /// "'<path>' in '<file>'", the object part of every error message.
  [[nodiscard]] std::string describe() const;
  /// The path of a child called `name`.
  [[nodiscard]] std::string child_path(std::string_view name) const;
  /// describe() for a child called `name`, which need not exist yet.
  [[nodiscard]] std::string describe_child(std::string_view name) const;

  /// The open identifier, for the layer's own .cpp files.
  [[nodiscard]] const Handle& handle() const noexcept { return handle_; }

 protected:
  Handle& mutable_handle() noexcept { return handle_; }

 private:
  Handle handle_;
  std::string file_name_;
  std::string path_;
};

}  // namespace seacable::io::hdf5

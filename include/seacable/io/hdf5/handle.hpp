// SPDX-License-Identifier: MIT
// An owning, move-only HDF5 identifier that closes itself with the close function of its kind.
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>

namespace seacable::io::hdf5 {

/// Which H5?close function releases an identifier. HDF5 has one per kind, and calling the wrong one fails.
enum class HandleKind : std::uint8_t { file, group, dataset, attribute, datatype, dataspace, property_list };

/// Owns one HDF5 identifier. The id is an `int64_t` (HDF5's `hid_t`) so that public headers need not
/// include hdf5.h; only the layer's .cpp files can do anything with it.
class Handle {
 public:
  Handle() noexcept = default;
  Handle(std::int64_t id, HandleKind kind) noexcept : id_(id), kind_(kind) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, invalid_id)), kind_(other.kind_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, invalid_id);
      kind_ = other.kind_;
    }
    return *this;
  }
  /// Closes quietly: a destructor cannot report, so code that must know (commit) calls close() first.
  ~Handle() { reset(); }

  [[nodiscard]] std::int64_t id() const noexcept { return id_; }
  [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }
  [[nodiscard]] HandleKind kind() const noexcept { return kind_; }

  /// Closes now; throws ResultsError naming `where` (the object) if HDF5 reports a failure. The handle is
  /// empty afterwards either way.
  void close(std::string_view where);
  /// Closes now and ignores any failure.
  void reset() noexcept;

 private:
  static constexpr std::int64_t invalid_id = -1;
  std::int64_t id_ = invalid_id;
  HandleKind kind_ = HandleKind::property_list;
};

}  // namespace seacable::io::hdf5

// SPDX-License-Identifier: MIT
// Describes a C++ row struct to HDF5 as a compound type, member by member, from member pointers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace seacable::io::hdf5 {

/// The HDF5 type that one struct member maps to.
enum class MemberKind : std::uint8_t {
  float64,
  float32,
  int32,
  int64,
  uint32,
  uint64,
  vlen_string,
  fixed_string
};

/// One field of a compound type: where it sits in the row struct and what it holds.
struct CompoundMember {
  std::string name;
  std::size_t offset = 0;  ///< bytes from the start of the row struct
  MemberKind kind = MemberKind::float64;
  std::size_t size = 0;  ///< bytes in memory; for fixed_string, the array length N of char[N]
  std::string units;     ///< SI unit of the column, "" if none (ids, strings, dimensionless counts)
};

/// The type-erased description that the .cpp turns into HDF5 memory and file types.
class CompoundLayout {
 public:
  explicit CompoundLayout(std::size_t row_size) : row_size_(row_size) {}
  void add(CompoundMember member) { members_.push_back(std::move(member)); }
  [[nodiscard]] std::size_t row_size() const noexcept { return row_size_; }
  [[nodiscard]] std::span<const CompoundMember> members() const noexcept { return members_; }

 private:
  std::size_t row_size_;
  std::vector<CompoundMember> members_;
};

namespace detail {
template <class>
inline constexpr bool unsupported_member = false;

/// Maps a member type to its HDF5 kind; integers by signedness and size, so `long long` works like int64_t.
template <class M>
constexpr std::pair<MemberKind, std::size_t> member_kind() {
  if constexpr (std::is_same_v<M, double>) {
    return {MemberKind::float64, sizeof(M)};
  } else if constexpr (std::is_same_v<M, float>) {
    return {MemberKind::float32, sizeof(M)};
  } else if constexpr (std::is_integral_v<M> && !std::is_same_v<M, bool> && sizeof(M) == 4) {
    return {std::is_signed_v<M> ? MemberKind::int32 : MemberKind::uint32, sizeof(M)};
  } else if constexpr (std::is_integral_v<M> && sizeof(M) == 8) {
    return {std::is_signed_v<M> ? MemberKind::int64 : MemberKind::uint64, sizeof(M)};
  } else if constexpr (std::is_same_v<M, const char*> || std::is_same_v<M, char*>) {
    return {MemberKind::vlen_string, sizeof(M)};
  } else if constexpr (std::is_array_v<M> && std::rank_v<M> == 1 &&
                       std::is_same_v<std::remove_extent_t<M>, char>) {
    return {MemberKind::fixed_string, std::extent_v<M>};
  } else {
    static_assert(unsupported_member<M>,
                  "compound members must be double, float, 32/64-bit integers, const char* or char[N]");
    return {};
  }
}
}  // namespace detail

/// The compound type of a row struct, e.g.
///   auto type = CompoundType<RunRow>{}.add("run_id", &RunRow::run_id).add("wall_time", &RunRow::wall_time,
///   "s");
/// Rows are written straight from memory, hence the struct must be trivially copyable and standard layout.
/// A `const char*` member is a variable-length UTF-8 string (a null pointer is written as ""); a char[N]
/// member is a fixed-length, zero-padded string of at most N bytes.
template <class Row>
class CompoundType {
  static_assert(std::is_trivially_copyable_v<Row> && std::is_standard_layout_v<Row>,
                "a compound row must be a plain struct (trivially copyable, standard layout)");
  static_assert(std::is_default_constructible_v<Row>, "a compound row must be default constructible");

 public:
  CompoundType() : layout_(sizeof(Row)) {}

  /// Adds the member `name` stored at `member`; `units` is its SI unit ("" if none).
  template <class M>
  CompoundType& add(std::string_view name, M Row::*member, std::string_view units = {}) {
    const auto [kind, size] = detail::member_kind<M>();
    // The offset comes from a real object because offsetof does not accept a member pointer.
    const Row probe{};
    const auto offset =
        static_cast<std::size_t>(reinterpret_cast<const std::byte*>(std::addressof(probe.*member)) -
                                 reinterpret_cast<const std::byte*>(std::addressof(probe)));
    layout_.add(CompoundMember{std::string(name), offset, kind, size, std::string(units)});
    return *this;
  }

  /// Adds every member of `inner`, the type of the struct stored at `member`, as columns of this row,
  /// named `prefix` + the inner name: a run row embeds the run metrics without repeating their columns.
  template <class M>
  CompoundType& embed(M Row::*member, const CompoundType<M>& inner, std::string_view prefix = {}) {
    const Row probe{};
    const auto base =
        static_cast<std::size_t>(reinterpret_cast<const std::byte*>(std::addressof(probe.*member)) -
                                 reinterpret_cast<const std::byte*>(std::addressof(probe)));
    for (const auto& m : inner.layout().members()) {
      CompoundMember copy = m;
      copy.name = std::string(prefix) + m.name;
      copy.offset += base;
      layout_.add(std::move(copy));
    }
    return *this;
  }

  /// embed() for each element k of an array member, its columns named `prefix` + (k + 1) + "_" + the inner
  /// name: the run metrics of each of the first lines, "line_1_max_tension".
  template <class M, std::size_t N>
  CompoundType& embed_each(std::array<M, N> Row::*member, const CompoundType<M>& inner,
                           std::string_view prefix) {
    const Row probe{};
    for (std::size_t k = 0; k < N; ++k) {
      const auto base =
          static_cast<std::size_t>(reinterpret_cast<const std::byte*>(std::addressof((probe.*member)[k])) -
                                   reinterpret_cast<const std::byte*>(std::addressof(probe)));
      for (const auto& m : inner.layout().members()) {
        CompoundMember copy = m;
        copy.name = std::string(prefix) + std::to_string(k + 1) + "_" + m.name;
        copy.offset += base;
        layout_.add(std::move(copy));
      }
    }
    return *this;
  }

  [[nodiscard]] const CompoundLayout& layout() const noexcept { return layout_; }

 private:
  CompoundLayout layout_;
};

}  // namespace seacable::io::hdf5

// SPDX-License-Identifier: MIT
// Private glue between the RAII layer and the HDF5 C API: error reporting and owned-id helpers.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "seacable/io/hdf5/appendable.hpp"
#include "seacable/io/hdf5/compound.hpp"
#include "seacable/io/hdf5/handle.hpp"
#include "seacable/io/hdf5/object.hpp"

namespace seacable::io::hdf5::detail {

// Handle stores an int64_t so that public headers need no hdf5.h; that is only sound while hid_t is int64_t.
static_assert(std::is_same_v<hid_t, std::int64_t>,
              "seacable's HDF5 layer requires hid_t == int64_t (HDF5 >= 1.10)");

/// Turns off HDF5's automatic printing of its error stack for the calling thread (the stack is per thread
/// in a thread-safe HDF5); our exceptions carry the reason instead. Cheap after the first call.
void silence_error_printing() noexcept;

/// Throws ResultsError "cannot <what> <where>: <HDF5's most specific reason>", then clears the error stack.
[[noreturn]] void fail(std::string_view what, std::string_view where);

/// Checks an HDF5 status (negative means failure).
inline void check(herr_t status, std::string_view what, std::string_view where) {
  if (status < 0) fail(what, where);
}

/// Takes ownership of a freshly returned id, or throws if HDF5 returned a failure.
inline Handle own(hid_t id, HandleKind kind, std::string_view what, std::string_view where) {
  if (id < 0) fail(what, where);
  return Handle(id, kind);
}

/// A simple dataspace of the given extents, all fixed.
Handle simple_space(std::initializer_list<hsize_t> dims, std::string_view where);

/// A variable-length UTF-8 string type (HDF5 and h5py's usual string for text of any length).
Handle vlen_string_type(std::string_view where);

/// A dataset creation property list with object time stamps off, so that two runs of the same study give
/// the same bytes for the same data.
Handle dataset_creation_plist(std::string_view where);

/// Creates the contiguous dataset `name` under `parent` and writes all of `data` (skipped when empty).
Handle write_new_dataset(const Object& parent, std::string_view name, hid_t file_type, hid_t memory_type,
                         const Handle& space, const void* data);

/// Creates an empty chunked dataset `name` under `parent` whose first dimension is unlimited: 1-D when
/// `columns` is 0, else 2-D with `columns` fixed columns.
Handle create_extendible_dataset(const Object& parent, std::string_view name, hid_t file_type,
                                 std::size_t columns, const StreamOptions& options);

/// The HDF5 type of one compound member.
Handle member_type(const CompoundMember& member, std::string_view where);
/// The row struct as it lies in memory, padding included.
Handle memory_type(const CompoundLayout& layout, std::string_view where);
/// The same fields packed, as stored in the file.
Handle file_type(const Handle& memory, std::string_view where);
/// One SI unit per column, or none when no column has one.
std::vector<std::string> column_units(const CompoundLayout& layout);
/// Refuses a compound type without members.
void check_layout(const CompoundLayout& layout, std::string_view where);

}  // namespace seacable::io::hdf5::detail

// SPDX-License-Identifier: MIT
// HDF5 error reporting as ResultsError, and the small owned-id helpers the layer shares.
#include "detail.hpp"

#include <string>
#include <vector>

#include "seacable/io/results_error.hpp"

namespace seacable::io::hdf5::detail {
namespace {

// H5E_WALK_UPWARD starts at the innermost frame, where HDF5 states the concrete cause
// ("object 'x' doesn't exist", "errno = 2, ... No such file or directory"); the outer frames only repeat
// which API call failed, which our own message already says.
herr_t keep_innermost(unsigned n, const H5E_error2_t* error, void* client) noexcept {
  if (n == 0 && error != nullptr && error->desc != nullptr) *static_cast<std::string*>(client) = error->desc;
  return 0;
}

}  // namespace

void silence_error_printing() noexcept {
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}

void fail(std::string_view what, std::string_view where) {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &reason);
  H5Eclear2(H5E_DEFAULT);
  std::string message = "cannot ";
  message.append(what).append(" ").append(where);
  if (!reason.empty()) message.append(": ").append(reason);
  throw ResultsError(message);
}

Handle simple_space(std::initializer_list<hsize_t> dims, std::string_view where) {
  const std::vector<hsize_t> extents(dims);
  return own(H5Screate_simple(static_cast<int>(extents.size()), extents.data(), nullptr),
             HandleKind::dataspace, "create dataspace for", where);
}

Handle vlen_string_type(std::string_view where) {
  Handle type = own(H5Tcopy(H5T_C_S1), HandleKind::datatype, "create string type for", where);
  check(H5Tset_size(type.id(), H5T_VARIABLE), "create string type for", where);
  check(H5Tset_cset(type.id(), H5T_CSET_UTF8), "create string type for", where);
  return type;
}

Handle dataset_creation_plist(std::string_view where) {
  Handle plist =
      own(H5Pcreate(H5P_DATASET_CREATE), HandleKind::property_list, "create dataset properties for", where);
  check(H5Pset_obj_track_times(plist.id(), 0), "create dataset properties for", where);
  return plist;
}

}  // namespace seacable::io::hdf5::detail

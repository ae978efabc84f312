// SPDX-License-Identifier: MIT
// Closing an HDF5 identifier with the function that matches its kind.
#include "seacable/io/hdf5/handle.hpp"

#include "detail.hpp"

namespace seacable::io::hdf5 {
namespace {

herr_t close_id(hid_t id, HandleKind kind) noexcept {
  switch (kind) {
    case HandleKind::file:
      return H5Fclose(id);
    case HandleKind::group:
      return H5Gclose(id);
    case HandleKind::dataset:
      return H5Dclose(id);
    case HandleKind::attribute:
      return H5Aclose(id);
    case HandleKind::datatype:
      return H5Tclose(id);
    case HandleKind::dataspace:
      return H5Sclose(id);
    case HandleKind::property_list:
      return H5Pclose(id);
  }
  return -1;
}

}  // namespace

void Handle::close(std::string_view where) {
  if (!valid()) return;
  detail::silence_error_printing();
  const auto id = std::exchange(id_, invalid_id);
  detail::check(close_id(id, kind_), "close", where);
}

void Handle::reset() noexcept {
  if (!valid()) return;
  detail::silence_error_printing();
  if (close_id(std::exchange(id_, invalid_id), kind_) < 0) H5Eclear2(H5E_DEFAULT);
}

}  // namespace seacable::io::hdf5

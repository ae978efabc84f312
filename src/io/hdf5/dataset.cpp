// SPDX-License-Identifier: MIT
// Queries on an open dataset.
#include "seacable/io/hdf5/dataset.hpp"

#include "detail.hpp"

namespace seacable::io::hdf5 {

std::vector<std::uint64_t> Dataset::dims() const {
  detail::silence_error_printing();
  const std::string where = describe();
  const Handle space =
      detail::own(H5Dget_space(handle().id()), HandleKind::dataspace, "get the shape of", where);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) detail::fail("get the shape of", where);
  std::vector<hsize_t> extents(static_cast<std::size_t>(rank));
  detail::check(H5Sget_simple_extent_dims(space.id(), extents.data(), nullptr), "get the shape of", where);
  return {extents.begin(), extents.end()};
}

}  // namespace seacable::io::hdf5

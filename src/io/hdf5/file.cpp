// SPDX-License-Identifier: MIT
// Creating, flushing and closing an HDF5 file.
#include "seacable/io/hdf5/file.hpp"

#include "detail.hpp"

namespace seacable::io::hdf5 {

File File::create(const std::filesystem::path& path) {
  detail::silence_error_printing();
  const std::string name = path.string();
  const std::string where = "'" + name + "'";
  const Handle access = detail::own(H5Pcreate(H5P_FILE_ACCESS), HandleKind::property_list,
                                    "create file access properties for", where);
  // Weak close: closing the file while a Table is still alive must not invalidate the Table's id.
  detail::check(H5Pset_fclose_degree(access.id(), H5F_CLOSE_WEAK), "set the close degree of", where);
  Handle file = detail::own(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id()),
                            HandleKind::file, "create file", where);
  return File(std::move(file), name);
}

File File::open(const std::filesystem::path& path, Access access) {
  detail::silence_error_printing();
  const std::string name = path.string();
  const std::string where = "'" + name + "'";
  const Handle plist = detail::own(H5Pcreate(H5P_FILE_ACCESS), HandleKind::property_list,
                                   "create file access properties for", where);
  detail::check(H5Pset_fclose_degree(plist.id(), H5F_CLOSE_WEAK), "set the close degree of", where);
  const unsigned flags = access == Access::read_only ? H5F_ACC_RDONLY : H5F_ACC_RDWR;
  Handle file = detail::own(H5Fopen(name.c_str(), flags, plist.id()), HandleKind::file, "open file", where);
  return File(std::move(file), name);
}

void File::flush() {
  detail::silence_error_printing();
  detail::check(H5Fflush(handle().id(), H5F_SCOPE_GLOBAL), "flush file", "'" + file_name() + "'");
}

void File::close() {
  if (!is_open()) return;
  flush();
  mutable_handle().close("'" + file_name() + "'");
}

}  // namespace seacable::io::hdf5

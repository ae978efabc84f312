// SPDX-License-Identifier: MIT
// Chunked, extendible datasets: creation with chunking and compression, and appending rows at the end.
#include "seacable/io/hdf5/appendable.hpp"

#include <string>
#include <vector>

#include "detail.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/hdf5/matrix_stream.hpp"

namespace seacable::io::hdf5 {
namespace {

void check_options(const StreamOptions& options, std::string_view where) {
  if (options.chunk_rows < 1) {
    throw ResultsError("cannot create streamed dataset " + std::string(where) + ": chunk_rows must be >= 1");
  }
  if (options.deflate_level < 0 || options.deflate_level > 9) {
    throw ResultsError("cannot create streamed dataset " + std::string(where) + ": deflate_level " +
                       std::to_string(options.deflate_level) + " is outside 0..9");
  }
}

}  // namespace

namespace detail {

Handle create_extendible_dataset(const Object& parent, std::string_view name, hid_t file_type,
                                 std::size_t columns, const StreamOptions& options) {
  silence_error_printing();
  const std::string where = parent.describe_child(name);
  check_options(options, where);
  const bool matrix = columns > 0;
  const std::vector<hsize_t> start = matrix ? std::vector<hsize_t>{0, columns} : std::vector<hsize_t>{0};
  const std::vector<hsize_t> most =
      matrix ? std::vector<hsize_t>{H5S_UNLIMITED, columns} : std::vector<hsize_t>{H5S_UNLIMITED};
  const std::vector<hsize_t> chunk =
      matrix ? std::vector<hsize_t>{options.chunk_rows, columns} : std::vector<hsize_t>{options.chunk_rows};
  const Handle space = own(H5Screate_simple(static_cast<int>(start.size()), start.data(), most.data()),
                           HandleKind::dataspace, "create dataspace for", where);
  const Handle plist = dataset_creation_plist(where);
  check(H5Pset_chunk(plist.id(), static_cast<int>(chunk.size()), chunk.data()), "set the chunk size of",
        where);
  if (options.deflate_level > 0) {
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) {
      throw ResultsError("cannot compress " + where + ": this HDF5 library has no deflate filter");
    }
    check(H5Pset_shuffle(plist.id()), "set the shuffle filter of", where);
    check(H5Pset_deflate(plist.id(), static_cast<unsigned>(options.deflate_level)), "set compression of",
          where);
  }
  const Handle access = own(H5Pcreate(H5P_DATASET_ACCESS), HandleKind::property_list,
                            "create dataset access properties for", where);
  if (options.direct && options.deflate_level == 0) {
    // HDF5 writes a chunk directly (no cache buffer to fill and copy into) only when the chunk is larger
    // than the cache and no fill value is due: a zero-byte cache for this handle and no fill make it so.
    check(H5Pset_fill_time(plist.id(), H5D_FILL_TIME_NEVER), "set the fill time of", where);
    check(H5Pset_chunk_cache(access.id(), H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0, H5D_CHUNK_CACHE_W0_DEFAULT),
          "set the chunk cache of", where);
  }
  const std::string dataset_name(name);
  return own(H5Dcreate2(parent.handle().id(), dataset_name.c_str(), file_type, space.id(), H5P_DEFAULT,
                        plist.id(), access.id()),
             HandleKind::dataset, "create dataset", where);
}

}  // namespace detail

void AppendableDataset::append_rows(const void* data, std::size_t n_rows) {
  if (n_rows == 0) return;
  detail::silence_error_printing();
  const std::string where = describe();
  if (data == nullptr) throw ResultsError("cannot append to " + where + ": no data");
  const bool matrix = columns_ > 0;
  const hsize_t first = rows_;
  const hsize_t count = n_rows;
  const std::vector<hsize_t> extent =
      matrix ? std::vector<hsize_t>{first + count, columns_} : std::vector<hsize_t>{first + count};
  const std::vector<hsize_t> offset = matrix ? std::vector<hsize_t>{first, 0} : std::vector<hsize_t>{first};
  const std::vector<hsize_t> block =
      matrix ? std::vector<hsize_t>{count, columns_} : std::vector<hsize_t>{count};
  const hid_t dataset = handle().id();
  detail::check(H5Dset_extent(dataset, extent.data()), "extend", where);
  const Handle file_space = detail::own(H5Dget_space(dataset), HandleKind::dataspace, "append to", where);
  detail::check(
      H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, offset.data(), nullptr, block.data(), nullptr),
      "select the new rows of", where);
  const Handle memory_space =
      detail::own(H5Screate_simple(static_cast<int>(block.size()), block.data(), nullptr),
                  HandleKind::dataspace, "append to", where);
  detail::check(H5Dwrite(dataset, memory_type_.id(), memory_space.id(), file_space.id(), H5P_DEFAULT, data),
                "append rows to", where);
  rows_ = first + count;
}

MatrixStream Group::create_matrix_stream(std::string_view name, std::size_t columns,
                                         const StreamOptions& options) {
  detail::silence_error_printing();
  const std::string where = describe_child(name);
  if (columns == 0)
    throw ResultsError("cannot create streamed dataset " + where + ": it needs at least one column");
  Handle memory = detail::own(H5Tcopy(H5T_NATIVE_DOUBLE), HandleKind::datatype, "create the type of", where);
  AppendableDataset dataset(detail::create_extendible_dataset(*this, name, H5T_IEEE_F64LE, columns, options),
                            std::move(memory), columns, file_name(), child_path(name));
  return MatrixStream(std::move(dataset), columns);
}

void MatrixStream::append(std::span<const double> values) {
  if (values.size() % columns_ != 0) {
    throw ResultsError("cannot append to " + describe() + ": " + std::to_string(values.size()) +
                       " values are not whole rows of " + std::to_string(columns_));
  }
  append_rows(values.data(), values.size() / columns_);
}

}  // namespace seacable::io::hdf5

// SPDX-License-Identifier: MIT
// An HDF5 file opened for writing; it is also its root group.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include "seacable/io/hdf5/group.hpp"

namespace seacable::io::hdf5 {

/// A results file on disk. Attributes set on the File go on its root group "/".
class File : public Group {
 public:
  /// Creates `path`, replacing any file of that name (the directory must exist).
  static File create(const std::filesystem::path& path);
  /// Opens an existing file, to read only or to read and write (a study resumed from its .partial file).
  enum class Access { read_only, read_write };
  static File open(const std::filesystem::path& path, Access access);

  /// Pushes everything written so far to the operating system, so that it survives a crash of this process.
  void flush();
  /// Flushes and closes, reporting failure. Objects still open keep the file open until they are
  /// destroyed (HDF5's "weak" close), but all data written before close() is already flushed.
  void close();
  [[nodiscard]] bool is_open() const noexcept { return handle().valid(); }

 private:
  File(Handle handle, std::string file_name) : Group(std::move(handle), std::move(file_name), "/") {}
};

}  // namespace seacable::io::hdf5

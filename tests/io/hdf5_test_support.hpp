// SPDX-License-Identifier: MIT
// Test helpers for the results-file layer: a scratch directory, and readers written directly against the
// HDF5 C API, so that the tests check the files themselves rather than the layer against itself.
#pragma once

#include <hdf5.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace seacable_test {

/// A fresh directory under the system temp directory, removed with everything in it at scope exit.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    std::random_device entropy;
    const auto name = "seacable-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
                      std::to_string(entropy());
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// An hid_t closed with the given function at scope exit; throws if HDF5 returned a failure.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error("HDF5 call failed in a test reader");
  }
  Id(Id&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id& operator=(Id&&) = delete;
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  operator hid_t() const { return id_; }  // NOLINT: used exactly like the raw id

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

inline Id open_file(const std::filesystem::path& path) {
  return {H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
}
inline Id open_dataset(hid_t file, const char* path) {
  return {H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
}
inline Id open_attribute(hid_t object, const char* name) {
  return {H5Aopen(object, name, H5P_DEFAULT), H5Aclose};
}

inline Id vlen_string_type() {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

inline std::vector<hsize_t> dims_of(hid_t dataset) {
  const Id space(H5Dget_space(dataset), H5Sclose);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

inline std::vector<hsize_t> max_dims_of(hid_t dataset) {
  const Id space(H5Dget_space(dataset), H5Sclose);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  std::vector<hsize_t> max_dims(dims.size());
  H5Sget_simple_extent_dims(space, dims.data(), max_dims.data());
  return max_dims;
}

template <class T>
std::vector<T> read_numbers(hid_t file, const char* path, hid_t memory_type) {
  const Id dataset = open_dataset(file, path);
  const Id space(H5Dget_space(dataset), H5Sclose);
  std::vector<T> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!values.empty() && H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw std::runtime_error(std::string("cannot read ") + path);
  }
  return values;
}

inline std::vector<std::string> read_strings(hid_t file, const char* path) {
  const Id dataset = open_dataset(file, path);
  const Id space(H5Dget_space(dataset), H5Sclose);
  const Id type = vlen_string_type();
  std::vector<char*> raw(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (raw.empty()) return {};
  H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data());
  std::vector<std::string> values(raw.begin(), raw.end());
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
  return values;
}

inline bool has_attribute(hid_t object, const char* name) {
  return H5Aexists(object, name) > 0;
}

inline H5T_class_t attribute_class(hid_t object, const char* name) {
  const Id attribute = open_attribute(object, name);
  const Id type(H5Aget_type(attribute), H5Tclose);
  return H5Tget_class(type);
}

inline std::string read_string_attribute(hid_t object, const char* name) {
  const Id attribute = open_attribute(object, name);
  const Id type = vlen_string_type();
  char* raw = nullptr;
  H5Aread(attribute, type, &raw);
  std::string value = raw == nullptr ? "" : raw;
  H5free_memory(raw);
  return value;
}

inline std::vector<std::string> read_string_array_attribute(hid_t object, const char* name) {
  const Id attribute = open_attribute(object, name);
  const Id space(H5Aget_space(attribute), H5Sclose);
  const Id type = vlen_string_type();
  std::vector<char*> raw(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (raw.empty()) return {};
  H5Aread(attribute, type, raw.data());
  std::vector<std::string> values(raw.begin(), raw.end());
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
  return values;
}

template <class T>
std::vector<T> read_number_attribute(hid_t object, const char* name, hid_t memory_type) {
  const Id attribute = open_attribute(object, name);
  const Id space(H5Aget_space(attribute), H5Sclose);
  std::vector<T> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!values.empty()) H5Aread(attribute, memory_type, values.data());
  return values;
}

inline double read_double_attribute(hid_t object, const char* name) {
  return read_number_attribute<double>(object, name, H5T_NATIVE_DOUBLE).at(0);
}
inline std::int64_t read_int64_attribute(hid_t object, const char* name) {
  return read_number_attribute<std::int64_t>(object, name, H5T_NATIVE_INT64).at(0);
}

}  // namespace seacable_test

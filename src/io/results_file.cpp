// SPDX-License-Identifier: MIT
// The .partial-then-rename life cycle of a results file and its provenance attributes.
#include "seacable/io/results_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "seacable/build_info.hpp"

namespace seacable::io {
namespace {

void check_provenance(const Provenance& provenance, const std::filesystem::path& path) {
  if (provenance.mpi_ranks < 1 || provenance.threads < 1) {
    throw ResultsError("cannot create results file '" + path.string() + "': mpi_ranks (" +
                       std::to_string(provenance.mpi_ranks) + ") and threads (" +
                       std::to_string(provenance.threads) + ") must be >= 1");
  }
}

void write_provenance(hdf5::File& file, const Provenance& provenance) {
  file.set_attribute("format", ResultsFile::format_name);
  file.set_attribute("format_version", ResultsFile::format_version);
  file.set_attribute("seacable_version", seacable::version());
  file.set_attribute("git_describe", seacable::git_describe());
  file.set_attribute("input_file", provenance.input_path);
  file.set_attribute("input_text", provenance.input_text);
  file.set_attribute("command_line", provenance.command_line);
  file.set_attribute("host", provenance.host.empty() ? host_name() : provenance.host);
  file.set_attribute("start_time_utc",
                     provenance.start_time_utc.empty() ? utc_now_iso8601() : provenance.start_time_utc);
  file.set_attribute("mpi_ranks", provenance.mpi_ranks);
  file.set_attribute("threads", provenance.threads);
}

// rename() is atomic for the name, but without fsync a power cut can leave the new name pointing at data
// that never reached the disk; so sync the file before the rename and its directory after.
void sync_path(const std::filesystem::path& path, int flags, bool required) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  const int error = errno;
  if (fd >= 0) ::close(fd);
  if (!ok && required) {
    throw ResultsError("cannot sync '" + path.string() + "' to disk: " + std::strerror(error));
  }
}

}  // namespace

std::filesystem::path ResultsFile::partial_path_for(const std::filesystem::path& final_path) {
  std::filesystem::path partial = final_path;
  partial += ".partial";
  return partial;
}

std::filesystem::path ResultsFile::staged_path_for(const std::filesystem::path& final_path) {
  std::filesystem::path staged = partial_path_for(final_path);
  staged += ".new";
  return staged;
}

ResultsFile::ResultsFile(std::filesystem::path final_path, const Provenance& provenance)
    : final_path_(std::move(final_path)),
      partial_path_(partial_path_for(final_path_)),
      disk_path_(partial_path_) {
  if (final_path_.filename().empty()) {
    throw ResultsError("cannot create results file '" + final_path_.string() + "': the path names no file");
  }
  check_provenance(provenance, final_path_);
  file_.emplace(hdf5::File::create(disk_path_));
  write_provenance(*file_, provenance);
  file_->flush();
}

ResultsFile::ResultsFile(std::filesystem::path final_path, const Provenance& provenance, Staged)
    : final_path_(std::move(final_path)),
      partial_path_(partial_path_for(final_path_)),
      disk_path_(staged_path_for(final_path_)) {
  if (final_path_.filename().empty()) {
    throw ResultsError("cannot create results file '" + final_path_.string() + "': the path names no file");
  }
  check_provenance(provenance, final_path_);
  file_.emplace(hdf5::File::create(disk_path_));
  write_provenance(*file_, provenance);
}

void ResultsFile::publish() {
  if (disk_path_ == partial_path_) return;
  root().flush();
  sync_path(disk_path_, O_RDONLY, true);
  std::error_code error;
  std::filesystem::rename(disk_path_, partial_path_, error);  // the open file follows its name
  if (error) {
    throw ResultsError("cannot rename '" + disk_path_.string() + "' to '" + partial_path_.string() +
                       "': " + error.message());
  }
  disk_path_ = partial_path_;
}

ResultsFile ResultsFile::reopen(std::filesystem::path final_path) {
  ResultsFile results;
  results.final_path_ = std::move(final_path);
  results.partial_path_ = partial_path_for(results.final_path_);
  results.disk_path_ = results.partial_path_;
  results.file_.emplace(hdf5::File::open(results.partial_path_, hdf5::File::Access::read_write));
  return results;
}

hdf5::File& ResultsFile::root() {
  if (committed_ || !file_) {
    throw ResultsError("results file '" + final_path_.string() +
                       "' is closed (committed, or a commit failed)");
  }
  return *file_;
}

void ResultsFile::flush() {
  root().flush();
}

void ResultsFile::commit() {
  hdf5::File& file = root();
  file.set_attribute("end_time_utc", utc_now_iso8601());
  file.close();
  file_.reset();
  sync_path(disk_path_, O_RDONLY, true);
  std::error_code error;
  std::filesystem::rename(disk_path_, final_path_, error);
  if (error) {
    throw ResultsError("cannot rename '" + disk_path_.string() + "' to '" + final_path_.string() +
                       "': " + error.message());
  }
  const std::filesystem::path directory = final_path_.parent_path().empty() ? "." : final_path_.parent_path();
  sync_path(directory, O_RDONLY | O_DIRECTORY, false);  // some file systems refuse to sync a directory
  committed_ = true;
}

}  // namespace seacable::io

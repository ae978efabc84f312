// SPDX-License-Identifier: MIT
// NAME.journal: a header (magic, digest, row size), then run rows as raw bytes. A plain append-only file
// rather than an HDF5 table because each round adds rows of unknown number: extending an HDF5 dataset
// changes the file's metadata, which a kill in the middle can leave unreadable; a torn append here only
// loses its last, partial row.
#include "seacable/io/envelope_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstring>

#include "seacable/io/results_error.hpp"

namespace seacable::io {
namespace {

constexpr std::array<char, 8> magic{'S', 'C', 'E', 'N', 'V', 'J', '0', '1'};
constexpr std::size_t digest_size = 16;
constexpr std::size_t header_size = magic.size() + digest_size + sizeof(std::uint64_t);

void write_all(int fd, const void* data, std::size_t n, const std::filesystem::path& path) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0) throw ResultsError("cannot write '" + path.string() + "': " + std::strerror(errno));
    p += k, n -= static_cast<std::size_t>(k);
  }
}

std::string fixed_digest(const std::string& digest) {
  std::string d = digest.substr(0, digest_size);
  d.resize(digest_size, ' ');
  return d;
}

}  // namespace

std::filesystem::path EnvelopeJournal::path_for(const std::filesystem::path& output) {
  return output.string() + ".journal";
}

EnvelopeJournal::EnvelopeJournal(const std::filesystem::path& output, const std::string& digest, bool resume)
    : path_(path_for(output)) {
  const std::string d = fixed_digest(digest);
  if (resume && std::filesystem::exists(path_)) {
    fd_ = ::open(path_.c_str(), O_RDWR);
    if (fd_ < 0) throw ResultsError("cannot open '" + path_.string() + "': " + std::strerror(errno));
    std::array<char, header_size> header{};
    const bool whole = ::read(fd_, header.data(), header.size()) == static_cast<ssize_t>(header.size());
    std::uint64_t row_size = 0;
    std::memcpy(&row_size, header.data() + magic.size() + digest_size, sizeof row_size);
    if (!whole || std::memcmp(header.data(), magic.data(), magic.size()) != 0 ||
        row_size != sizeof(study::RunRow))
      throw ResultsError("cannot resume from '" + path_.string() +
                         "': not an envelope journal of this program; remove it to start afresh");
    if (std::string(header.data() + magic.size(), digest_size) != d)
      throw ResultsError("cannot resume from '" + path_.string() +
                         "': it was written by another study (the input changed since); run without --resume "
                         "to start afresh");
    study::RunRow row;
    while (::read(fd_, &row, sizeof row) == static_cast<ssize_t>(sizeof row))
      recovered_.push_back(row);
    // A torn last row is cut off, so that appends continue on a row boundary.
    const auto end = static_cast<off_t>(header_size + recovered_.size() * sizeof(study::RunRow));
    if (::ftruncate(fd_, end) != 0 || ::lseek(fd_, end, SEEK_SET) != end)
      throw ResultsError("cannot truncate '" + path_.string() + "': " + std::strerror(errno));
    return;
  }
  // The header is written under another name and the file renamed once it is whole: a kill in the middle
  // of the header would otherwise leave a journal that --resume must refuse.
  const std::filesystem::path staged = path_.string() + ".new";
  fd_ = ::open(staged.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0644);
  if (fd_ < 0) throw ResultsError("cannot create '" + staged.string() + "': " + std::strerror(errno));
  const std::uint64_t row_size = sizeof(study::RunRow);
  std::array<char, header_size> header{};
  std::memcpy(header.data(), magic.data(), magic.size());
  std::memcpy(header.data() + magic.size(), d.data(), digest_size);
  std::memcpy(header.data() + magic.size() + digest_size, &row_size, sizeof row_size);
  write_all(fd_, header.data(), header.size(), staged);
  ::fsync(fd_);
  if (::rename(staged.c_str(), path_.c_str()) != 0)
    throw ResultsError("cannot rename '" + staged.string() + "' to '" + path_.string() +
                       "': " + std::strerror(errno));
}

EnvelopeJournal::~EnvelopeJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void EnvelopeJournal::append(std::span<const study::RunRow> rows) {
  if (rows.empty()) return;
  write_all(fd_, rows.data(), rows.size_bytes(), path_);
  ::fsync(fd_);
}

void EnvelopeJournal::remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::filesystem::remove(path_);
}

}  // namespace seacable::io

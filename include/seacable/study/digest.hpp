// SPDX-License-Identifier: MIT
// A 64-bit FNV-1a digest of raw bytes: not cryptographic. The study driver uses it to guard against
// resuming another study's file, and the MPI checks to compare what ranks computed bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>

namespace seacable::study {

class Digest {
 public:
  void mix(const void* data, std::size_t n) noexcept {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i)
      value_ = (value_ ^ p[i]) * prime;
  }
  [[nodiscard]] std::uint64_t value() const noexcept { return value_; }

 private:
  static constexpr std::uint64_t prime = 1099511628211ULL;
  std::uint64_t value_ = 1469598103934665603ULL;  // the FNV-1a offset basis
};

}  // namespace seacable::study

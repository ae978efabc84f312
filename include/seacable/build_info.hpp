// SPDX-License-Identifier: MIT
// The identity of this build, recorded in every results file.
#pragma once

#include <string_view>

namespace seacable {

/// The seacable release version, e.g. "0.1.0".
std::string_view version() noexcept;
/// `git describe --always --dirty --tags` of the source tree at build time, or "unknown" outside git.
std::string_view git_describe() noexcept;

}  // namespace seacable

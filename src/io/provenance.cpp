// SPDX-License-Identifier: MIT
// Capturing provenance: UTC time stamps, host name and a shell-quoted command line.
#include "seacable/io/provenance.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <ctime>
#include <string_view>

namespace seacable::io {
namespace {

bool is_shell_safe(std::string_view argument) {
  if (argument.empty()) return false;
  for (const char c : argument) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      std::string_view("@%+=:,./_-").find(c) != std::string_view::npos;
    if (!safe) return false;
  }
  return true;
}

// Inside single quotes a shell takes every character literally except the quote itself, which has to
// leave the quotes, be escaped, and re-enter: ' -> '\''.
std::string shell_quote(std::string_view argument) {
  if (is_shell_safe(argument)) return std::string(argument);
  std::string quoted = "'";
  for (const char c : argument) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  quoted += '\'';
  return quoted;
}

}  // namespace

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);  // the reentrant form: the scheduler's threads may call this concurrently
  std::array<char, 32> text{};
  const std::size_t length = std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(text.data(), length);
}

std::string host_name() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0 || name[0] == '\0') return "unknown";
  return std::string(name.data());  // the last byte stays '\0' even if the name was truncated
}

std::string join_command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) line += ' ';
    line += shell_quote(argv[i] == nullptr ? "" : argv[i]);
  }
  return line;
}

}  // namespace seacable::io

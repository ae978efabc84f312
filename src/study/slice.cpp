// SPDX-License-Identifier: MIT
// Parsing a plan slice "K/N".
#include "seacable/study/slice.hpp"

#include <charconv>

namespace seacable::study {

std::optional<Slice> parse_slice(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const auto integer = [](std::string_view s) -> std::optional<std::int64_t> {
    std::int64_t v = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || error != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
  };
  const auto k = integer(text.substr(0, slash)), n = integer(text.substr(slash + 1));
  if (!k || !n || *k < 1 || *k > *n || *n > 1000000) return std::nullopt;
  return Slice{*k, *n};
}

}  // namespace seacable::study

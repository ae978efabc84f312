// SPDX-License-Identifier: MIT
// Ranges, value text and key paths for the input schema.
#include "schema_field.hpp"

#include <cmath>
#include <cstdio>

namespace seacable::io::detail {

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  if (low && (low_closed ? x < *low : x <= *low)) return false;
  if (high && (high_closed ? x > *high : x >= *high)) return false;
  return true;
}

std::string Range::text() const {
  if (low && high)
    return std::string("in ") + (low_closed ? "[" : "(") + number_text(*low) + ", " + number_text(*high) +
           (high_closed ? "]" : ")");
  if (low) return (low_closed ? ">= " : "> ") + number_text(*low);
  if (high) return (high_closed ? "<= " : "< ") + number_text(*high);
  return "";
}

std::size_t line_of(const toml::node& node) {
  return node.source().begin.line;
}

std::string number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

std::string value_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return number_text(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_table()) return "a table";
  if (const auto* a = node.as_array()) {
    if (a->is_array_of_tables()) return "an array of tables";
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i)
      out += (i ? ", " : "") + value_text(*a->get(i));
    return out + "]";
  }
  return "a date or time";
}

std::optional<double> as_real(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

std::string join_key(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::string index_key(const std::string& prefix, std::size_t i) {
  return prefix + "[" + std::to_string(i) + "]";
}

}  // namespace seacable::io::detail

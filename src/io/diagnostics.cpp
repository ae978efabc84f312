// SPDX-License-Identifier: MIT
// Formatting and ordering of input diagnostics.
#include "seacable/io/diagnostics.hpp"

#include <algorithm>

namespace seacable::io {

std::string Diagnostic::text() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) {
    out += key;
    if (!value.empty()) out += " = " + value;
    out += ": ";
  }
  return out + message;
}

std::vector<Diagnostic> Diagnostics::sorted() const {
  auto out = items_;
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.file != b.file ? a.file < b.file : a.line < b.line;
  });
  return out;
}

std::string Diagnostics::text() const {
  std::string out;
  for (const auto& d : sorted())
    out += d.text() + "\n";
  return out;
}

InputError::InputError(Diagnostics diagnostics)
    : std::runtime_error(diagnostics.text()), diagnostics_(std::move(diagnostics)) {}

}  // namespace seacable::io

// SPDX-License-Identifier: MIT
// The key reference of docs/input-format.md, generated from the schema so that the two cannot disagree.
#include <sstream>

#include "envelope_schema.hpp"
#include "model_schema.hpp"
#include "optimize_schema.hpp"
#include "seacable/io/load_model.hpp"
#include "study_schema.hpp"

namespace seacable::io {
namespace {

/// Keeps a Markdown table cell on one line and free of column breaks.
std::string cell(std::string text) {
  std::string out;
  for (char c : text)
    out += c == '|' ? std::string("\\|") : std::string(1, c == '\n' ? ' ' : c);
  return out.empty() ? "" : out;
}

std::string code(const std::string& text) {
  return text.empty() ? "" : "`" + text + "`";
}

}  // namespace

std::string input_reference_markdown() {
  std::vector<detail::SectionDoc> sections;
  detail::model_schema().document("", "file", sections);
  detail::study_schema().document("study", "optional table, study files only", sections);
  detail::envelope_schema().document("envelope", "optional table, study files only", sections);
  detail::optimize_schema().document("optimize", "optional table, study files only", sections);
  std::ostringstream md;
  for (const auto& s : sections) {
    if (s.keys.empty()) continue;
    md << "### " << (s.path.empty() ? "Top level" : "`[" + s.path + "]`") << " (" << s.kind << ")\n\n"
       << s.description << "\n\n"
       << "| key | type | unit | default | allowed | description | example |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const auto& k : s.keys)
      md << "| `" << k.key << "` | " << cell(k.type) << " | " << cell(k.unit) << " | " << cell(k.default_text)
         << " | " << cell(k.allowed) << " | " << cell(k.description) << " | " << code(cell(k.example))
         << " |\n";
    md << "\n";
  }
  return md.str();
}

}  // namespace seacable::io

// SPDX-License-Identifier: MIT
// Model file reading: TOML syntax, then the schema (types, ranges, unknown keys), then cross-key checks.
#include "seacable/io/load_model.hpp"

#include <fstream>
#include <sstream>
#include <unordered_set>

#include "model_reader.hpp"
#include "model_schema.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/model/check.hpp"

namespace seacable::io {
namespace {

/// The line of a key path, or of the nearest enclosing table whose line is known.
std::size_t line_for(const std::unordered_map<std::string, std::size_t>& lines, std::string key) {
  while (!key.empty()) {
    if (const auto it = lines.find(key); it != lines.end()) return it->second;
    const auto cut = key.find_last_of(".[");
    key = cut == std::string::npos ? "" : key.substr(0, cut);
  }
  return 1;
}

/// The element a key belongs to: "lines[0]" for "lines[0].segments", "simulation" for "simulation.ramp".
std::string element_of(const std::string& key) {
  const auto bracket = key.find(']');
  const auto dot = key.find('.');
  if (bracket != std::string::npos && (dot == std::string::npos || bracket < dot))
    return key.substr(0, bracket + 1);
  return key.substr(0, dot);
}

}  // namespace

namespace detail {

model::Model parse_model_table(const toml::table& root, const std::string& file_name) {
  Diagnostics diagnostics;
  std::unordered_map<std::string, std::size_t> key_lines;
  const detail::Context ctx{file_name, &diagnostics, &key_lines};
  model::Model model;
  detail::model_schema().parse(root, model, ctx, "");
  // Cross-key checks run even after key errors, so that one pass reports everything. A rejected value was
  // left as NaN, which no check flags; findings in an element (a line, a point) that already has a key
  // error are dropped, since they would restate it.
  std::unordered_set<std::string> faulty;
  for (const auto& d : diagnostics.sorted())
    faulty.insert(element_of(d.key));
  for (const auto& f : model::check(model))
    if (!faulty.contains(element_of(f.key)))
      diagnostics.add({file_name, line_for(key_lines, f.key), f.key, f.value, "expected " + f.expected});
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  return model;
}

toml::table parse_toml(std::string_view text, const std::string& file_name) {
  try {
    return toml::parse(text, file_name);
  } catch (const toml::parse_error& e) {
    Diagnostics diagnostics;
    diagnostics.add(
        {file_name, e.source().begin.line, "", "", "TOML syntax error: " + std::string(e.description())});
    throw InputError(std::move(diagnostics));
  }
}

}  // namespace detail

model::Model parse_model(std::string_view text, const std::string& file_name) {
  toml::table root = detail::parse_toml(text, file_name);
  root.erase("study");     // a study file's base model is a model file; its [study] is load_study's
  root.erase("envelope");  // and so is its [envelope]
  root.erase("optimize");  // and its [optimize]
  return detail::parse_model_table(root, file_name);
}

std::string read_input_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    Diagnostics d;
    d.add({file.string(), 0, "", "", "cannot open the file for reading"});
    throw InputError(std::move(d));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ModelInput load_model(const std::filesystem::path& file) {
  std::string text = read_input_file(file);
  model::Model model = parse_model(text, file.string());
  return {std::move(model), file.string(), std::move(text)};
}

}  // namespace seacable::io

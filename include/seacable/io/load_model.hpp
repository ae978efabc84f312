// SPDX-License-Identifier: MIT
// Reading a model file (TOML) into a checked model::Model.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "seacable/model/model.hpp"

namespace seacable::io {

/// A model with the text it was read from (recorded in every results file).
struct ModelInput {
  model::Model model;
  std::string path;  ///< as given by the user
  std::string text;  ///< the whole file
};

/// Reads, validates and checks a model file. Throws InputError listing every problem found (syntax, unknown
/// keys with a suggestion, missing keys, wrong types, out-of-range values, physically impossible models),
/// each naming file, line, key, value and what was expected.
[[nodiscard]] ModelInput load_model(const std::filesystem::path& file);

/// The whole text of an input file; InputError naming the file if it cannot be read.
[[nodiscard]] std::string read_input_file(const std::filesystem::path& file);

/// The same from text already in memory; `file_name` is used in messages.
[[nodiscard]] model::Model parse_model(std::string_view text, const std::string& file_name);

/// The reference of every key (type, unit, default, allowed values, description, example) as Markdown,
/// the generated part of docs/input-format.md.
[[nodiscard]] std::string input_reference_markdown();

}  // namespace seacable::io

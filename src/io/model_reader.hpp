// SPDX-License-Identifier: MIT
// The steps of reading a model that a study file shares with a model file (private to io).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "schema_field.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/model/model.hpp"

namespace seacable::io {

namespace detail {
/// TOML syntax only; InputError with the line of a syntax error.
[[nodiscard]] toml::table parse_toml(std::string_view text, const std::string& file_name);
/// The schema and the whole-model checks on a parsed document; InputError listing every problem.
[[nodiscard]] model::Model parse_model_table(const toml::table& root, const std::string& file_name);
}  // namespace detail

}  // namespace seacable::io

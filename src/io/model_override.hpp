// SPDX-License-Identifier: MIT
// Writing a value at a key path of a TOML document: how a study's factor changes its base model (private
// to io).
#pragma once

#include <optional>
#include <string>

#include "schema_field.hpp"
#include "seacable/study/study.hpp"

namespace seacable::io::detail {

/// Sets `value` at `path` in `root`, as if the user had typed it there. The path is keys joined by dots;
/// an element of an array of tables is picked by index (`lines[0]`) or by its `name` key
/// (`points[subsea_unit]`), and the last key may pick an element of an array of numbers (`position[2]`).
/// Missing tables on the way are created, missing array elements are not. Numbers with an integral value
/// are written as integers (a real key accepts them too). Returns why the path does not fit, or nothing.
[[nodiscard]] std::optional<std::string> set_key(toml::table& root, const std::string& path,
                                                 const study::FactorValue& value);

/// The same check without writing: can `path` be set in `root`?
[[nodiscard]] std::optional<std::string> check_key_path(const toml::table& root, const std::string& path);

/// The number at `path` in `root` (an integer is taken as a number), or why there is none.
[[nodiscard]] std::optional<double> number_at(const toml::table& root, const std::string& path,
                                              std::string& error);

}  // namespace seacable::io::detail

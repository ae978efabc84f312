// SPDX-License-Identifier: MIT
// Key paths into a TOML document, resolved step by step with messages that name the step that fails.
#include "model_override.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "seacable/model/spelling.hpp"

namespace seacable::io::detail {
namespace {

struct Step {
  std::string key;
  std::optional<std::string> selector;  ///< what is inside [...], if anything
};

std::optional<std::vector<Step>> parse_path(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    Step step;
    while (i < path.size() && path[i] != '.' && path[i] != '[')
      step.key += path[i++];
    if (step.key.empty()) return std::nullopt;
    if (i < path.size() && path[i] == '[') {
      const auto close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return std::nullopt;
      step.selector = path.substr(i + 1, close - i - 1);
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.') return std::nullopt;
      ++i;
      if (i == path.size()) return std::nullopt;
    }
    steps.push_back(std::move(step));
  }
  if (steps.empty()) return std::nullopt;
  return steps;
}

std::optional<std::size_t> as_index(const std::string& text) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

/// The element of an array of tables picked by index or by name.
template <class Array>
auto* pick(Array& items, const std::string& where, const std::string& selector, std::string& error) {
  if (const auto index = as_index(selector)) {
    if (*index < items.size() && items.get(*index)->is_table()) return items.get(*index)->as_table();
    error = where + " has " + std::to_string(items.size()) + " elements, none at index " + selector;
    return decltype(items.get(0)->as_table())(nullptr);
  }
  std::vector<std::string> names;
  for (std::size_t k = 0; k < items.size(); ++k) {
    auto* t = items.get(k)->as_table();
    if (t == nullptr) continue;
    if (const auto* name = t->get("name"); name != nullptr && name->is_string()) {
      names.push_back(name->as_string()->get());
      if (names.back() == selector) return t;
    }
  }
  error = "no element of " + where + " is named \"" + selector + "\"";
  if (const auto guess = model::nearest(selector, names)) error += "; did you mean \"" + *guess + "\"?";
  return decltype(items.get(0)->as_table())(nullptr);
}

toml::node* make_value(const study::FactorValue& value, toml::table& parent, const std::string& key) {
  if (const auto* word = std::get_if<std::string>(&value))
    return parent.insert_or_assign(key, *word).first->second.as_string();
  const double x = std::get<double>(value);
  if (std::isfinite(x) && x == std::round(x) && std::abs(x) < 0x1.0p53)
    return &parent.insert_or_assign(key, static_cast<std::int64_t>(x)).first->second;
  return &parent.insert_or_assign(key, x).first->second;
}

/// Walks to the table holding the last key, creating missing tables on the way.
std::optional<std::string> walk(toml::table& root, const std::vector<Step>& steps, toml::table*& parent) {
  toml::table* table = &root;
  std::string where;
  for (std::size_t s = 0; s + 1 < steps.size(); ++s) {
    const Step& step = steps[s];
    where += (where.empty() ? "" : ".") + step.key;
    toml::node* node = table->get(step.key);
    if (node == nullptr) {
      if (step.selector) return "the model has no [[" + where + "]] to pick an element of";
      // A table that is not there yet is created: the schema then checks the keys written into it.
      node = &table->insert_or_assign(step.key, toml::table{}).first->second;
    }
    if (step.selector) {
      auto* items = node->as_array();
      if (items == nullptr) return where + " is not an array of tables";
      std::string error;
      table = pick(*items, where, *step.selector, error);
      if (table == nullptr) return error;
      where += "[" + *step.selector + "]";
    } else {
      table = node->as_table();
      if (table == nullptr) return where + " is a value, not a table";
    }
  }
  parent = table;
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_key_path(const toml::table& root, const std::string& path) {
  const auto steps = parse_path(path);
  if (!steps)
    return "\"" + path + "\" is not a key path (keys joined by dots, elements as [index] or [name])";
  toml::table copy = root;  // walk() may create tables; the caller's document stays as it is
  toml::table* parent = nullptr;
  if (auto error = walk(copy, *steps, parent)) return error;
  const Step& last = steps->back();
  if (last.selector) {
    const toml::node* node = parent->get(last.key);
    const auto* items = node == nullptr ? nullptr : node->as_array();
    const auto index = as_index(*last.selector);
    if (items == nullptr || !index || *index >= items->size())
      return "\"" + path + "\" picks an element of an array the model does not have";
  }
  return std::nullopt;
}

std::optional<double> number_at(const toml::table& root, const std::string& path, std::string& error) {
  if (auto problem = check_key_path(root, path)) {
    error = *problem;
    return std::nullopt;
  }
  const auto steps = parse_path(path);
  toml::table copy = root;
  toml::table* parent = nullptr;
  (void)walk(copy, *steps, parent);
  const Step& last = steps->back();
  const toml::node* node = parent->get(last.key);
  if (node != nullptr && last.selector) node = node->as_array()->get(*as_index(*last.selector));
  if (node == nullptr) {
    error = "the model has no value at \"" + path + "\"";
    return std::nullopt;
  }
  if (const auto x = node->value<double>()) return *x;
  error = "\"" + path + "\" is not a number in the model";
  return std::nullopt;
}

std::optional<std::string> set_key(toml::table& root, const std::string& path,
                                   const study::FactorValue& value) {
  const auto steps = parse_path(path);
  if (!steps)
    return "\"" + path + "\" is not a key path (keys joined by dots, elements as [index] or [name])";
  toml::table* parent = nullptr;
  if (auto error = walk(root, *steps, parent)) return error;
  const Step& last = steps->back();
  if (!last.selector) {
    make_value(value, *parent, last.key);
    return std::nullopt;
  }
  toml::node* node = parent->get(last.key);
  auto* items = node == nullptr ? nullptr : node->as_array();
  const auto index = as_index(*last.selector);
  if (items == nullptr || !index || *index >= items->size())
    return "\"" + path + "\" picks an element of an array the model does not have";
  const double* x = std::get_if<double>(&value);
  if (x == nullptr) return "\"" + path + "\" is an element of an array of numbers; a word cannot go there";
  items->replace(items->begin() + static_cast<std::ptrdiff_t>(*index), *x);
  return std::nullopt;
}

}  // namespace seacable::io::detail

// SPDX-License-Identifier: MIT
// The kinds of value only a study file has: factor levels (numbers or words), rows of cases, scatter
// diagrams, lists of run ids and of metric names (private to io).
#pragma once

#include <array>
#include <vector>

#include "schema_values.hpp"
#include "seacable/study/study.hpp"

namespace seacable::io::detail {

template <>
struct ValueTraits<std::vector<study::FactorValue>> {
  static std::string type() { return "array of numbers or strings"; }
  static std::string noun() { return "a non-empty array of numbers or of strings"; }
  static std::optional<std::vector<study::FactorValue>> read(const toml::node& node, const ValueSpec& spec,
                                                             const Context& ctx, const std::string& key);
  static std::string show(const std::vector<study::FactorValue>& v, const ValueSpec&) {
    return v.empty() ? "none" : "a list";
  }
};

template <>
struct ValueTraits<std::vector<std::vector<study::FactorValue>>> {
  static std::string type() { return "array of arrays"; }
  static std::string noun() { return "an array of rows, each an array of numbers or strings"; }
  static std::optional<std::vector<std::vector<study::FactorValue>>> read(const toml::node& node,
                                                                          const ValueSpec& spec,
                                                                          const Context& ctx,
                                                                          const std::string& key);
  static std::string show(const std::vector<std::vector<study::FactorValue>>& v, const ValueSpec&) {
    return v.empty() ? "none" : "a table";
  }
};

template <>
struct ValueTraits<std::vector<std::array<double, 3>>> {
  static std::string type() { return "array of [a, b, c] triples"; }
  static std::string noun() { return "an array of [number, number, number] triples"; }
  static std::optional<std::vector<std::array<double, 3>>> read(const toml::node& node, const ValueSpec& spec,
                                                                const Context& ctx, const std::string& key);
  static std::string show(const std::vector<std::array<double, 3>>& v, const ValueSpec&) {
    return v.empty() ? "none" : "a table";
  }
};

template <>
struct ValueTraits<std::vector<std::int64_t>> {
  static std::string type() { return "array of integers"; }
  static std::string noun() { return "an array of integers"; }
  static std::optional<std::vector<std::int64_t>> read(const toml::node& node, const ValueSpec& spec,
                                                       const Context& ctx, const std::string& key);
  static std::string show(const std::vector<std::int64_t>& v, const ValueSpec&);
};

template <>
struct ValueTraits<std::vector<std::string>> {
  static std::string type() { return "array of strings"; }
  static std::string noun() { return "an array of strings"; }
  static std::optional<std::vector<std::string>> read(const toml::node& node, const ValueSpec& spec,
                                                      const Context& ctx, const std::string& key);
  static std::string show(const std::vector<std::string>& v, const ValueSpec&);
};

}  // namespace seacable::io::detail

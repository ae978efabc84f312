// SPDX-License-Identifier: MIT
// How each kind of value is read from TOML, checked against its range, and described in messages and docs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "schema_field.hpp"

namespace seacable::io::detail {

/// What a key accepts; shared by the reader (to check) and the docs (to describe).
struct ValueSpec {
  Range range;
  double scale = 1.0;  ///< stored = written * scale: pi/180 for `*_deg` keys, else 1
  std::string unit;
  bool required = false;
  bool nonempty = false;  ///< strings and lists that may not be empty
  std::vector<std::string> choices;
  std::string default_override;  ///< docs text for a default that is not a plain value ("automatic")
  std::string description;
  std::string example;
};

/// The "a number > 0 (m)" phrase that follows "expected" in messages and fills the docs' allowed column.
std::string expected_text(const std::string& noun, const ValueSpec& spec);
/// Reports `node` at `key` as not a `noun` of the spec's range (the one message every reader gives).
void reject(const toml::node& node, const std::string& key, const std::string& noun, const ValueSpec& spec,
            const Context& ctx);

/// Per kind of value: type() and noun() for docs and messages, read() to check and convert, show() for
/// defaults, and poison(), the value left in place of a rejected one (NaN where there is one) so that the
/// cross-key checks that run afterwards find nothing to say about it.
template <class V>
struct ValueTraits;

template <class V>
concept Poisonable = requires {
  ValueTraits<V>::poison();
};

template <>
struct ValueTraits<double> {
  static std::string type() { return "number"; }
  static std::string noun() { return "a number"; }
  static std::optional<double> read(const toml::node& node, const ValueSpec& spec, const Context& ctx,
                                    const std::string& key);
  static std::string show(double v, const ValueSpec& spec) { return number_text(v / spec.scale); }
  static std::optional<double> poison() { return std::numeric_limits<double>::quiet_NaN(); }
};

template <>
struct ValueTraits<std::int64_t> {
  static std::string type() { return "integer"; }
  static std::string noun() { return "an integer"; }
  static std::optional<std::int64_t> read(const toml::node& node, const ValueSpec& spec, const Context& ctx,
                                          const std::string& key);
  static std::string show(std::int64_t v, const ValueSpec&) { return std::to_string(v); }
};

template <>
struct ValueTraits<bool> {
  static std::string type() { return "boolean"; }
  static std::string noun() { return "true or false"; }
  static std::optional<bool> read(const toml::node& node, const ValueSpec& spec, const Context& ctx,
                                  const std::string& key);
  static std::string show(bool v, const ValueSpec&) { return v ? "true" : "false"; }
};

template <>
struct ValueTraits<std::string> {
  static std::string type() { return "string"; }
  static std::string noun() { return "a string"; }
  static std::optional<std::string> read(const toml::node& node, const ValueSpec& spec, const Context& ctx,
                                         const std::string& key);
  static std::string show(const std::string& v, const ValueSpec&) { return "\"" + v + "\""; }
};

template <>
struct ValueTraits<Eigen::Vector3d> {
  static std::string type() { return "[x, y, z]"; }
  static std::string noun() { return "an array of 3 numbers"; }
  static std::optional<Eigen::Vector3d> read(const toml::node& node, const ValueSpec& spec,
                                             const Context& ctx, const std::string& key);
  static std::string show(const Eigen::Vector3d& v, const ValueSpec& spec);
  static std::optional<Eigen::Vector3d> poison() {
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
};

template <>
struct ValueTraits<std::vector<double>> {
  static std::string type() { return "array of numbers"; }
  static std::string noun() { return "an array of numbers"; }
  static std::optional<std::vector<double>> read(const toml::node& node, const ValueSpec& spec,
                                                 const Context& ctx, const std::string& key);
  static std::string show(const std::vector<double>& v, const ValueSpec& spec);
};

template <>
struct ValueTraits<std::vector<std::array<double, 2>>> {
  static std::string type() { return "array of [a, b] pairs"; }
  static std::string noun() { return "an array of [number, number] pairs"; }
  static std::optional<std::vector<std::array<double, 2>>> read(const toml::node& node, const ValueSpec& spec,
                                                                const Context& ctx, const std::string& key);
  static std::string show(const std::vector<std::array<double, 2>>& v, const ValueSpec&) {
    return v.empty() ? "none" : "a table";
  }
};

}  // namespace seacable::io::detail

// SPDX-License-Identifier: MIT
// Readers for each kind of input value: type check, range check, unit scaling, and the error message.
#include "schema_values.hpp"

#include <algorithm>

namespace seacable::io::detail {
namespace {

/// Reads each element of an array as a number within the spec's range.
std::optional<std::vector<double>> read_numbers(const toml::array& array, const ValueSpec& spec,
                                                const Context& ctx, const std::string& key,
                                                const std::string& noun, const toml::node& whole) {
  std::vector<double> out;
  out.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    const auto x = as_real(*array.get(i));
    if (!x || !spec.range.contains(*x)) {
      reject(whole, key, noun, spec, ctx);
      return std::nullopt;
    }
    out.push_back(*x * spec.scale);
  }
  return out;
}

}  // namespace

void reject(const toml::node& node, const std::string& key, const std::string& noun, const ValueSpec& spec,
            const Context& ctx) {
  ctx.error(line_of(node), key, value_text(node), "expected " + expected_text(noun, spec));
}

std::string expected_text(const std::string& noun, const ValueSpec& spec) {
  std::string out = noun;
  if (!spec.choices.empty()) {
    out = "one of";
    for (std::size_t i = 0; i < spec.choices.size(); ++i)
      out += (i ? ", \"" : " \"") + spec.choices[i] + "\"";
    return out;
  }
  const std::string range = spec.range.text();
  if (!range.empty()) out += (noun.starts_with("an array") ? ", each " : " ") + range;
  if (spec.nonempty && noun == "a string") out = "a non-empty string";
  if (!spec.unit.empty() && spec.unit != "-") out += " (" + spec.unit + ")";
  return out;
}

std::optional<double> ValueTraits<double>::read(const toml::node& node, const ValueSpec& spec,
                                                const Context& ctx, const std::string& key) {
  const auto x = as_real(node);
  if (!x || !spec.range.contains(*x)) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  return *x * spec.scale;
}

std::optional<std::int64_t> ValueTraits<std::int64_t>::read(const toml::node& node, const ValueSpec& spec,
                                                            const Context& ctx, const std::string& key) {
  const auto* i = node.as_integer();
  if (i == nullptr || !spec.range.contains(static_cast<double>(i->get()))) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  return i->get();
}

std::optional<bool> ValueTraits<bool>::read(const toml::node& node, const ValueSpec& spec, const Context& ctx,
                                            const std::string& key) {
  if (const auto* b = node.as_boolean()) return b->get();
  reject(node, key, noun(), spec, ctx);
  return std::nullopt;
}

std::optional<std::string> ValueTraits<std::string>::read(const toml::node& node, const ValueSpec& spec,
                                                          const Context& ctx, const std::string& key) {
  const auto* s = node.as_string();
  const bool chosen =
      spec.choices.empty() ||
      (s != nullptr && std::find(spec.choices.begin(), spec.choices.end(), s->get()) != spec.choices.end());
  if (s == nullptr || !chosen || (spec.nonempty && s->get().empty())) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  return s->get();
}

std::optional<Eigen::Vector3d> ValueTraits<Eigen::Vector3d>::read(const toml::node& node,
                                                                  const ValueSpec& spec, const Context& ctx,
                                                                  const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr || a->size() != 3) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  const auto values = read_numbers(*a, spec, ctx, key, noun(), node);
  if (!values) return std::nullopt;
  return Eigen::Vector3d((*values)[0], (*values)[1], (*values)[2]);
}

std::string ValueTraits<Eigen::Vector3d>::show(const Eigen::Vector3d& v, const ValueSpec& spec) {
  return "[" + number_text(v.x() / spec.scale) + ", " + number_text(v.y() / spec.scale) + ", " +
         number_text(v.z() / spec.scale) + "]";
}

std::optional<std::vector<double>> ValueTraits<std::vector<double>>::read(const toml::node& node,
                                                                          const ValueSpec& spec,
                                                                          const Context& ctx,
                                                                          const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr || (spec.nonempty && a->empty())) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  return read_numbers(*a, spec, ctx, key, noun(), node);
}

std::string ValueTraits<std::vector<double>>::show(const std::vector<double>& v, const ValueSpec& spec) {
  if (v.empty()) return "none";
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", " : "") + number_text(v[i] / spec.scale);
  return out + "]";
}

std::optional<std::vector<std::array<double, 2>>> ValueTraits<std::vector<std::array<double, 2>>>::read(
    const toml::node& node, const ValueSpec& spec, const Context& ctx, const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr || (spec.nonempty && a->empty())) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& item = *a->get(i);
    const auto* pair = item.as_array();
    const auto first = pair != nullptr && pair->size() == 2 ? as_real(*pair->get(0)) : std::nullopt;
    const auto second = pair != nullptr && pair->size() == 2 ? as_real(*pair->get(1)) : std::nullopt;
    if (!first || !second || !spec.range.contains(*first) || !spec.range.contains(*second)) {
      ctx.error(line_of(item), index_key(key, i), value_text(item),
                "expected " + expected_text("a [number, number] pair", spec));
      return std::nullopt;
    }
    out.push_back({*first, *second});
  }
  return out;
}

}  // namespace seacable::io::detail

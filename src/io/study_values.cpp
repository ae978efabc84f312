// SPDX-License-Identifier: MIT
// Readers for the study file's own kinds of value.
#include "study_values.hpp"

namespace seacable::io::detail {
namespace {

/// A number or a word; numbers must lie in the spec's range.
std::optional<study::FactorValue> read_factor_value(const toml::node& node, const ValueSpec& spec) {
  if (const auto* s = node.as_string()) return study::FactorValue(s->get());
  if (const auto x = as_real(node); x && spec.range.contains(*x)) return study::FactorValue(*x);
  return std::nullopt;
}

}  // namespace

std::optional<std::vector<study::FactorValue>> ValueTraits<std::vector<study::FactorValue>>::read(
    const toml::node& node, const ValueSpec& spec, const Context& ctx, const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr || a->empty()) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  std::vector<study::FactorValue> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto value = read_factor_value(*a->get(i), spec);
    if (!value) {
      ctx.error(line_of(*a->get(i)), index_key(key, i), value_text(*a->get(i)),
                "expected a number or a string");
      return std::nullopt;
    }
    out.push_back(*value);
  }
  return out;
}

std::optional<std::vector<std::vector<study::FactorValue>>>
ValueTraits<std::vector<std::vector<study::FactorValue>>>::read(const toml::node& node, const ValueSpec& spec,
                                                                const Context& ctx, const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr || a->empty()) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  std::vector<std::vector<study::FactorValue>> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto row = ValueTraits<std::vector<study::FactorValue>>::read(*a->get(i), spec, ctx, index_key(key, i));
    if (!row) return std::nullopt;
    out.push_back(std::move(*row));
  }
  return out;
}

std::optional<std::vector<std::array<double, 3>>> ValueTraits<std::vector<std::array<double, 3>>>::read(
    const toml::node& node, const ValueSpec& spec, const Context& ctx, const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr || (spec.nonempty && a->empty())) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& item = *a->get(i);
    const auto* triple = item.as_array();
    std::array<double, 3> row{};
    bool good = triple != nullptr && triple->size() == 3;
    for (std::size_t j = 0; good && j < 3; ++j) {
      const auto x = as_real(*triple->get(j));
      good = x && spec.range.contains(*x);
      if (good) row[j] = *x;
    }
    if (!good) {
      ctx.error(line_of(item), index_key(key, i), value_text(item),
                "expected " + expected_text("a [number, number, number] triple", spec));
      return std::nullopt;
    }
    out.push_back(row);
  }
  return out;
}

std::optional<std::vector<std::int64_t>> ValueTraits<std::vector<std::int64_t>>::read(
    const toml::node& node, const ValueSpec& spec, const Context& ctx, const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  std::vector<std::int64_t> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* v = a->get(i)->as_integer();
    if (v == nullptr || !spec.range.contains(static_cast<double>(v->get()))) {
      reject(node, key, noun(), spec, ctx);
      return std::nullopt;
    }
    out.push_back(v->get());
  }
  return out;
}

std::string ValueTraits<std::vector<std::int64_t>>::show(const std::vector<std::int64_t>& v,
                                                         const ValueSpec&) {
  if (v.empty()) return "none";
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "]";
}

std::optional<std::vector<std::string>> ValueTraits<std::vector<std::string>>::read(const toml::node& node,
                                                                                    const ValueSpec& spec,
                                                                                    const Context& ctx,
                                                                                    const std::string& key) {
  const auto* a = node.as_array();
  if (a == nullptr) {
    reject(node, key, noun(), spec, ctx);
    return std::nullopt;
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* s = a->get(i)->as_string();
    if (s == nullptr) {
      ctx.error(line_of(*a->get(i)), index_key(key, i), value_text(*a->get(i)), "expected a string");
      return std::nullopt;
    }
    out.push_back(s->get());
  }
  return out;
}

std::string ValueTraits<std::vector<std::string>>::show(const std::vector<std::string>& v, const ValueSpec&) {
  if (v.empty()) return "all";
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", \"" : "\"") + v[i] + "\"";
  return out + "]";
}

}  // namespace seacable::io::detail

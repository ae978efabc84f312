// SPDX-License-Identifier: MIT
// A declarative schema of TOML tables bound to C++ structs: every key is declared once, with type, unit,
// range, default and description, and that one declaration reads, validates and documents it (the idea of
// deal.II's ParameterAcceptor, kept in io so that the model stays free of files).
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>

#include "schema_values.hpp"
#include "seacable/model/spelling.hpp"

namespace seacable::io::detail {

/// The documentation of one table of the schema, as it appears in docs/input-format.md.
struct SectionDoc {
  std::string path;  ///< e.g. "environment", "lines[]", "points[].motion"
  std::string kind;  ///< "table", "optional table", "array of tables"
  std::string description;
  std::vector<KeyDoc> keys;
};

template <class T>
class TableSchema {
 public:
  /// Chained refinements of a scalar key's declaration.
  class Key {
   public:
    explicit Key(std::shared_ptr<ValueSpec> spec) : spec_(std::move(spec)) {}
    Key& unit(std::string u) { return spec_->unit = std::move(u), *this; }
    Key& required() { return spec_->required = true, *this; }
    Key& nonempty() { return spec_->nonempty = true, *this; }
    Key& greater_than(double x) { return spec_->range.low = x, spec_->range.low_closed = false, *this; }
    Key& at_least(double x) { return spec_->range.low = x, spec_->range.low_closed = true, *this; }
    Key& below(double x) { return spec_->range.high = x, spec_->range.high_closed = false, *this; }
    Key& at_most(double x) { return spec_->range.high = x, spec_->range.high_closed = true, *this; }
    /// The key is written in degrees (its name ends in _deg) and stored in radians.
    Key& degrees() { return spec_->scale = 3.14159265358979323846 / 180.0, spec_->unit = "deg", *this; }
    Key& default_text(std::string text) { return spec_->default_override = std::move(text), *this; }
    Key& doc(std::string text) { return spec_->description = std::move(text), *this; }
    Key& example(std::string text) { return spec_->example = std::move(text), *this; }

   private:
    std::shared_ptr<ValueSpec> spec_;
  };

  explicit TableSchema(std::string description) : description_(std::move(description)) {}

  /// A key stored in `member`; when absent the member keeps its default (the struct's initialiser).
  template <class V>
  Key key(std::string name, V T::*member) {
    auto spec = std::make_shared<ValueSpec>();
    add_scalar<V>(
        std::move(name), spec, [member](T& out, V v) { out.*member = std::move(v); },
        [spec, member] { return ValueTraits<V>::show(T{}.*member, *spec); });
    return Key(spec);
  }

  /// A key whose absence means "not given" (e.g. an automatic time step).
  template <class V>
  Key key(std::string name, std::optional<V> T::*member) {
    auto spec = std::make_shared<ValueSpec>();
    add_scalar<V>(
        std::move(name), spec, [member](T& out, V v) { out.*member = std::move(v); },
        [] { return std::string("none"); });
    return Key(spec);
  }

  /// A string key with a fixed set of words, stored as an enumeration.
  template <class E>
  Key choice(std::string name, E T::*member, std::vector<std::pair<std::string, E>> words) {
    auto spec = std::make_shared<ValueSpec>();
    for (const auto& w : words)
      spec->choices.push_back(w.first);
    add_scalar<std::string>(
        std::move(name), spec,
        [member, words](T& out, const std::string& word) {
          for (const auto& [text, value] : words)
            if (text == word) out.*member = value;
        },
        [member, words] {
          for (const auto& [text, value] : words)
            if (value == T{}.*member) return "\"" + text + "\"";
          return std::string("none");
        });
    return Key(spec);
  }

  /// A nested table always present in the struct; `required` makes its absence an error.
  template <class U>
  void table(std::string name, U T::*member, const TableSchema<U>& schema, bool required) {
    table(
        std::move(name), [member](T& t) -> U& { return t.*member; }, schema, required);
  }

  /// A table of the file stored elsewhere in the struct than its position in the file suggests (e.g. the
  /// top-level [seabed] inside Model::environment); `access` returns the destination.
  template <class U>
  void table(std::string name, std::type_identity_t<std::function<U&(T&)>> access,
             const TableSchema<U>& schema, bool required) {
    fields_.push_back({name,
                       [access, &schema, required](const toml::node* node, T& out, const Context& ctx,
                                                   const std::string& path, std::size_t table_line) {
                         if (node == nullptr) {
                           if (required)
                             ctx.error(table_line, path, "", "missing required table [" + path + "]");
                           return;
                         }
                         read_table(*node, access(out), schema, ctx, path);
                       },
                       [&schema, required](const std::string& path, std::vector<SectionDoc>& docs) {
                         schema.document(path, required ? "table" : "optional table", docs);
                       },
                       {}});
  }

  /// A nested table that may be absent (std::nullopt then).
  template <class U>
  void optional_table(std::string name, std::optional<U> T::*member, const TableSchema<U>& schema) {
    fields_.push_back({name,
                       [member, &schema](const toml::node* node, T& out, const Context& ctx,
                                         const std::string& path, std::size_t) {
                         if (node == nullptr) return;
                         read_table(*node, (out.*member).emplace(), schema, ctx, path);
                       },
                       [&schema](const std::string& path, std::vector<SectionDoc>& docs) {
                         schema.document(path, "optional table", docs);
                       },
                       {}});
  }

  /// An array of tables, [[name]] in TOML, with at least `min_count` entries.
  template <class U>
  void array(std::string name, std::vector<U> T::*member, const TableSchema<U>& schema,
             std::size_t min_count) {
    fields_.push_back(
        {name,
         [member, &schema, min_count](const toml::node* node, T& out, const Context& ctx,
                                      const std::string& path, std::size_t table_line) {
           const auto* items = node == nullptr ? nullptr : node->as_array();
           if (node != nullptr && (items == nullptr || !items->is_array_of_tables())) {
             ctx.error(line_of(*node), path, value_text(*node),
                       "expected an array of tables, written [[" + path + "]]");
             return;
           }
           const std::size_t n = items == nullptr ? 0 : items->size();
           if (n < min_count)
             ctx.error(node ? line_of(*node) : table_line, path, "",
                       "expected at least " + std::to_string(min_count) + " [[" + path + "]] table" +
                           (min_count > 1 ? "s" : "") + ", found " + std::to_string(n));
           for (std::size_t i = 0; i < n; ++i)
             read_table(*items->get(i), (out.*member).emplace_back(), schema, ctx, index_key(path, i));
         },
         [&schema, min_count](const std::string& path, std::vector<SectionDoc>& docs) {
           schema.document(
               path + "[]",
               "array of tables" + (min_count > 0 ? ", at least " + std::to_string(min_count) : ""), docs);
         },
         {}});
  }

  /// Reads `table` into `out`: every declared key, then every undeclared key reported as unknown.
  void parse(const toml::table& table, T& out, const Context& ctx, const std::string& prefix) const {
    for (const auto& f : fields_)
      f.read(table.get(f.name), out, ctx, join_key(prefix, f.name), line_of(table));
    std::vector<std::string> names;
    for (const auto& f : fields_)
      names.push_back(f.name);
    for (const auto& [k, v] : table) {
      const std::string name(k.str());
      if (std::find(names.begin(), names.end(), name) != names.end()) continue;
      std::string message = "unknown key";
      if (const auto guess = model::nearest(name, names))
        message += "; did you mean \"" + *guess + "\"?";
      else
        message += " in " + (prefix.empty() ? std::string("the top level") : "[" + prefix + "]") +
                   "; known keys: " + join(names);
      ctx.error(k.source().begin.line ? k.source().begin.line : line_of(v), join_key(prefix, name), "",
                message);
    }
  }

  /// Appends this table's section (at `path`) and its nested tables' sections to `docs`.
  void document(const std::string& path, const std::string& kind, std::vector<SectionDoc>& docs) const {
    docs.push_back({path, kind, description_, {}});
    const std::size_t mine = docs.size() - 1;
    for (const auto& f : fields_) {
      if (f.doc) docs[mine].keys.push_back(f.doc());
      if (f.nested) f.nested(join_key(path, f.name), docs);
    }
  }

 private:
  using Reader = std::function<void(const toml::node*, T&, const Context&, const std::string&, std::size_t)>;
  struct Field {
    std::string name;
    Reader read;
    std::function<void(const std::string&, std::vector<SectionDoc>&)> nested;
    std::function<KeyDoc()> doc;
  };

  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
      out += (i ? ", " : "") + names[i];
    return out;
  }

  template <class U>
  static void read_table(const toml::node& node, U& out, const TableSchema<U>& schema, const Context& ctx,
                         const std::string& path) {
    ctx.record(path, line_of(node));
    if (const auto* t = node.as_table()) return schema.parse(*t, out, ctx, path);
    ctx.error(line_of(node), path, value_text(node), "expected a table [" + path + "]");
  }

  template <class V, class Store, class Show>
  void add_scalar(std::string name, std::shared_ptr<ValueSpec> spec, Store store, Show show) {
    Field f;
    f.name = name;
    f.read = [spec, store](const toml::node* node, T& out, const Context& ctx, const std::string& path,
                           std::size_t table_line) {
      std::optional<V> value;
      if (node == nullptr) {
        if (!spec->required) return;
        ctx.error(table_line, path, "",
                  "missing required key: expected " + expected_text(ValueTraits<V>::noun(), *spec));
      } else {
        ctx.record(path, line_of(*node));
        value = ValueTraits<V>::read(*node, *spec, ctx, path);
      }
      if constexpr (Poisonable<V>)
        if (!value) value = ValueTraits<V>::poison();
      if (value) store(out, std::move(*value));
    };
    f.doc = [name, spec, show] {
      const std::string allowed =
          spec->choices.empty() ? spec->range.text() : expected_text(ValueTraits<V>::noun(), *spec);
      const std::string def =
          spec->required ? "required" : (!spec->default_override.empty() ? spec->default_override : show());
      return KeyDoc{name, ValueTraits<V>::type(), spec->unit, def, allowed, spec->description, spec->example};
    };
    fields_.push_back(std::move(f));
  }

  std::string description_;
  std::vector<Field> fields_;
};

}  // namespace seacable::io::detail

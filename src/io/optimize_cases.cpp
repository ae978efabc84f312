// SPDX-License-Identifier: MIT
// [[optimize.cases]]: the buoys a case keeps and the keys it sets, checked against the model, and the
// model document of a case (private to io).
#include <algorithm>
#include <cctype>
#include <set>

#include "model_override.hpp"
#include "optimize_schema.hpp"

namespace seacable::io::detail {
namespace {

std::vector<std::string> buoy_names(const toml::table& root) {
  std::vector<std::string> names;
  if (const auto* buoys = root["buoys"].as_array())
    for (const auto& b : *buoys)
      if (const auto* t = b.as_table())
        if (const auto name = (*t)["name"].value<std::string>()) names.push_back(*name);
  return names;
}

/// Whether a key path addresses a buoy by its position (`buoys[0]`): positions move when a case leaves a
/// buoy out, names do not.
bool buoy_by_index(const std::string& path) {
  return path.rfind("buoys[", 0) == 0 && path.size() > 6 && std::isdigit(static_cast<unsigned char>(path[6]));
}

}  // namespace

bool names_buoy(const std::string& path, const std::string& buoy) {
  return path.rfind("buoys[" + buoy + "]", 0) == 0;
}

bool names_removed_buoy(const std::string& path, const std::vector<std::string>& removed) {
  return std::any_of(removed.begin(), removed.end(),
                     [&](const std::string& b) { return names_buoy(path, b); });
}

void remove_buoys(toml::table& root, const std::vector<std::string>& removed) {
  auto* buoys = root["buoys"].as_array();
  if (buoys == nullptr || removed.empty()) return;
  for (std::size_t i = buoys->size(); i-- > 0;) {
    const auto* t = buoys->get(i)->as_table();
    const auto name = t != nullptr ? (*t)["name"].value<std::string>() : std::nullopt;
    if (name && std::find(removed.begin(), removed.end(), *name) != removed.end())
      buoys->erase(buoys->begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (buoys->empty()) root.erase("buoys");
}

std::vector<optimize::Case> make_cases(const OptimizeTable& in,
                                       const std::vector<optimize::Variable>& variables,
                                       const toml::table& root, const Error& error) {
  std::vector<optimize::Case> cases;
  const auto buoys = buoy_names(root);
  std::set<std::string> names;
  for (std::size_t i = 0; i < in.cases.size(); ++i) {
    const auto& c = in.cases[i];
    const std::string key = index_key("optimize.cases", i);
    optimize::Case out;
    out.name = c.name, out.paths = c.paths, out.values = c.values;
    if (!names.insert(c.name).second)
      error(key + ".name", "\"" + c.name + "\"", "a case of that name already");
    if (c.buoys) {
      for (std::size_t k = 0; k < c.buoys->size(); ++k)
        if (std::find(buoys.begin(), buoys.end(), (*c.buoys)[k]) == buoys.end())
          error(index_key(key + ".buoys", k), "\"" + (*c.buoys)[k] + "\"",
                "the model has no buoy of that name");
      for (const auto& b : buoys)
        if (std::find(c.buoys->begin(), c.buoys->end(), b) == c.buoys->end()) out.removed_buoys.push_back(b);
    }
    if (c.paths.size() != c.values.size())
      error(key + ".values", "", "expected one value per path (" + std::to_string(c.paths.size()) + ")");
    toml::table document = root;
    remove_buoys(document, out.removed_buoys);
    for (std::size_t k = 0; k < c.paths.size(); ++k) {
      const auto path_key = index_key(key + ".paths", k);
      if (names_removed_buoy(c.paths[k], out.removed_buoys))
        error(path_key, "\"" + c.paths[k] + "\"", "a key of a buoy the case leaves out");
      else if (const auto why = check_key_path(document, c.paths[k]))
        error(path_key, "\"" + c.paths[k] + "\"", *why);
    }
    for (std::size_t k = 0; k < c.paths.size(); ++k)
      if (std::any_of(variables.begin(), variables.end(),
                      [&](const auto& v) { return v.path == c.paths[k]; }))
        error(index_key(key + ".paths", k), "\"" + c.paths[k] + "\"",
              "a variable of the optimisation: the case's value would be overwritten");
    for (const auto& v : variables)
      out.active.push_back(names_removed_buoy(v.path, out.removed_buoys) ? 0 : 1);
    if (!out.removed_buoys.empty()) {
      // Positions of buoys move when one is left out: only names say which buoy a key belongs to.
      for (std::size_t k = 0; k < variables.size(); ++k)
        if (buoy_by_index(variables[k].path))
          error(index_key("optimize.variables", k) + ".path", "\"" + variables[k].path + "\"",
                "name the buoy (buoys[NAME]) when a case leaves buoys out");
      for (std::size_t k = 0; k < in.constraints.size(); ++k)
        for (std::size_t j = 0; j < in.constraints[k].sum.size(); ++j)
          if (buoy_by_index(in.constraints[k].sum[j]))
            error(index_key(index_key("optimize.constraints", k) + ".sum", j),
                  "\"" + in.constraints[k].sum[j] + "\"",
                  "name the buoy (buoys[NAME]) when a case leaves buoys out");
    }
    cases.push_back(std::move(out));
  }
  return cases;
}

}  // namespace seacable::io::detail

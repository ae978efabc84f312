// SPDX-License-Identifier: MIT
// Reading a study file: a model file (the base case) with a [study] table, checked as a whole, every
// design variant's model included, before anything runs.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "seacable/envelope/envelope.hpp"
#include "seacable/model/model.hpp"
#include "seacable/optimize/problem.hpp"
#include "seacable/study/study.hpp"

namespace seacable::io {

/// The models of a study's design variants: the base document with each factor's value written at its
/// key path, then read like any model file. Cheap to copy; safe to use from many threads at once.
class CaseModels {
 public:
  struct Document;
  CaseModels() = default;
  explicit CaseModels(std::shared_ptr<const Document> document) : document_(std::move(document)) {}
  /// The checked model of the design point `values` (one per factor). Throws InputError.
  [[nodiscard]] model::Model model_for(std::span<const study::FactorValue> values) const;
  /// The number at key path `path` of the design point's document (e.g. a line type's mbl), or nullopt
  /// with the reason in `error`.
  [[nodiscard]] std::optional<double> number_at(std::span<const study::FactorValue> values,
                                                const std::string& path, std::string& error) const;
  /// The same models with more key paths after the factors' (an optimisation's variables): model_for
  /// then takes a value per factor, then one per extra path.
  [[nodiscard]] CaseModels with_paths(const std::vector<std::string>& extra) const;
  /// The same models with some buoys left out and keys set first (an optimisation's discrete case).
  /// Throws InputError when a key does not fit.
  [[nodiscard]] CaseModels with_changes(const std::vector<std::string>& removed_buoys,
                                        const std::vector<std::string>& paths,
                                        const std::vector<study::FactorValue>& values) const;

 private:
  std::shared_ptr<const Document> document_;
};

struct StudyInput {
  study::Study study;
  model::Model base;  ///< the model as written, without the factors
  CaseModels models;
  std::string path;  ///< as given by the user
  std::string text;  ///< the whole file (recorded in the results file)
  /// The [envelope] table, when the file has one (`seacable envelope` searches it).
  std::optional<envelope::Envelope> envelope;
  /// The [optimize] table, when the file has one (`seacable optimize` runs it).
  std::optional<optimize::Problem> optimize{};
};

/// Reads and checks a study file. Throws InputError listing every problem: of the model, of [study] (a
/// factor path that is not in the model, a design that does not fit its factors, sea states without a
/// spectrum to set), and of every design variant's model, each with file, line, key, value and what was
/// expected.
[[nodiscard]] StudyInput load_study(const std::filesystem::path& file);
[[nodiscard]] StudyInput parse_study(const std::string& text, const std::string& file_name);

/// Whether a file (already read) has a [study] table; false when it is not even valid TOML.
[[nodiscard]] bool has_study_table(const std::string& text);

/// The names of the run metrics a study can keep statistics of (the run table's metric columns).
[[nodiscard]] std::vector<std::string> study_metric_names();

/// Sets the study's sea state on a case model: hs, tp (tz and t1 cleared) and heading of its spectrum.
void apply_sea_state(model::Model& model, const study::SeaState& sea_state);

}  // namespace seacable::io

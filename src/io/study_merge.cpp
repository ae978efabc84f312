// SPDX-License-Identifier: MIT
// Merging slice files: every check first, so a bad set of files writes nothing.
#include "seacable/io/study_merge.hpp"

#include <algorithm>
#include <map>

#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"

namespace seacable::io {
namespace {

struct SliceFile {
  std::filesystem::path path;
  study::Slice slice;
  std::vector<study::RunRow> rows;  ///< the runs of its slice, in order
};

SliceFile read_slice(const std::filesystem::path& path, const StudyInput& input, const study::Plan& plan) {
  const std::string name = "'" + path.string() + "'";
  if (!std::filesystem::exists(path)) {
    if (std::filesystem::exists(ResultsFile::partial_path_for(path)))
      throw ResultsError(name +
                         " is not finished: only its .partial exists (resume that slice's job with "
                         "--resume, then merge)");
    throw ResultsError(name + " does not exist");
  }
  const auto file = hdf5::File::open(path, hdf5::File::Access::read_only);
  if (!file.contains("study")) throw ResultsError(name + " is not a study's results file");
  const auto group = file.open_group("study");
  if (group.string_attribute("digest") != study_digest(input, plan))
    throw ResultsError(name + " was written by another study (digest " + group.string_attribute("digest") +
                       ", this study's is " + study_digest(input, plan) + ")");
  if (!group.has_attribute("slice_count"))
    throw ResultsError(name + " holds the whole study, not a slice: it needs no merge");
  SliceFile out{path, {group.int_attribute("slice_index"), group.int_attribute("slice_count")}, {}};
  if (group.int_attribute("slice_complete") == 0)
    throw ResultsError(name + " (slice " + std::to_string(out.slice.index) + "/" +
                       std::to_string(out.slice.count) + ") is not complete");
  const std::int64_t first = out.slice.first(plan.runs()), end = out.slice.end(plan.runs());
  out.rows = group.open_row_table("runs", run_row_type())
                 .read(static_cast<std::uint64_t>(first), static_cast<std::uint64_t>(end - first));
  for (const auto& row : out.rows)
    if (row.status != static_cast<std::int32_t>(study::RunState::ok) &&
        row.status != static_cast<std::int32_t>(study::RunState::failed))
      throw ResultsError(name + ": run " + std::to_string(row.run_id) + " of its slice has no result");
  return out;
}

}  // namespace

StudyResults merge_slices(const std::filesystem::path& output, const Provenance& provenance,
                          const StudyInput& input, const study::Plan& plan,
                          const std::vector<std::filesystem::path>& slices) {
  if (slices.empty()) throw ResultsError("no slice files to merge");
  std::map<std::int64_t, SliceFile> by_index;
  std::int64_t count = 0;
  for (const auto& path : slices) {
    auto s = read_slice(path, input, plan);
    if (count == 0) count = s.slice.count;
    if (s.slice.count != count)
      throw ResultsError("'" + path.string() + "' is a slice of " + std::to_string(s.slice.count) +
                         ", the others of " + std::to_string(count));
    const auto index = s.slice.index;
    if (const auto seen = by_index.find(index); seen != by_index.end())
      throw ResultsError("'" + path.string() + "' and '" + seen->second.path.string() + "' are both slice " +
                         std::to_string(index) + "/" + std::to_string(count));
    by_index.emplace(index, std::move(s));
  }
  std::string missing;
  for (std::int64_t k = 1; k <= count; ++k)
    if (!by_index.contains(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  if (!missing.empty())
    throw ResultsError("slice(s) " + missing + " of " + std::to_string(count) + " missing: merge needs all");

  auto results = StudyResults::create(output, provenance, input, plan);
  for (const auto& [index, s] : by_index)
    for (const auto& row : s.rows)
      results.write(row);
  return results;
}

}  // namespace seacable::io

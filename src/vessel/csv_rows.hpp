// SPDX-License-Identifier: MIT
// Numeric CSV tables with a fixed header, as the vessel data files are written (private to vessel).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace seacable::vessel::detail {

struct CsvRow {
  std::size_t line = 0;  ///< 1-based line in the file, for messages
  std::vector<double> values;
};

/// Rows of numbers after a header that must list exactly `columns` (comma-separated, spaces ignored).
/// Blank lines and lines starting with '#' are skipped. Throws std::runtime_error "file:line: ..." for a
/// missing file, a wrong header, a wrong number of fields or a field that is not a finite number.
[[nodiscard]] std::vector<CsvRow> read_numeric_csv(const std::filesystem::path& file,
                                                   const std::vector<std::string>& columns);

/// "file:line: message", for errors found after reading.
[[nodiscard]] std::string at_line(const std::filesystem::path& file, std::size_t line,
                                  const std::string& message);

}  // namespace seacable::vessel::detail

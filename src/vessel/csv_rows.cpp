// SPDX-License-Identifier: MIT
// A strict reader of numeric CSV tables: every problem names its line.
#include "csv_rows.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace seacable::vessel::detail {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string joined(const std::vector<std::string>& columns) {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i)
    out += (i ? "," : "") + columns[i];
  return out;
}

}  // namespace

std::string at_line(const std::filesystem::path& file, std::size_t line, const std::string& message) {
  return file.string() + ":" + std::to_string(line) + ": " + message;
}

std::vector<CsvRow> read_numeric_csv(const std::filesystem::path& file,
                                     const std::vector<std::string>& columns) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(at_line(file, 0, "cannot open the file for reading"));
  std::vector<CsvRow> rows;
  bool header_seen = false;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    const std::string t = trim(text);
    if (t.empty() || t.front() == '#') continue;
    const auto fields = split(t);
    if (!header_seen) {
      if (fields != columns)
        throw std::runtime_error(
            at_line(file, line, "expected the header " + joined(columns) + ", found " + t));
      header_seen = true;
      continue;
    }
    if (fields.size() != columns.size())
      throw std::runtime_error(at_line(
          file, line,
          "expected " + std::to_string(columns.size()) + " fields, found " + std::to_string(fields.size())));
    CsvRow row{line, {}};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double x = 0.0;
      const auto& f = fields[i];
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), x);
      if (error != std::errc() || end != f.data() + f.size() || !std::isfinite(x))
        throw std::runtime_error(
            at_line(file, line, columns[i] + " = \"" + f + "\": expected a finite number"));
      row.values.push_back(x);
    }
    rows.push_back(std::move(row));
  }
  if (!header_seen) throw std::runtime_error(at_line(file, 0, "no header line " + joined(columns)));
  if (rows.empty()) throw std::runtime_error(at_line(file, 0, "no data rows"));
  return rows;
}

}  // namespace seacable::vessel::detail

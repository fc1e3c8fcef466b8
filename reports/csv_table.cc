#include "reports/csv_table.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "data/atomic_file.h"

namespace cmerl {

namespace {
std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}
}  // namespace

bool CsvTable::Read(const std::string& path, CsvTable* out, std::string* error) {
  const std::string text = ReadFileText(path);
  if (text.empty()) {
    *error = "cannot read " + path;
    return false;
  }
  return Parse(text, path, out, error);
}

bool CsvTable::Parse(const std::string& text, const std::string& path, CsvTable* out,
                     std::string* error) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) {
    *error = path + ": empty";
    return false;
  }
  const std::vector<std::string> header = Split(line);
  CsvTable t;
  for (const auto& h : header) t.columns_[h];
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = Split(line);
    if (cells.size() != header.size()) {
      *error = path + ": row " + std::to_string(t.rows_ + 2) + " has " +
               std::to_string(cells.size()) + " cells, header has " +
               std::to_string(header.size());
      return false;
    }
    for (size_t i = 0; i < cells.size(); ++i) t.columns_[header[i]].push_back(cells[i]);
    ++t.rows_;
  }
  *out = std::move(t);
  return true;
}

const std::string& CsvTable::Text(const std::string& column, int row) const {
  return columns_.at(column).at(row);
}

double CsvTable::Number(const std::string& column, int row) const {
  const std::string& s = Text(column, row);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return (end == s.c_str() || *end != '\0') ? NAN : v;
}

int CsvTable::Count(const std::string& column, int row) const {
  const double v = Number(column, row);
  return v >= 0.0 && v <= std::numeric_limits<int>::max() && v == std::floor(v)
             ? static_cast<int>(v)
             : -1;
}

}  // namespace cmerl

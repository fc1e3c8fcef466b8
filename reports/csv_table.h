#pragma once
// A CSV file with a header row, read into named columns (the results files are simple: no
// quoting, comma separated).
#include <map>
#include <string>
#include <vector>

namespace cmerl {

class CsvTable {
 public:
  static bool Read(const std::string& path, CsvTable* out, std::string* error);
  // `text` is the file's contents; `path` names it in messages.
  static bool Parse(const std::string& text, const std::string& path, CsvTable* out,
                    std::string* error);
  int rows() const { return rows_; }
  bool Has(const std::string& column) const { return columns_.count(column) > 0; }
  const std::string& Text(const std::string& column, int row) const;
  double Number(const std::string& column, int row) const;  // NaN when not a number
  // A whole number in [0, INT_MAX] (an iteration, a count of samples or seeds), else -1: a
  // damaged cell never reaches an int conversion, which is undefined beyond int's range.
  int Count(const std::string& column, int row) const;

 private:
  std::map<std::string, std::vector<std::string>> columns_;
  int rows_ = 0;
};

}  // namespace cmerl

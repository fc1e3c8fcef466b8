#pragma once
// How numbers are printed in results files and the report (one place, so a column prints the
// same wherever it is written).
#include <cstdio>
#include <string>

namespace cmerl {

// "%.*f": `decimals` digits after the point (seconds, table cells).
inline std::string Fixed(double x, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

// "%.*g": `digits` significant digits (results.csv: 12, so goldens compare as text).
inline std::string Significant(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace cmerl

// The results files' reader (reports/csv_table.h), on the damaged cells the fuzzer found.
#include "reports/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cmerl {
namespace {

TEST(CsvTable, CountIsAWholeNumberInIntsRangeOrMinusOne) {
  CsvTable t;
  std::string error;
  ASSERT_TRUE(CsvTable::Parse("iteration,return\n3,1.5\n1e300,2\nnan,3\n-1,4\n2.5,5\nx,6\n",
                              "results.csv", &t, &error))
      << error;
  EXPECT_EQ(t.Count("iteration", 0), 3);
  for (int r = 1; r < t.rows(); ++r) EXPECT_EQ(t.Count("iteration", r), -1) << "row " << r;
  EXPECT_TRUE(std::isnan(t.Number("iteration", 5)));
}

}  // namespace
}  // namespace cmerl

#include "backends/base/capacity.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace cmerl {
namespace {

// The VmFlags of the mapping that holds `address` (/proc/self/smaps), "" when none does.
std::string VmFlagsAt(const void* address) {
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(':') > line.find(' ')) {
      inside = lo <= a && a < hi;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

TEST(ReserveTopLeft, KeepsTheBlockAndGrowsByAQuarter) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(40, 30);
  const Eigen::MatrixXd before = m;
  ReserveTopLeft(&m, 44, 30);
  EXPECT_EQ(m.rows(), 50);  // 40 + 40/4: headroom past the 44 asked for
  EXPECT_EQ(m.cols(), 30);
  EXPECT_TRUE(m.topLeftCorner(40, 30) == before);
  const double* same = m.data();
  ReserveTopLeft(&m, 50, 30);  // fits: no new buffer
  EXPECT_EQ(m.data(), same);
}

// A grown buffer's whole 2 MiB pages are advised as transparent huge pages (the mapping's
// VmFlags gain "hg"); the partial pages at its ends are not, nor is a buffer under 2 MiB.
TEST(ReserveTopLeft, AdvisesTheGrownBufferAsHugePages) {
  Eigen::MatrixXd m(8, 8);
  ReserveTopLeft(&m, 3000, 3000);  // 72 MB: a mapping of its own
  const auto begin = reinterpret_cast<std::uintptr_t>(m.data());
  const std::uintptr_t huge = std::uintptr_t{2} << 20;
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1);
  EXPECT_NE(VmFlagsAt(reinterpret_cast<void*>(first + huge)).find(" hg"), std::string::npos)
      << VmFlagsAt(reinterpret_cast<void*>(first + huge));
  if (begin != first) {
    EXPECT_EQ(VmFlagsAt(m.data()).find(" hg"), std::string::npos) << VmFlagsAt(m.data());
  }
  Eigen::MatrixXd small(8, 8);
  ReserveTopLeft(&small, 100, 100);  // 80 kB: no whole huge page inside
  EXPECT_EQ(VmFlagsAt(small.data()).find(" hg"), std::string::npos);
}

}  // namespace
}  // namespace cmerl

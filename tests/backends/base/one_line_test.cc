#include "backends/base/one_line.h"

#include <gtest/gtest.h>

namespace cmerl {
namespace {

// A parser's message quoting the input ("unknown escape character: \n") stays on one line.
TEST(OneLine, ControlCharactersBecomeEscapes) {
  EXPECT_EQ(OneLine("plain text, 1.5 σ"), "plain text, 1.5 σ");
  EXPECT_EQ(OneLine(std::string("a\nb\rc\td\x01") + '\x7f'), "a\\nb\\rc\\td\\x01\\x7f");
}

}  // namespace
}  // namespace cmerl

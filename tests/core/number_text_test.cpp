// The numbers of the reports: fixed digits, whole however large, and never a made-up number.
#include "granary/core/number_text.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace granary::core {
namespace {

TEST(FixedText, GivesTheDigitsAskedForAndNotANumberForWhatIsNotFinite) {
  EXPECT_EQ(fixed_text(0.0123456, 4), "0.0123");
  EXPECT_EQ(fixed_text(-2.5, 0), "-2");  // round half to even, as printf
  EXPECT_EQ(fixed_text(1e30, 1).size(), 33u);  // 31 digits, the point and one decimal: not cut short
  EXPECT_EQ(fixed_text(std::numeric_limits<double>::quiet_NaN(), 3), "n/a");
  EXPECT_EQ(fixed_text(std::numeric_limits<double>::infinity(), 3), "n/a");
}

}  // namespace
}  // namespace granary::core

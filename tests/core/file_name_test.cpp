#include "granary/core/file_name.hpp"

#include <gtest/gtest.h>

namespace granary::core {
namespace {

TEST(LowerExtensionTest, IsTheLastExtensionInLowerCaseWithItsDot) {
  EXPECT_EQ(lower_extension("scans/TOP.PCD"), ".pcd");
  EXPECT_EQ(lower_extension("hall.v2.Ply"), ".ply");
  EXPECT_EQ(lower_extension("dir.d/README"), "");
  EXPECT_EQ(lower_extension(""), "");
}

}  // namespace
}  // namespace granary::core

// SPDX-License-Identifier: MIT
#include "dactyl/io/file_util.h"

#include <gtest/gtest.h>

namespace dactyl {
namespace {

TEST(HasExtensionTest, TheNameMustEndInItAndHaveSomethingBefore) {
  EXPECT_TRUE(HasExtension("word.bvh", ".bvh"));
  EXPECT_TRUE(HasExtension("/tmp/a b/hello.tar.gif", ".gif"));
  EXPECT_TRUE(HasExtension("x.bvh", ".bvh"));
  EXPECT_FALSE(HasExtension(".bvh", ".bvh"));  // Nothing before it.
  EXPECT_FALSE(HasExtension("word.bvh.txt", ".bvh"));
  EXPECT_FALSE(HasExtension("wordbvh", ".bvh"));
  EXPECT_TRUE(HasExtension("word.BVH", ".bvh"));  // The case does not count.
  EXPECT_TRUE(HasExtension("Word.Bvh", ".bvh"));
  EXPECT_FALSE(HasExtension(".BVH", ".bvh"));
  EXPECT_FALSE(HasExtension("", ".bvh"));
}

}  // namespace
}  // namespace dactyl

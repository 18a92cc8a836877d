// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "dactyl/io/release_table_io.h"
#include "dactyl/motion/release_table.h"
#include "test_util.h"

namespace dactyl {
namespace {

TEST(ReleaseTableTest, UnlistedPairsPlayTheRelease) {
  ReleaseTable t;
  EXPECT_FALSE(t.IsSkipped("A", "B"));
  t.SetSkipped("A", "B", true);
  EXPECT_TRUE(t.IsSkipped("A", "B"));
  EXPECT_FALSE(t.IsSkipped("B", "A"));  // Ordered pairs.
  t.SetSkipped("A", "B", false);
  EXPECT_FALSE(t.IsSkipped("A", "B"));
  EXPECT_EQ(t.SkipCount(), 0);
}

TEST(ReleaseTableTest, ReadsSkipsAndExplicitReleases) {
  const Result<ReleaseTable> r = ParseReleaseTable(
      "<release-table><skip from='A' to='B'/><release from='B' to='A'/>"
      "<skip from='CH' to='Č'/></release-table>",
      "t.xml");
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  EXPECT_TRUE(r.value->IsSkipped("A", "B"));
  EXPECT_FALSE(r.value->IsSkipped("B", "A"));
  EXPECT_TRUE(r.value->IsSkipped("CH", "Č"));
  EXPECT_EQ(r.value->SkipCount(), 2);
}

TEST(ReleaseTableTest, RoundTripsThroughItsFile) {
  ReleaseTable t;
  t.SetSkipped("A", "B", true);
  t.SetSkipped("Š", "\"&<", true);
  testing::TempDir dir;
  ASSERT_FALSE(SaveReleaseTable(dir.File("release.xml"), t).HasErrors());
  const Result<ReleaseTable> back = LoadReleaseTable(dir.File("release.xml"));
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_EQ(*back.value, t);
  const std::string command = std::string(DACTYL_XMLLINT) + " --noout --dtdvalid '" +
                              testing::SourcePath("alphabets/release-table.dtd") + "' '" +
                              dir.File("release.xml") + "'";
  EXPECT_EQ(std::system(command.c_str()), 0);
}

TEST(ReleaseTableTest, DuplicatePairIsAWarning) {
  const Result<ReleaseTable> r = ParseReleaseTable(
      "<release-table>\n<skip from='A' to='B'/>\n<skip from='A' to='B'/>\n"
      "</release-table>",
      "t.xml");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].ToString(), "t.xml:3: warning: pair A -> B is listed twice (see line 2)");
}

}  // namespace
}  // namespace dactyl

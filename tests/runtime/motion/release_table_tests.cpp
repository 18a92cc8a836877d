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

TEST(ReleaseTableTest, AKindReplacesTheOther) {
  ReleaseTable t;
  t.SetPartial("A", "B", {ChainBit(Chain::kThumb), 0.5f, 0.5f, Stagger::kLate});
  EXPECT_EQ(t.Kind("A", "B"), TransitionKind::kPartial);
  EXPECT_FALSE(t.IsSkipped("A", "B"));
  t.SetSkipped("A", "B", true);
  EXPECT_EQ(t.Kind("A", "B"), TransitionKind::kDirect);
  EXPECT_EQ(t.Partial("A", "B"), nullptr);
  t.SetPartial("A", "B", {ChainBit(Chain::kIndex), 1, 0.5f, Stagger::kNone});
  EXPECT_EQ(t.Kind("A", "B"), TransitionKind::kPartial);
  EXPECT_EQ(t.SkipCount(), 0);
  t.SetSkipped("A", "B", false);  // Plays the whole release again.
  EXPECT_EQ(t.Kind("A", "B"), TransitionKind::kRelease);
  EXPECT_TRUE(t.partial_pairs().empty());
}

TEST(ReleaseTableTest, PartialEntriesRoundTripAndValidate) {
  ReleaseTable t;
  t.SetSkipped("A", "B", true);
  t.SetPartial("A", "C",
               {ChainBit(Chain::kThumb) | ChainBit(Chain::kRing), 0.75f, 0.3f, Stagger::kEarly});
  t.SetPartial("B", "A", {ChainBit(Chain::kPinky), 0, 0.5f, Stagger::kLate});
  t.SetPartial("Š", "\"&<", {kAllChains, 1, 0.5f, Stagger::kNone});
  const std::string text = FormatReleaseTable(t);
  EXPECT_NE(text.find("<partial from=\"A\" to=\"C\" chains=\"thumb ring\" via=\"0.75\" "
                      "at=\"0.3\" stagger=\"early\"/>"),
            std::string::npos)
      << text;
  // In pair order, the kinds interleaved.
  EXPECT_LT(text.find("to=\"B\""), text.find("to=\"C\""));
  EXPECT_LT(text.find("to=\"C\""), text.find("from=\"B\""));
  testing::TempDir dir;
  ASSERT_FALSE(SaveReleaseTable(dir.File("release.xml"), t).HasErrors());
  const Result<ReleaseTable> back = LoadReleaseTable(dir.File("release.xml"));
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_TRUE(back.problems.empty()) << back.problems.ToString();
  EXPECT_EQ(*back.value, t);
  const std::string command = std::string(DACTYL_XMLLINT) + " --noout --dtdvalid '" +
                              testing::SourcePath("alphabets/release-table.dtd") + "' '" +
                              dir.File("release.xml") + "'";
  EXPECT_EQ(std::system(command.c_str()), 0);
}

TEST(ReleaseTableTest, PartialDefaultsAreDocumented) {
  const Result<ReleaseTable> r = ParseReleaseTable(
      "<release-table><partial from='A' to='B' chains=' index\tthumb '/></release-table>", "t.xml");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.problems.empty()) << r.problems.ToString();
  const PartialRelease* p = r.value->Partial("A", "B");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->chains, ChainBit(Chain::kThumb) | ChainBit(Chain::kIndex));
  EXPECT_EQ(p->via, 1);
  EXPECT_EQ(p->at, 0.5f);
  EXPECT_EQ(p->stagger, Stagger::kNone);
}

// Each bad entry: an error at its line, and its pair plays the whole
// release; the good ones around it still count.
TEST(ReleaseTableTest, BadPartialEntriesFallBackToTheRelease) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<partial from='A' to='B'/>", "needs a 'chains' attribute"},
      {"<partial from='A' to='B' chains=''/>", "'chains' names no chain"},
      {"<partial from='A' to='B' chains='thumb wrist'/>", "unknown chain 'wrist'"},
      {"<partial from='A' to='B' chains='thumb thumb'/>", "chain 'thumb' is named twice"},
      {"<partial from='A' to='B' chains='thumb' via='1.5'/>",
       "'via' must be a number from 0 to 1, not '1.5'"},
      {"<partial from='A' to='B' chains='thumb' via='nan'/>", "'via' must be a number"},
      {"<partial from='A' to='B' chains='thumb' at='0'/>",
       "'at' must be a number from 0.05 to 0.95, not '0'"},
      {"<partial from='A' to='B' chains='thumb' at='half'/>", "'at' must be a number"},
      {"<partial from='A' to='B' chains='thumb' stagger='soon'/>",
       "'stagger' must be none, late or early, not 'soon'"},
  };
  for (const auto& [entry, message] : cases) {
    const Result<ReleaseTable> r = ParseReleaseTable(
        "<release-table>\n<skip from='C' to='D'/>\n" + entry + "\n</release-table>", "t.xml");
    ASSERT_TRUE(r.value.has_value()) << entry;
    ASSERT_EQ(r.problems.size(), 1u) << entry << r.problems.ToString();
    const std::string text = r.problems[0].ToString();
    EXPECT_EQ(text.rfind("t.xml:3: error: <partial> A -> B: ", 0), 0u) << text;
    EXPECT_NE(text.find(message), std::string::npos) << text;
    EXPECT_NE(text.find("the pair plays the whole release"), std::string::npos) << text;
    EXPECT_EQ(r.value->Kind("A", "B"), TransitionKind::kRelease) << entry;
    EXPECT_TRUE(r.value->IsSkipped("C", "D"));
  }
}

TEST(ReleaseTableTest, APairListedAsTwoKindsIsAnError) {
  const Result<ReleaseTable> r = ParseReleaseTable(
      "<release-table>\n<skip from='A' to='B'/>\n<partial from='A' to='B' chains='thumb'/>\n"
      "</release-table>",
      "t.xml");
  ASSERT_TRUE(r.value.has_value());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].ToString(),
            "t.xml:3: error: pair A -> B is both skipped and partial (see line 2)");
  EXPECT_EQ(r.value->Kind("A", "B"), TransitionKind::kDirect);  // The first stands.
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

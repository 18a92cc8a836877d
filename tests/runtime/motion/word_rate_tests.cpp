// SPDX-License-Identifier: MIT
// How fast the bundled international alphabet spells: each of 300 common
// words (tests/data/common_words.txt) at speed 1, timed as `dactyl spell`
// times it (letters / duration, the word-final hold and release included),
// with the table's transitions against every release played and every
// release skipped. The numbers are in docs/collisions.md ("Partial
// releases"); run `ctest -R WordRate -V` to print them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl {
namespace {

std::vector<std::string> CommonWords() {
  std::ifstream in(testing::SourcePath("tests/data/common_words.txt"));
  std::vector<std::string> words;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') words.push_back(line);
  }
  return words;
}

struct Rate {
  double mean, p10;
};

// Letters per second of each text spelled alone, their mean and 10th
// percentile.
Rate RateOf(const std::vector<std::string>& texts, const Alphabet& a,
            SpellOptions::Releases releases) {
  SpellOptions options;
  options.releases = releases;
  std::vector<double> rates;
  for (const std::string& text : texts) {
    const Timeline t = Spell(text, a, options).timeline;
    rates.push_back(static_cast<double>(t.letters.size()) / t.Duration());
  }
  std::sort(rates.begin(), rates.end());
  return {std::accumulate(rates.begin(), rates.end(), 0.0) / rates.size(),
          rates[rates.size() / 10]};
}

TEST(WordRateTest, PartialReleasesSpellCommonWordsFaster) {
  const std::vector<std::string> words = CommonWords();
  ASSERT_GE(words.size(), 200u);
  const Alphabet a = *LoadAlphabet(testing::SourcePath("alphabets/international")).value;
  using Releases = SpellOptions::Releases;
  const Rate table = RateOf(words, a, Releases::kTable);
  Alphabet no_partial = a;  // The table with its partial pairs released.
  for (const auto& [pair, partial] : a.release_table.partial_pairs()) {
    no_partial.release_table.SetSkipped(pair.first, pair.second, false);
  }
  const Rate before = RateOf(words, no_partial, Releases::kTable);
  const Rate played = RateOf(words, a, Releases::kAlwaysPlay);
  const Rate skipped = RateOf(words, a, Releases::kAlwaysSkip);
  std::printf("%zu words, letters/s (mean, 10th percentile):\n", words.size());
  std::printf("  the table:                    %.2f  %.2f\n", table.mean, table.p10);
  std::printf("  its partial pairs released:   %.2f  %.2f\n", before.mean, before.p10);
  std::printf("  every release played:         %.2f  %.2f\n", played.mean, played.p10);
  std::printf("  every release skipped (bound): %.2f  %.2f\n", skipped.mean, skipped.p10);
  EXPECT_GT(table.mean, before.mean + 0.1);
  EXPECT_GE(table.mean, 3.25);  // What this table measured: a regression guard.
  EXPECT_LE(table.mean, skipped.mean);

  const std::vector<std::string> sentences = {"the quick brown fox", "jumps over the lazy dog",
                                              "Zuzana"};
  for (const std::string& s : sentences) {
    const Rate now = RateOf({s}, a, Releases::kTable);
    const Rate then = RateOf({s}, no_partial, Releases::kTable);
    std::printf("  \"%s\": %.2f letters/s (%.2f without partial releases, x%.3f)\n", s.c_str(),
                now.mean, then.mean, now.mean / then.mean);
    EXPECT_GT(now.mean, then.mean) << s;
  }
}

}  // namespace
}  // namespace dactyl

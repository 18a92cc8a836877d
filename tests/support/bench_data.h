// SPDX-License-Identifier: MIT
// The bundled data the benchmarks run on, loaded once: the hand model, the
// fixture and the international alphabet. Header-only: DACTYL_SOURCE_DIR
// comes from the including target.
#ifndef DACTYL_TESTS_SUPPORT_BENCH_DATA_H_
#define DACTYL_TESTS_SUPPORT_BENCH_DATA_H_

#include <string>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/hand_model_io.h"

namespace dactyl::testing {

inline std::string SourceFile(const std::string& relative) {
  return std::string(DACTYL_SOURCE_DIR) + "/" + relative;
}

inline const HandModel& BenchHand() {
  static const HandModel hand = *LoadHandModel(SourceFile("assets/hand/hand.json")).value;
  return hand;
}

inline const Alphabet& BenchFixture() {
  static const Alphabet alphabet = *LoadAlphabet(SourceFile("tests/data/fixture")).value;
  return alphabet;
}

inline const Alphabet& BenchInternational() {
  static const Alphabet alphabet = *LoadAlphabet(SourceFile("alphabets/international")).value;
  return alphabet;
}

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_SUPPORT_BENCH_DATA_H_

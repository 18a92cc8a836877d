// SPDX-License-Identifier: MIT
// dactyl_save_helper SRC DST: loads the alphabet in SRC and saves it into
// DST, as the editor's Ctrl+S does. The crash-safety test kills it at each
// write, fsync and rename (strace fault injection).
#include <cstdio>

#include "dactyl/io/alphabet_io.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fputs("usage: dactyl_save_helper SRC DST\n", stderr);
    return 2;
  }
  const dactyl::Result<dactyl::Alphabet> a = dactyl::LoadAlphabet(argv[1]);
  if (!a.value) {
    std::fputs(a.problems.ToString().c_str(), stderr);
    return 1;
  }
  const dactyl::Problems p = dactyl::SaveAlphabet(argv[2], *a.value);
  if (p.HasErrors()) {
    std::fputs(p.ToString().c_str(), stderr);
    return 1;
  }
  return 0;
}

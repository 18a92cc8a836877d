// SPDX-License-Identifier: MIT
// spell_word WORD: spells WORD with the installed international alphabet
// and prints its timeline, through Dactyl's public headers only. Built
// against an installed Dactyl by the install and package tests.
#include <cstdio>
#include <string>

#include "dactyl/gl/camera.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/motion/speller.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: spell_word WORD\n", stderr);
    return 2;
  }
  // The data folder the CMake package names (Dactyl_DATA_DIR).
  const std::string dir = dactyl::ResolveAlphabetDir("international", DACTYL_DATA_DIR);
  const dactyl::Result<dactyl::Alphabet> alphabet = dactyl::LoadAlphabet(dir);
  if (!alphabet.ok()) {
    std::fprintf(stderr, "%s: cannot load the alphabet:\n%s", dir.c_str(),
                 alphabet.problems.ToString().c_str());
    return 1;
  }
  int loaded = 0;
  for (const dactyl::Letter& letter : alphabet.value->letters) loaded += letter.loaded;
  std::printf("alphabet: %s (%d letters)\n", dir.c_str(), loaded);

  const dactyl::SpellResult spelled = dactyl::Spell(argv[1], *alphabet.value);
  for (const dactyl::TimelineLetter& l : spelled.timeline.letters) {
    std::printf("letter %s start %.3f duration %.3f\n",
                alphabet.value->letters[l.letter_id].name.c_str(), l.start, l.end - l.start);
  }
  std::printf("%zu letters in %.3f s, %zu characters not spelled\n",
              spelled.timeline.letters.size(), spelled.timeline.Duration(), spelled.skipped.size());

  // Dactyl::gl and its GLM headers: the viewer's camera (no GL context).
  const dactyl::gl::Camera camera;
  const glm::vec3 eye = camera.Eye();
  std::printf("camera: %s view from (%.3f, %.3f, %.3f)\n",
              std::string(dactyl::gl::ViewName(dactyl::gl::View::kViewer)).c_str(), eye.x, eye.y,
              eye.z);
  return spelled.skipped.empty() ? 0 : 1;
}

// SPDX-License-Identifier: MIT
// dactyl_editor_save_helper SRC DST: the editor's own save of several
// files. DST (an alphabet) is opened as the editor opens it; every letter,
// the release table and the settings of SRC are put into the document as
// edits; then the editor's save (AlphabetFiles) writes what changed. When
// DST holds no alphabet yet, SRC is saved into it whole. The crash-safety
// test kills it at each write, fsync and rename (strace fault injection).
#include <sys/stat.h>

#include <cstdio>

#include "dactyl/editor/alphabet_files.h"
#include "dactyl/editor/history.h"
#include "dactyl/io/alphabet_io.h"

int main(int argc, char** argv) {
  using namespace dactyl;
  if (argc != 3) {
    std::fputs("usage: dactyl_editor_save_helper SRC DST\n", stderr);
    return 2;
  }
  const Result<Alphabet> src = LoadAlphabet(argv[1]);
  if (!src.value || src.problems.HasErrors()) {
    std::fputs(src.problems.ToString().c_str(), stderr);
    return 1;
  }
  struct stat st;
  if (stat(JoinPath(argv[2], kManifestFileName).c_str(), &st) != 0) {
    const Problems p = SaveAlphabet(argv[2], *src.value);
    std::fputs(p.ToString().c_str(), stderr);
    return p.HasErrors() ? 1 : 0;
  }
  FileStamps stamps;
  const Result<Alphabet> dst = LoadAlphabet(argv[2], &stamps);
  if (!dst.value) return 1;
  editor::Document doc(*dst.value, argv[2]);
  editor::AlphabetFiles files(doc, stamps);
  editor::History history;
  history.Execute(doc, editor::ReplaceSettings(doc, *src.value, "settings"));
  history.Execute(doc, editor::ReplaceReleaseTable(doc.alphabet().release_table,
                                                   src.value->release_table, "table"));
  for (const Letter& letter : src.value->letters) {
    const int i = doc.alphabet().FindLetter(letter.name);
    if (i < 0) return 1;  // The same letters in both versions.
    history.Execute(doc, editor::ReplaceGesture(doc.IdAt(i), doc.alphabet().letters[i].gesture,
                                                letter.gesture, "gesture"));
  }
  const editor::AlphabetFiles::Outcome out = files.Save(doc, false);
  if (!out.saved()) {
    std::fputs(out.problems.ToString().c_str(), stderr);
    return 1;
  }
  return 0;
}

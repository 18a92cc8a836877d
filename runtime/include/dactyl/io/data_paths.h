// SPDX-License-Identifier: MIT
// Finding the bundled data (alphabets/ and assets/) from a program.
#ifndef DACTYL_IO_DATA_PATHS_H_
#define DACTYL_IO_DATA_PATHS_H_

#include <string>

namespace dactyl {

// The folder holding alphabets/ and assets/. In order: `explicit_dir` when
// not empty; the DACTYL_DATA environment variable; the program's own folder
// (a zip-style tree: the program with alphabets/ and assets/ beside it);
// <exe_dir>/../share/dactyl (an installed prefix, wherever it was moved);
// the source tree the program was built from. <exe_dir> is the folder of
// the program's real file, symbolic links resolved. Empty when none of them
// holds the data.
std::string FindDataDir(const std::string& explicit_dir = "");

// An alphabet folder: `arg` itself when it exists (a folder without
// alphabet.json too: the loader then reports the missing manifest); only a
// plain name that is no existing path means the bundled
// <data_dir>/alphabets/<arg>, when that holds alphabet.json; `arg`
// unchanged otherwise (the loader then reports it missing).
std::string ResolveAlphabetDir(const std::string& arg, const std::string& data_dir);

// The bundled hand model, <data_dir>/assets/hand/hand.json.
std::string DefaultHandModelPath(const std::string& data_dir);
// The bundled skinned hand: DATA/assets/hand/skin.glb.
std::string DefaultHandSkinPath(const std::string& data_dir);

}  // namespace dactyl

#endif  // DACTYL_IO_DATA_PATHS_H_

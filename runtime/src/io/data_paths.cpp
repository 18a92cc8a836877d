// SPDX-License-Identifier: MIT
#include "dactyl/io/data_paths.h"

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"

#ifndef DACTYL_SOURCE_DATA_DIR
#define DACTYL_SOURCE_DATA_DIR ""
#endif

namespace dactyl {
namespace {

bool Exists(const std::string& path) { return StatPath(path).exists; }

bool HoldsData(const std::string& dir) {
  return !dir.empty() && Exists(JoinPath(dir, "alphabets")) && Exists(JoinPath(dir, "assets"));
}

}  // namespace

std::string FindDataDir(const std::string& explicit_dir) {
  if (!explicit_dir.empty()) return explicit_dir;
  if (std::string env = EnvironmentVariable("DACTYL_DATA"); !env.empty()) return env;
  // The program's real file (symbolic links resolved: /proc/self/exe,
  // GetModuleFileNameW), so a tree copied or moved anywhere still finds
  // its data.
  const std::string exe_dir = ExecutableDir();
  if (!exe_dir.empty()) {
    // A zip-style tree: alphabets/ and assets/ beside the program.
    if (HoldsData(exe_dir)) return exe_dir;
    // An installed prefix: <prefix>/bin/dactyl, <prefix>/share/dactyl.
    const std::string installed = exe_dir + "/../share/dactyl";
    if (HoldsData(installed)) return installed;
  }
  if (HoldsData(DACTYL_SOURCE_DATA_DIR)) return DACTYL_SOURCE_DATA_DIR;
  return "";
}

std::string ResolveAlphabetDir(const std::string& arg, const std::string& data_dir) {
  // An existing folder (or file) is what the user means, even without a
  // manifest: swapping it for the bundled alphabet of the same name would
  // let --write replace the bundled files.
  if (Exists(arg)) return arg;
  if (!data_dir.empty() && IsSafeFileName(arg)) {
    const std::string bundled = JoinPath(JoinPath(data_dir, "alphabets"), arg);
    if (Exists(JoinPath(bundled, kManifestFileName))) return bundled;
  }
  return arg;
}

std::string DefaultHandModelPath(const std::string& data_dir) {
  return JoinPath(data_dir, "assets/hand/hand.json");
}

std::string DefaultHandSkinPath(const std::string& data_dir) {
  return JoinPath(data_dir, "assets/hand/skin.glb");
}

}  // namespace dactyl

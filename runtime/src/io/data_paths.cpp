// SPDX-License-Identifier: MIT
#include "dactyl/io/data_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/file_util.h"

#ifndef DACTYL_SOURCE_DATA_DIR
#define DACTYL_SOURCE_DATA_DIR ""
#endif

namespace dactyl {
namespace {

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

bool HoldsData(const std::string& dir) {
  return !dir.empty() && Exists(JoinPath(dir, "alphabets")) && Exists(JoinPath(dir, "assets"));
}

std::string ExecutableDir() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return "";
  std::string path(buffer, static_cast<size_t>(n));
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

}  // namespace

std::string FindDataDir(const std::string& explicit_dir) {
  if (!explicit_dir.empty()) return explicit_dir;
  if (const char* env = std::getenv("DACTYL_DATA"); env && *env) return env;
  const std::string exe_dir = ExecutableDir();
  if (!exe_dir.empty()) {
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

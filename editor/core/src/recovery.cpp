// SPDX-License-Identifier: MIT
#include "dactyl/editor/recovery.h"

#include <cstdio>
#include <cstdlib>
#include <functional>

#include "dactyl/editor/user_paths.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"

namespace dactyl::editor {
namespace {

std::string Absolute(const std::string& dir) {
  const std::string real = RealPath(dir);
  return real.empty() ? dir : real;
}

}  // namespace

std::string Recovery::DefaultRoot() { return UserStateDir() + "/recovery"; }

std::string Recovery::FolderFor(const std::string& dir) const {
  const std::string absolute = Absolute(dir);
  char name[32];
  std::snprintf(name, sizeof name, "%016zx", std::hash<std::string>{}(absolute));
  return JoinPath(root_, name);
}

Problems Recovery::Write(const std::string& dir, const Alphabet& alphabet,
                         const ReferenceImages& references) const {
  const std::string folder = FolderFor(dir);
  if (!MakeDirs(folder, 0700)) {
    Problems p;
    p.AddError(folder, 0, "cannot create the recovery folder");
    return p;
  }
  Problems p = SaveAlphabet(folder, alphabet);
  // Paths in it stay relative to `dir`, the alphabet's own folder.
  p.Append(WriteFileIfChanged(JoinPath(folder, kReferencesFileName),
                              FormatReferenceImages(references), nullptr));
  p.Append(WriteFileIfChanged(JoinPath(folder, "SOURCE"), Absolute(dir) + "\n", nullptr));
  return p;
}

std::optional<Alphabet> Recovery::Read(const std::string& dir) const {
  const std::string folder = FolderFor(dir);
  std::string source;
  Problems ignored;
  if (!ReadFile(JoinPath(folder, "SOURCE"), &source, &ignored) || source != Absolute(dir) + "\n") {
    return std::nullopt;
  }
  Result<Alphabet> a = LoadAlphabet(folder);
  if (!a.value) return std::nullopt;
  return std::move(*a.value);
}

std::optional<ReferenceImages> Recovery::ReadReferences(const std::string& dir) const {
  const std::string folder = FolderFor(dir);
  if (!StatPath(JoinPath(folder, kReferencesFileName)).exists) return std::nullopt;
  Result<ReferenceImages> r = LoadReferenceImages(folder);
  if (!r.value) return std::nullopt;
  return std::move(*r.value);
}

void Recovery::Remove(const std::string& dir) const {
  const std::string folder = FolderFor(dir);
  const std::string command = "rm -rf '" + folder + "'";
  if (folder.find('\'') == std::string::npos) std::system(command.c_str());
}

}  // namespace dactyl::editor

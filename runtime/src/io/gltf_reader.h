// SPDX-License-Identifier: MIT
// The container side of glTF 2.0 for the skin loader: a .glb's chunks or a
// .gltf's JSON, its buffers (the BIN chunk, files beside it, data URIs) and
// bounds-checked accessors. Every failure is an error naming the file; no
// read goes past a buffer.
#ifndef DACTYL_SRC_IO_GLTF_READER_H_
#define DACTYL_SRC_IO_GLTF_READER_H_

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dactyl/problem.h"

namespace dactyl::internal {

struct Gltf {
  std::string path;
  std::string dir;  // Folder of external buffers.
  Problems* problems = nullptr;
  nlohmann::json doc;
  std::string_view bin;  // The glb's BIN chunk (into the caller's bytes).
  bool has_bin = false;
  std::vector<std::optional<std::string>> buffers;  // Loaded on first use.

  // Adds an error naming the file; returns false.
  bool Error(const std::string& message) const {
    problems->AddError(path, 0, message);
    return false;
  }
};

// Splits a glb into its JSON and BIN chunks, or parses glTF JSON text; checks
// asset.version and the required extensions. `bytes` must outlive `g`.
bool ReadContainer(std::string_view bytes, Gltf* g);

// A non-negative JSON integer below 2^53.
bool GetUint(const nlohmann::json& j, uint64_t* out);

// obj[key] as an index or size: `dflt` when absent (no `dflt`: required);
// false after an error when missing or wrong. `what` starts the message.
bool GetField(const Gltf& g, const nlohmann::json& obj, const char* key,
              std::optional<uint64_t> dflt, const std::string& what, uint64_t* out);

// doc[array][i] when it is an object, or null after an error.
const nlohmann::json* Element(const Gltf& g, const char* array, uint64_t i,
                              const std::string& what);

// The bytes of buffer i (byteLength of them), or null after an error.
const std::string* Buffer(Gltf& g, uint64_t i, const std::string& what);

// What a use of an accessor allows.
enum class Kind {
  kFloats,   // Positions, normals: float, or (quantised) integers.
  kWeights,  // Float, or normalised unsigned bytes or shorts.
  kIndices,  // Unsigned bytes, shorts or ints, not normalised.
  kMatrix,   // Float only.
};

// Reads accessor `index`, which must be of `type` ("VEC3", ...) with `comps`
// components, into `out` (count * comps values, normalised integers mapped
// to 0..1 or -1..1) and its element count into `count`; false after an
// error. `use` says what it is for ("POSITION of primitive 0").
bool ReadAccessor(Gltf& g, uint64_t index, const char* type, int comps, Kind kind,
                  const std::string& use, std::vector<double>* out, uint64_t* count);

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_IO_GLTF_READER_H_

// SPDX-License-Identifier: MIT
#include "io/gltf_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "dactyl/io/file_util.h"
#include "io/json_util.h"

namespace dactyl::internal {

using nlohmann::json;

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;
constexpr uint64_t kMaxCount = 1u << 26;      // Elements of one accessor.
constexpr uint64_t kMaxZeroCount = 1u << 20;  // ... of one without data.

uint32_t ReadU32(std::string_view bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;  // glb is little-endian, as every machine we build for.
}

}  // namespace

bool GetUint(const json& j, uint64_t* out) {
  if (!j.is_number_integer()) return false;
  if (j.is_number_unsigned()) {
    *out = j.get<uint64_t>();
  } else {
    const int64_t v = j.get<int64_t>();
    if (v < 0) return false;
    *out = uint64_t(v);
  }
  return *out <= (uint64_t(1) << 53);
}

bool GetField(const Gltf& g, const json& obj, const char* key, std::optional<uint64_t> dflt,
              const std::string& what, uint64_t* out) {
  if (!obj.is_object() || !obj.contains(key)) {
    if (dflt) {
      *out = *dflt;
      return true;
    }
    return g.Error(what + ": missing '" + key + "'");
  }
  if (!GetUint(obj[key], out)) return g.Error(what + ": '" + key + "' must be an index or size");
  return true;
}

const json* Element(const Gltf& g, const char* array, uint64_t i, const std::string& what) {
  if (!g.doc.contains(array) || !g.doc[array].is_array() || i >= g.doc[array].size()) {
    g.Error(what + " names " + array + "[" + std::to_string(i) + "], which does not exist");
    return nullptr;
  }
  const json& e = g.doc[array][i];
  if (!e.is_object()) {
    g.Error(std::string(array) + "[" + std::to_string(i) + "] is not an object");
    return nullptr;
  }
  return &e;
}

namespace {

bool Base64Decode(std::string_view in, std::string* out) {
  out->clear();
  uint32_t acc = 0;
  int bits = 0;
  for (char ch : in) {
    int v;
    if (ch >= 'A' && ch <= 'Z') {
      v = ch - 'A';
    } else if (ch >= 'a' && ch <= 'z') {
      v = ch - 'a' + 26;
    } else if (ch >= '0' && ch <= '9') {
      v = ch - '0' + 52;
    } else if (ch == '+' || ch == '-') {
      v = 62;
    } else if (ch == '/' || ch == '_') {
      v = 63;
    } else if (ch == '=') {
      break;
    } else {
      return false;
    }
    acc = (acc << 6) | uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out->push_back(char((acc >> bits) & 0xFF));
    }
  }
  return true;
}

std::string PercentDecode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(uint8_t(s[i + 1])) &&
        std::isxdigit(uint8_t(s[i + 2]))) {
      out.push_back(char(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

}  // namespace

const std::string* Buffer(Gltf& g, uint64_t i, const std::string& what) {
  const json* b = Element(g, "buffers", i, what);
  if (b == nullptr) return nullptr;
  if (g.buffers.size() <= i) g.buffers.resize(i + 1);
  if (g.buffers[i]) return &*g.buffers[i];
  const std::string name = "buffer " + std::to_string(i);
  uint64_t length = 0;
  if (!GetField(g, *b, "byteLength", std::nullopt, name, &length)) return nullptr;
  std::string data;
  if (!b->contains("uri")) {
    if (i != 0 || !g.has_bin) {
      g.Error(name + " has no 'uri' and the file has no binary chunk to hold it");
      return nullptr;
    }
    data = std::string(g.bin);
  } else if (!(*b)["uri"].is_string()) {
    g.Error(name + ": 'uri' must be a string");
    return nullptr;
  } else {
    const std::string uri = (*b)["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) {
      const size_t comma = uri.find(',');
      if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos ||
          !Base64Decode(std::string_view(uri).substr(comma + 1), &data)) {
        g.Error(name + ": a data URI must be base64 (data:...;base64,...)");
        return nullptr;
      }
    } else if (uri.find("://") != std::string::npos) {
      g.Error(name + ": only files beside the glTF and data URIs are read, not '" +
              uri.substr(0, 80) + "'");
      return nullptr;
    } else {
      const std::string file = JoinPath(g.dir, PercentDecode(uri));
      if (!ReadFile(file, &data, g.problems)) {
        g.Error(name + ": cannot read its file '" + uri.substr(0, 200) + "'");
        return nullptr;
      }
    }
  }
  if (data.size() < length) {
    g.Error(name + " holds " + std::to_string(data.size()) + " bytes, fewer than its byteLength " +
            std::to_string(length) + " (a truncated file?)");
    return nullptr;
  }
  data.resize(length);
  g.buffers[i] = std::move(data);
  return &*g.buffers[i];
}

namespace {

int ComponentBytes(uint64_t type) {
  switch (type) {
    case 5120:
    case 5121:
      return 1;
    case 5122:
    case 5123:
      return 2;
    case 5125:
    case 5126:
      return 4;
    default:
      return 0;
  }
}

double ReadComponent(const char* p, uint64_t type, bool normalized) {
  switch (type) {
    case 5120: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case 5121: {
      uint8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? v / 255.0 : v;
    }
    case 5122: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case 5123: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case 5125: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

bool ReadAccessor(Gltf& g, uint64_t index, const char* type, int comps, Kind kind,
                  const std::string& use, std::vector<double>* out, uint64_t* count) {
  const std::string what = "accessor " + std::to_string(index) + " (" + use + ")";
  const json* a = Element(g, "accessors", index, use);
  if (a == nullptr) return false;
  if (!a->contains("type") || !(*a)["type"].is_string() ||
      (*a)["type"].get<std::string>() != type) {
    return g.Error(what + " must be of type " + type);
  }
  uint64_t ctype = 0, offset = 0;
  if (!GetField(g, *a, "componentType", std::nullopt, what, &ctype) ||
      !GetField(g, *a, "count", std::nullopt, what, count) ||
      !GetField(g, *a, "byteOffset", 0, what, &offset)) {
    return false;
  }
  const int bytes = ComponentBytes(ctype);
  if (bytes == 0) return g.Error(what + ": unknown componentType " + std::to_string(ctype));
  const bool normalized = a->contains("normalized") && (*a)["normalized"].is_boolean() &&
                          (*a)["normalized"].get<bool>();
  bool allowed = true;
  switch (kind) {
    case Kind::kFloats:
      allowed = ctype != 5125;
      break;
    case Kind::kWeights:
      allowed = ctype == 5126 || (normalized && (ctype == 5121 || ctype == 5123));
      break;
    case Kind::kIndices:
      allowed = !normalized && (ctype == 5121 || ctype == 5123 || ctype == 5125);
      break;
    case Kind::kMatrix:
      allowed = ctype == 5126;
      break;
  }
  if (!allowed) {
    return g.Error(what + ": componentType " + std::to_string(ctype) +
                   (normalized ? " (normalized)" : "") + " is not allowed here");
  }
  if (a->contains("sparse")) return g.Error(what + ": sparse accessors are not supported");
  if (*count == 0 || *count > kMaxCount) {
    return g.Error(what + ": count " + std::to_string(*count) + " must be 1 to " +
                   std::to_string(kMaxCount));
  }
  const uint64_t elem = uint64_t(bytes) * comps;
  if (!a->contains("bufferView")) {  // All zeros (glTF 3.6.2.3).
    if (*count > kMaxZeroCount) {
      return g.Error(what + ": count " + std::to_string(*count) + " without a bufferView");
    }
    out->assign(*count * comps, 0.0);
    return true;
  }
  uint64_t view_index = 0, view_offset = 0, view_length = 0, stride = 0, buffer_index = 0;
  if (!GetField(g, *a, "bufferView", std::nullopt, what, &view_index)) return false;
  const json* v = Element(g, "bufferViews", view_index, what);
  const std::string view_what = "bufferView " + std::to_string(view_index);
  if (v == nullptr || !GetField(g, *v, "buffer", std::nullopt, view_what, &buffer_index) ||
      !GetField(g, *v, "byteOffset", 0, view_what, &view_offset) ||
      !GetField(g, *v, "byteLength", std::nullopt, view_what, &view_length) ||
      !GetField(g, *v, "byteStride", elem, view_what, &stride)) {
    return false;
  }
  const std::string* buffer = Buffer(g, buffer_index, view_what);
  if (buffer == nullptr) return false;
  if (view_offset > buffer->size() || view_length > buffer->size() - view_offset) {
    return g.Error(view_what + " (bytes " + std::to_string(view_offset) + " to " +
                   std::to_string(view_offset + view_length) + ") runs past the end of buffer " +
                   std::to_string(buffer_index) + " (" + std::to_string(buffer->size()) +
                   " bytes)");
  }
  if (stride < elem || stride > 252 + elem) {
    return g.Error(view_what + ": byteStride " + std::to_string(stride) +
                   " is smaller than one element of " + what);
  }
  // Everything below 2^53 and count below 2^26: no overflow.
  const uint64_t needed = offset + (*count - 1) * stride + elem;
  if (offset > view_length || needed > view_length) {
    return g.Error(what + " needs " + std::to_string(needed) + " bytes of " + view_what +
                   ", which has " + std::to_string(view_length));
  }
  out->assign(*count * comps, 0.0);
  const char* base = buffer->data() + view_offset + offset;
  for (uint64_t i = 0; i < *count; ++i) {
    for (int c = 0; c < comps; ++c) {
      const double value =
          ReadComponent(base + i * stride + uint64_t(c) * bytes, ctype, normalized);
      if (!std::isfinite(value)) return g.Error(what + " holds a number that is not finite");
      (*out)[i * comps + c] = value;
    }
  }
  return true;
}

bool ReadContainer(std::string_view bytes, Gltf* g) {
  std::string json_text;
  if (bytes.size() >= 4 && ReadU32(bytes, 0) == kGlbMagic) {
    if (bytes.size() < 20) return g->Error("the glb is truncated: no room for its header");
    if (ReadU32(bytes, 4) != 2) {
      return g->Error("glb version " + std::to_string(ReadU32(bytes, 4)) + ": only 2 is read");
    }
    const uint64_t length = ReadU32(bytes, 8);
    if (length > bytes.size()) {
      return g->Error("the glb is truncated: its header says " + std::to_string(length) +
                      " bytes, the file has " + std::to_string(bytes.size()));
    }
    bytes = bytes.substr(0, length);
    size_t at = 12;
    bool first = true;
    while (at + 8 <= bytes.size()) {
      const uint64_t chunk = ReadU32(bytes, at);
      const uint32_t type = ReadU32(bytes, at + 4);
      if (chunk > bytes.size() - at - 8) {
        return g->Error("the glb is truncated: a chunk of " + std::to_string(chunk) +
                        " bytes runs past the end of the file");
      }
      const std::string_view data = bytes.substr(at + 8, chunk);
      if (first && type != kChunkJson) return g->Error("the glb does not begin with JSON");
      if (first) json_text = std::string(data);
      if (!first && type == kChunkBin && !g->has_bin) {
        g->bin = data;
        g->has_bin = true;
      }
      first = false;
      at += 8 + chunk;
    }
    if (first) return g->Error("the glb is truncated: it has no JSON chunk");
    try {
      g->doc = json::parse(json_text);
    } catch (const json::exception& e) {
      return g->Error(std::string("the glb's JSON is not valid: ") + e.what());
    }
    if (!g->doc.is_object()) return g->Error("the glb's JSON is not an object");
  } else {
    const size_t start = bytes.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos || bytes[start] != '{') {
      return g->Error("not a glTF file (neither a binary .glb nor glTF JSON)");
    }
    json_text = std::string(bytes);
    if (!internal::ParseJsonObject(json_text, g->path, &g->doc, g->problems)) return false;
  }
  const json& asset = g->doc.contains("asset") ? g->doc["asset"] : json();
  if (!asset.is_object() || !asset.contains("version") || !asset["version"].is_string()) {
    return g->Error("not a glTF file: no asset.version");
  }
  const std::string version = asset["version"].get<std::string>();
  if (version.rfind("2.", 0) != 0) {
    return g->Error("glTF version '" + version.substr(0, 20) + "': only 2.x is read");
  }
  if (g->doc.contains("extensionsRequired") && g->doc["extensionsRequired"].is_array()) {
    for (const json& e : g->doc["extensionsRequired"]) {
      if (!e.is_string() || e.get<std::string>() != "KHR_mesh_quantization") {
        return g->Error("the glTF requires extension " +
                        (e.is_string() ? e.get<std::string>() : std::string("?")) +
                        ", which is not supported");
      }
    }
  }
  return true;
}

}  // namespace dactyl::internal

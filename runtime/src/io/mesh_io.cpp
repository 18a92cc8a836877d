// SPDX-License-Identifier: MIT
#include "dactyl/io/mesh_io.h"

#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/file_util.h"

namespace dactyl {
namespace {

constexpr float kMetresPerMillimetre = 0.001f;
// Faces referring to missing vertices are listed one by one up to this
// many; the rest are counted in one more problem.
constexpr int kMaxIndexProblems = 10;

// The line number in a tinyobjloader message ("... line 7.)", "line: 7"),
// or 0 when it names none.
int LineInMessage(const std::string& message) {
  for (size_t at = message.find("line"); at != std::string::npos;
       at = message.find("line", at + 4)) {
    size_t i = at + 4;
    while (i < message.size() && (message[i] == ':' || message[i] == ' ')) ++i;
    int line = 0;
    const auto [end, ec] =
        std::from_chars(message.data() + i, message.data() + message.size(), line);
    if (ec == std::errc() && end != message.data() + i && line > 0) return line;
  }
  return 0;
}

// Calls line(number, text) for each line of `text`; lines end in \n, \r\n or
// \r, as for tinyobjloader.
template <typename F>
void ForEachLine(std::string_view text, F line) {
  int number = 0;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find_first_of("\r\n", begin);
    if (end == std::string_view::npos) end = text.size();
    line(++number, text.substr(begin, end - begin));
    begin = end + 1;
    if (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n') {
      ++begin;
    }
  }
}

// Adds each line of a tinyobjloader message as a problem. Messages that
// ParseObjMesh reports better itself (with the right line) are left out.
void AddMessages(const std::string& text, Severity severity, const std::string& path,
                 Problems* problems) {
  static const char* const kReportedBetter[] = {"Vertex indices out of bounds",
                                                "Vertex normal indices out of bounds",
                                                "Degenerated face found"};
  ForEachLine(text, [&](int, std::string_view message) {
    while (!message.empty() && message.back() == ' ') message.remove_suffix(1);
    // tinyobjloader ends some messages with "\n." or "\n\n".
    if (message.empty() || message == ".") return;
    for (const char* known : kReportedBetter) {
      if (message.substr(0, std::strlen(known)) == known) return;
    }
    const std::string m(message);
    problems->Add({severity, path, LineInMessage(m), m});
  });
}

// Where the statements that make the mesh stand in the text, found by the
// same rules tinyobjloader reads them with, and the numbers it would read
// silently wrong: tinyobjloader turns "nan", "inf" or "1.5e" into 0.
struct ObjStatements {
  std::vector<int> vertex_lines;  // Line of each `v`, in order.
  std::vector<int> normal_lines;  // Line of each `vn`.
  std::vector<int> face_lines;    // Line of each `f` with 3+ corners.
};

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

// Checks the first three numbers of a `v` or `vn` statement.
void CheckNumbers(std::string_view rest, const char* what, const std::string& path, int line,
                  Problems* problems) {
  for (int k = 0; k < 3; ++k) {
    while (!rest.empty() && IsBlank(rest.front())) rest.remove_prefix(1);
    size_t n = 0;
    while (n < rest.size() && !IsBlank(rest[n])) ++n;
    std::string_view token = rest.substr(0, n);
    rest.remove_prefix(n);
    if (token.empty()) {
      problems->AddError(path, line, std::string(what) + " needs three numbers");
      return;
    }
    std::string_view digits = token;
    if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::invalid_argument || end != digits.data() + digits.size()) {
      problems->AddError(path, line,
                         std::string(what) + ": '" + std::string(token) + "' is not a number");
      continue;
    }
    // Too small to tell from 0 is fine; too large is infinite.
    const size_t e = digits.find_first_of("eE");
    const bool tiny = ec == std::errc::result_out_of_range && e != std::string_view::npos &&
                      e + 1 < digits.size() && digits[e + 1] == '-';
    if (!tiny && (ec == std::errc::result_out_of_range || !std::isfinite(value) ||
                  std::fabs(value) > std::numeric_limits<float>::max())) {
      problems->AddError(
          path, line, std::string(what) + ": '" + std::string(token) + "' is not a finite number");
    }
  }
}

ObjStatements ScanObj(std::string_view text, const std::string& path, Problems* problems) {
  ObjStatements found;
  ForEachLine(text, [&](int line, std::string_view s) {
    while (!s.empty() && IsBlank(s.front())) s.remove_prefix(1);
    if (s.size() >= 2 && s[0] == 'v' && IsBlank(s[1])) {
      found.vertex_lines.push_back(line);
      CheckNumbers(s.substr(2), "vertex", path, line, problems);
    } else if (s.size() >= 3 && s[0] == 'v' && s[1] == 'n' && IsBlank(s[2])) {
      found.normal_lines.push_back(line);
      CheckNumbers(s.substr(3), "normal", path, line, problems);
    } else if (s.size() >= 2 && s[0] == 'f' && IsBlank(s[1])) {
      int corners = 0;
      for (size_t i = 1; i < s.size(); ++i) {
        corners += !IsBlank(s[i]) && IsBlank(s[i - 1]);
      }
      if (corners > 255) {
        // tinyobjloader counts a face's corners in a byte.
        problems->AddError(path, line, "face with more than 255 corners");
      } else if (corners >= 3) {
        found.face_lines.push_back(line);
      } else {
        problems->AddWarning(path, line, "face with fewer than three corners ignored");
      }
    }
  });
  return found;
}

// The corners of a mesh's triangles: OBJ vertex and normal indices (-1 for
// a corner without a normal), three per triangle.
struct Triangles {
  std::vector<int> corners;
  std::vector<int> normals;
};

// Splits tinyobjloader's faces into triangles, and reports the faces that
// refer to missing vertices or normals on their lines.
void CollectTriangles(const std::vector<tinyobj::shape_t>& shapes, const ObjStatements& statements,
                      int vertex_count, int normal_count, const std::string& path,
                      Triangles* triangles, Problems* problems) {
  size_t faces = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    faces += shape.mesh.num_face_vertices.size();
  }
  const bool lines_known = faces == statements.face_lines.size();
  int face = 0, index_problems = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    size_t first = 0;
    for (const unsigned char n : shape.mesh.num_face_vertices) {
      const tinyobj::index_t* c = &shape.mesh.indices[first];
      first += n;
      const int line = lines_known ? statements.face_lines[face] : 0;
      ++face;
      bool valid = true;
      for (int k = 0; k < n && valid; ++k) {
        std::string what;
        if (c[k].vertex_index < 0) {
          what = "a vertex before the first";
        } else if (c[k].vertex_index >= vertex_count) {
          what = "vertex " + std::to_string(c[k].vertex_index + 1) + ", but " +
                 std::to_string(vertex_count) + " vertices are defined";
        } else if (c[k].normal_index >= normal_count) {
          what = "normal " + std::to_string(c[k].normal_index + 1) + ", but " +
                 std::to_string(normal_count) + " normals are defined";
        }
        if (what.empty()) continue;
        valid = false;
        if (++index_problems <= kMaxIndexProblems) {
          problems->AddError(path, line, "face refers to " + what);
        }
      }
      if (!valid) continue;
      // A fan: right for the convex faces that meshes are made of.
      for (int k = 1; k + 1 < n; ++k) {
        for (const int i : {0, k, k + 1}) {
          triangles->corners.push_back(c[i].vertex_index);
          triangles->normals.push_back(c[i].normal_index);
        }
      }
    }
  }
  if (index_problems > kMaxIndexProblems) {
    problems->AddError(path, 0,
                       std::to_string(index_problems - kMaxIndexProblems) +
                           " more faces refer to missing vertices or normals");
  }
}

// Hash of a few floats by their bits; -0 is made +0 first so that it merges
// with 0.
template <size_t N>
struct FloatsKey {
  float v[N];
  bool operator==(const FloatsKey& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
};
template <size_t N>
FloatsKey<N> MakeKey(const float (&v)[N]) {
  FloatsKey<N> key;
  for (size_t i = 0; i < N; ++i) key.v[i] = v[i] + 0.0f;
  return key;
}
struct FloatsHash {
  template <size_t N>
  size_t operator()(const FloatsKey<N>& key) const {
    size_t h = 1469598103934665603u;
    for (size_t i = 0; i < N; ++i) {
      uint32_t bits;
      std::memcpy(&bits, &key.v[i], sizeof bits);
      h = (h ^ bits) * 1099511628211u;
    }
    return h;
  }
};

// The position of each OBJ vertex, in metres, and an id shared by the
// vertices that have the same position.
struct Positions {
  std::vector<Vec3> metres;
  std::vector<int> id;  // OBJ vertex -> first OBJ vertex at its position.
};

Positions ConvertPositions(const std::vector<tinyobj::real_t>& mm) {
  Positions out;
  const size_t count = mm.size() / 3;
  out.metres.resize(count);
  out.id.resize(count);
  std::unordered_map<FloatsKey<3>, int, FloatsHash> first;
  for (size_t i = 0; i < count; ++i) {
    const float p[3] = {float(mm[3 * i]) * kMetresPerMillimetre,
                        float(mm[3 * i + 1]) * kMetresPerMillimetre,
                        float(mm[3 * i + 2]) * kMetresPerMillimetre};
    out.metres[i] = {p[0], p[1], p[2]};
    out.id[i] = first.emplace(MakeKey(p), static_cast<int>(i)).first->second;
  }
  return out;
}

// Smooth normals: at each position, the normals of the triangles around it
// weighted by their angle there (which does not depend on how the faces
// were split into triangles). Indexed by position id.
std::vector<Vec3> SmoothNormals(const Positions& positions, const std::vector<int>& corners) {
  std::vector<Vec3> sum(positions.metres.size());
  for (size_t t = 0; t + 2 < corners.size(); t += 3) {
    const int v[3] = {corners[t], corners[t + 1], corners[t + 2]};
    const Vec3 p[3] = {positions.metres[v[0]], positions.metres[v[1]], positions.metres[v[2]]};
    const Vec3 n = Cross(p[1] - p[0], p[2] - p[0]);
    const float length = Length(n);
    if (!(length > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const float la = Length(a), lb = Length(b);
      if (!(la > 0 && lb > 0)) continue;
      const float angle = std::acos(std::fmax(-1.f, std::fmin(1.f, Dot(a, b) / (la * lb))));
      Vec3& s = sum[positions.id[v[k]]];
      s = s + n * (angle / length);
    }
  }
  return sum;
}

Vec3 Normalized(Vec3 v, Vec3 fallback) {
  const float length = Length(v);
  return length > 0 && std::isfinite(length) ? v * (1 / length) : fallback;
}

}  // namespace

Result<Mesh> ParseObjMesh(std::string_view obj, const std::string& path) {
  Result<Mesh> result;
  Problems& problems = result.problems;
  const ObjStatements statements = ScanObj(obj, path, &problems);
  if (problems.HasErrors()) return result;

  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // Triangulated below, face by face.
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  const bool parsed = reader.ParseFromString(std::string(obj), "", config);
  AddMessages(reader.Warning(), Severity::kWarning, path, &problems);
  AddMessages(reader.Error(), Severity::kError, path, &problems);
  if (!parsed) {
    if (!problems.HasErrors()) problems.AddError(path, 0, "cannot read OBJ");
    return result;
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const int vertex_count = static_cast<int>(attrib.vertices.size() / 3);
  const int normal_count = static_cast<int>(attrib.normals.size() / 3);

  Triangles triangles;
  CollectTriangles(reader.GetShapes(), statements, vertex_count, normal_count, path, &triangles,
                   &problems);
  const std::vector<int>& corners = triangles.corners;
  const std::vector<int>& corner_normals = triangles.normals;
  if (problems.HasErrors()) return result;
  if (corners.empty()) {
    problems.AddError(path, 0, "no triangles");
    return result;
  }

  const Positions positions = ConvertPositions(attrib.vertices);
  // The file's normals, made unit length; a zero one is replaced by a
  // computed one.
  std::vector<Vec3> file_normals(static_cast<size_t>(normal_count));
  for (int i = 0; i < normal_count; ++i) {
    const Vec3 n{float(attrib.normals[3 * i]), float(attrib.normals[3 * i + 1]),
                 float(attrib.normals[3 * i + 2])};
    file_normals[i] = Normalized(n, {});
    if (Length(file_normals[i]) == 0) {
      const int line =
          i < static_cast<int>(statements.normal_lines.size()) ? statements.normal_lines[i] : 0;
      problems.AddWarning(path, line, "zero normal replaced by a computed one");
    }
  }
  bool needs_smooth = false;
  for (const int n : corner_normals) {
    needs_smooth |= n < 0 || Length(file_normals[n]) == 0;
  }
  std::vector<Vec3> smooth;
  if (needs_smooth) smooth = SmoothNormals(positions, corners);

  // One mesh vertex per distinct (position, normal).
  Mesh mesh;
  std::unordered_map<FloatsKey<6>, uint32_t, FloatsHash> vertex_of;
  mesh.indices.reserve(corners.size());
  for (size_t c = 0; c < corners.size(); ++c) {
    const int v = corners[c];
    const int n = corner_normals[c];
    const Vec3 p = positions.metres[v];
    Vec3 normal = n >= 0 ? file_normals[n] : Vec3{};
    if (Length(normal) == 0) {
      // A point that only degenerate triangles touch has no normal of its
      // own; +y is as good as any.
      normal = Normalized(smooth[positions.id[v]], {0, 1, 0});
    }
    const float key[6] = {p.x, p.y, p.z, normal.x, normal.y, normal.z};
    const auto [it, added] =
        vertex_of.emplace(MakeKey(key), static_cast<uint32_t>(mesh.positions.size()));
    if (added) {
      mesh.positions.push_back(p);
      mesh.normals.push_back(normal);
    }
    mesh.indices.push_back(it->second);
  }
  result.value = std::move(mesh);
  return result;
}

Result<Mesh> LoadObjMesh(const std::string& path) {
  Result<Mesh> result;
  std::string text;
  if (!ReadFile(path, &text, &result.problems)) return result;
  return ParseObjMesh(text, path);
}

Result<std::vector<Mesh>> LoadHandMeshes(const HandModel& model, const std::string& model_path) {
  Result<std::vector<Mesh>> result;
  const size_t slash = model_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : model_path.substr(0, slash + 1);
  std::vector<Mesh> meshes(model.nodes().size());
  for (size_t i = 0; i < meshes.size(); ++i) {
    const HandNode& node = model.nodes()[i];
    if (node.mesh.empty()) continue;
    if (!IsSafeFileName(node.mesh)) {
      result.problems.AddError(
          model_path, 0,
          "node '" + node.name + "': mesh '" + node.mesh +
              "' must be a file name in the model's folder (no '/', not '..')");
      continue;
    }
    Result<Mesh> mesh = LoadObjMesh(JoinPath(dir, node.mesh));
    result.problems.Append(mesh.problems);
    if (mesh.value) meshes[i] = std::move(*mesh.value);
  }
  result.value = std::move(meshes);
  return result;
}

}  // namespace dactyl

// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "dactyl/io/mesh_io.h"
#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/phase.h"
#include "test_util.h"

namespace dactyl {
namespace {

constexpr float kMm = 0.001f;
constexpr double kPi = 3.14159265358979323846;

// [SECTION] The bundled hand's meshes

struct BundledHand {
  HandModel model;
  Result<std::vector<Mesh>> meshes;
};

const BundledHand& Bundled() {
  static const BundledHand hand = [] {
    BundledHand h;
    h.model = testing::LoadBundledHand();
    h.meshes = LoadHandMeshes(h.model, testing::SourcePath("assets/hand/hand.json"));
    return h;
  }();
  return hand;
}

bool IsDigitSegment(const HandNode& node) { return node.name != "forearm" && node.name != "palm"; }

// Vertex ids after welding positions that coincide within 1e-6 m (normals
// may split a position into several vertices).
std::vector<int> WeldedIds(const Mesh& mesh) {
  std::map<std::tuple<long, long, long>, int> id_of;
  std::vector<int> ids;
  for (const Vec3& p : mesh.positions) {
    const auto key =
        std::make_tuple(std::lround(p.x * 1e6), std::lround(p.y * 1e6), std::lround(p.z * 1e6));
    ids.push_back(id_of.emplace(key, static_cast<int>(id_of.size())).first->second);
  }
  return ids;
}

float SignedVolume(const Mesh& mesh) {
  double six = 0;
  for (size_t i = 0; i < mesh.indices.size(); i += 3) {
    six += Dot(mesh.positions[mesh.indices[i]],
               Cross(mesh.positions[mesh.indices[i + 1]], mesh.positions[mesh.indices[i + 2]]));
  }
  return static_cast<float>(six / 6);
}

TEST(MeshIoTest, BundledHandMeshesLoadWithoutProblems) {
  const BundledHand& hand = Bundled();
  ASSERT_TRUE(hand.meshes.ok()) << hand.meshes.problems.ToString();
  EXPECT_TRUE(hand.meshes.problems.empty()) << hand.meshes.problems.ToString();
  ASSERT_EQ(hand.meshes.value->size(), hand.model.nodes().size());
  for (size_t i = 0; i < hand.meshes.value->size(); ++i) {
    EXPECT_GT((*hand.meshes.value)[i].triangle_count(), 0) << hand.model.nodes()[i].name;
  }
}

// Calls check(node, mesh) for every node of the bundled hand.
template <typename F>
void ForEachBundledMesh(F check) {
  const BundledHand& hand = Bundled();
  ASSERT_TRUE(hand.meshes.value) << hand.meshes.problems.ToString();
  for (size_t n = 0; n < hand.meshes.value->size(); ++n) {
    SCOPED_TRACE(hand.model.nodes()[n].name);
    check(hand.model.nodes()[n], (*hand.meshes.value)[n]);
  }
}

TEST(MeshIoTest, BundledMeshesAreClosedAndOutward) {
  ForEachBundledMesh([](const HandNode&, const Mesh& mesh) {
    const std::vector<int> id = WeldedIds(mesh);
    std::map<std::pair<int, int>, int> directed, undirected;
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
      for (int k = 0; k < 3; ++k) {
        const int a = id[mesh.indices[i + k]], b = id[mesh.indices[i + (k + 1) % 3]];
        ASSERT_NE(a, b) << "degenerate triangle " << i / 3;
        ++directed[{a, b}];
        ++undirected[{std::min(a, b), std::max(a, b)}];
      }
    }
    int open = 0, misoriented = 0;
    for (const auto& [edge, count] : undirected) open += count != 2;
    for (const auto& [edge, count] : directed) misoriented += count != 1;
    EXPECT_EQ(open, 0) << "edges not shared by exactly two triangles";
    EXPECT_EQ(misoriented, 0) << "edges run twice the same way";
    EXPECT_GT(SignedVolume(mesh), 0) << "triangles face inward";
  });
}

TEST(MeshIoTest, BundledMeshNormalsAreUnitAndPointOutward) {
  ForEachBundledMesh([](const HandNode&, const Mesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    Vec3 centroid;
    for (const Vec3& p : mesh.positions) centroid = centroid + p;
    centroid = centroid * (1.f / mesh.positions.size());
    int outward = 0;
    for (size_t i = 0; i < mesh.normals.size(); ++i) {
      EXPECT_NEAR(Length(mesh.normals[i]), 1, 1e-5) << "vertex " << i;
      outward += Dot(mesh.normals[i], mesh.positions[i] - centroid) > 0;
    }
    EXPECT_GT(outward, 0.95 * mesh.normals.size());
  });
}

TEST(MeshIoTest, BundledMeshesSpanTheirSegments) {
  const HandModel& model = Bundled().model;
  const float mcp_line = model.nodes()[model.FindNode("middle_1")].offset.y;
  ForEachBundledMesh([&](const HandNode& node, const Mesh& mesh) {
    float min_y = mesh.positions[0].y, max_y = min_y;
    for (const Vec3& p : mesh.positions) {
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    if (IsDigitSegment(node)) {
      // The rounded ends reach past both joints, into the neighbours.
      EXPECT_GE(max_y, node.length);
      EXPECT_LE(max_y, node.length + node.radius + kMm);
      EXPECT_LT(min_y, 0);
    } else if (node.name == "palm") {
      EXPECT_GE(max_y, mcp_line) << "the palm reaches the MCP line";
      EXPECT_LT(min_y, 0) << "the palm reaches back into the wrist";
    } else {
      EXPECT_NEAR(min_y, 0, kMm) << "the forearm starts at the elbow";
      EXPECT_GT(max_y, node.length) << "the forearm ends inside the palm";
    }
  });
}

TEST(MeshIoTest, BundledHandHasAReasonableTriangleCount) {
  const BundledHand& hand = Bundled();
  ASSERT_TRUE(hand.meshes.value);
  int total = 0;
  for (const Mesh& mesh : *hand.meshes.value) total += mesh.triangle_count();
  EXPECT_GE(total, 5000);
  EXPECT_LE(total, 40000);
}

// [SECTION] No crack at the joints

// How often mesh `mesh`, placed by `pose`, winds around model-space point
// p: about 1 inside, about 0 outside.
double WindingNumber(const Mesh& mesh, const Transform& pose, Vec3 p) {
  const Vec3 d = p - pose.t;
  const Vec3 q{Dot(d, pose.x), Dot(d, pose.y), Dot(d, pose.z)};
  double sum = 0;
  for (size_t i = 0; i < mesh.indices.size(); i += 3) {
    double v[3][3];
    double length[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 r = mesh.positions[mesh.indices[i + k]] - q;
      v[k][0] = r.x, v[k][1] = r.y, v[k][2] = r.z;
      length[k] = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    }
    auto dot = [&](int a, int b) {
      return v[a][0] * v[b][0] + v[a][1] * v[b][1] + v[a][2] * v[b][2];
    };
    const double det = v[0][0] * (v[1][1] * v[2][2] - v[1][2] * v[2][1]) -
                       v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
                       v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
    const double denominator = length[0] * length[1] * length[2] + dot(0, 1) * length[2] +
                               dot(0, 2) * length[1] + dot(1, 2) * length[0];
    sum += 2 * std::atan2(det, denominator);
  }
  return sum / (4 * kPi);
}

Vec3 RotateAbout(Vec3 v, Vec3 axis, float angle) {
  // Rodrigues, for v perpendicular to the unit axis.
  return v * std::cos(angle) + Cross(axis, v) * std::sin(angle);
}

// Checks that the skin round a bent joint is there: points on arcs about
// the joint's `axis`, from the parent's side direction `from` to the
// child's `to`, at `radius` (times the slice's share of an elliptical
// section of half-size `half_size` across the axis), every 1 mm, in slices
// across the axis. Each point must lie inside the parent's or the child's
// mesh. Returns how many do not and describes the first.
int CountUncovered(const Mesh& parent, const Transform& parent_pose, const Mesh& child,
                   const Transform& child_pose, Vec3 axis, Vec3 from, Vec3 to, float radius,
                   float half_size, std::string* first) {
  const float angle = std::atan2(Dot(Cross(from, to), axis), Dot(from, to));
  int uncovered = 0;
  for (const float slice : {-0.5f, 0.f, 0.5f}) {
    const float r = radius * std::sqrt(1 - slice * slice);
    const int steps = 1 + static_cast<int>(std::ceil(std::fabs(angle) * r / kMm));
    for (int i = 0; i <= steps; ++i) {
      const float a = angle * i / steps;
      const Vec3 p = child_pose.t + axis * (slice * half_size) + RotateAbout(from, axis, a) * r;
      if (WindingNumber(child, child_pose, p) > 0.5 ||
          WindingNumber(parent, parent_pose, p) > 0.5) {
        continue;
      }
      if (uncovered++ == 0) {
        *first = "at " + std::to_string(a * 180 / kPi) + " deg of " +
                 std::to_string(angle * 180 / kPi) + ", slice " + std::to_string(slice);
      }
    }
  }
  return uncovered;
}

// The DOF that turns `node` about its own axis `axis`, or -1.
int DofAbout(const HandNode& node, int axis) {
  for (const Channel& c : node.channels) {
    if (c.kind == Channel::Kind::kRotate && c.axis == axis) return c.dof;
  }
  return -1;
}

Vec3 Axis(const Transform& t, int axis) { return axis == 0 ? t.x : axis == 1 ? t.y : t.z; }

// Turns each joint that `checked` picks to either limit of the DOF that
// turns it about its own axis `turn_axis`, alone, and expects the arcs about
// that axis on both sides of the joint (toward -/+ the node's axis
// `side_axis`) to be covered. The arcs run at 70% of the child's radius:
// ends that overlapped less than that would leave a notch and fail here.
// Returns how many arcs it checked.
template <typename F>
int ExpectJointsCovered(int turn_axis, int side_axis, float half_size_share, F checked) {
  const BundledHand& hand = Bundled();
  EXPECT_TRUE(hand.meshes.ok()) << hand.meshes.problems.ToString();
  if (!hand.meshes.value) return 0;
  const std::vector<Mesh>& meshes = *hand.meshes.value;
  std::vector<Transform> pose(hand.model.node_count());
  int arcs = 0;
  for (int n = 0; n < hand.model.node_count(); ++n) {
    const HandNode& node = hand.model.nodes()[n];
    const int dof = DofAbout(node, turn_axis);
    if (node.parent < 0 || node.has_rest || dof < 0 || !checked(node)) continue;
    for (const float limit : {GetDofInfo(dof).min, GetDofInfo(dof).max}) {
      Phase phase;
      phase[dof] = limit;
      EXPECT_TRUE(
          ComputeForwardKinematics(hand.model, phase, pose.data(), static_cast<int>(pose.size())));
      const Transform& p = pose[node.parent];
      const Transform& c = pose[n];
      for (const float side : {-1.f, 1.f}) {
        std::string first;
        const int uncovered = CountUncovered(
            meshes[node.parent], p, meshes[n], c, Axis(c, turn_axis), Axis(p, side_axis) * side,
            Axis(c, side_axis) * side, 0.7f * node.radius, half_size_share * node.radius, &first);
        EXPECT_EQ(uncovered, 0) << node.name << " with " << GetDofInfo(dof).name << " = " << limit
                                << ", toward " << (side < 0 ? "-" : "+") << "xyz"[side_axis] << ": "
                                << first;
        ++arcs;
      }
    }
  }
  return arcs;
}

// Every hinge of the hand (the thumb's saddle-shaped CMC aside) at its
// flexion limits, on the back and on the palm side.
TEST(MeshCrackTest, JointsStayCoveredAtTheirFlexionLimits) {
  const int arcs = ExpectJointsCovered(0, 2, 1, [](const HandNode&) { return true; });
  EXPECT_EQ(arcs, 15 * 2 * 2);
}

// The knuckles at their abduction limits, on both sides.
TEST(MeshCrackTest, KnucklesStayCoveredAtTheirAbductionLimits) {
  const int palm = Bundled().model.FindNode("palm");
  const int arcs =
      ExpectJointsCovered(2, 0, 0.8f, [palm](const HandNode& node) { return node.parent == palm; });
  EXPECT_EQ(arcs, 4 * 2 * 2);
}

// [SECTION] Reading OBJ

TEST(MeshIoTest, PaperSampleLoadsWithSmoothNormals) {
  const std::string path = testing::TestData("paper_sample.obj");
  const Result<Mesh> r = LoadObjMesh(path);
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  EXPECT_EQ(r.problems.ErrorCount(), 0);
  const Mesh& mesh = *r.value;
  EXPECT_EQ(mesh.triangle_count(), 12);
  // One vertex per corner of the box: its smooth normal is shared by the
  // three faces that meet there.
  ASSERT_EQ(mesh.positions.size(), 8u);
  ASSERT_EQ(mesh.normals.size(), 8u);
  const Vec3 centre{0, 17 * kMm, 0};
  for (size_t i = 0; i < 8; ++i) {
    const Vec3 p = mesh.positions[i], n = mesh.normals[i];
    EXPECT_NEAR(std::fabs(p.x), 8 * kMm, 1e-7);  // Millimetres became metres.
    EXPECT_NEAR(Length(n), 1, 1e-6);
    // Angle-weighted, a corner's normal is the diagonal away from the box.
    const Vec3 out = p - centre;
    EXPECT_NEAR(n.x, std::copysign(1 / std::sqrt(3.f), out.x), 1e-5) << i;
    EXPECT_NEAR(n.y, std::copysign(1 / std::sqrt(3.f), out.y), 1e-5) << i;
    EXPECT_NEAR(n.z, std::copysign(1 / std::sqrt(3.f), out.z), 1e-5) << i;
  }
  EXPECT_GT(SignedVolume(mesh), 0);
  EXPECT_NEAR(SignedVolume(mesh), 16 * 46 * 14 * 1e-9, 1e-10);
}

Result<Mesh> Parse(const std::string& obj) { return ParseObjMesh(obj, "bad.obj"); }

// The problems as text, for matching.
std::string Text(const Result<Mesh>& r) { return r.problems.ToString(); }

constexpr const char* kTriangle = "v 0 0 0\nv 10 0 0\nv 0 10 0\n";

TEST(MeshIoTest, QuadsAreSplitAndRelativeIndicesResolved) {
  const Result<Mesh> r = Parse(
      "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\n"
      "f -4 -3 -2 -1\n");
  ASSERT_TRUE(r.ok()) << Text(r);
  EXPECT_EQ(r.value->triangle_count(), 2);
  EXPECT_EQ(r.value->positions.size(), 4u);
  for (const Vec3& n : r.value->normals) EXPECT_NEAR(n.z, 1, 1e-6);
}

TEST(MeshIoTest, FileNormalsAreKeptAndMadeUnit) {
  const Result<Mesh> r = Parse(std::string(kTriangle) + "vn 0 0 2\nvn 0 3 0\nf 1//1 2//1 3//2\n");
  ASSERT_TRUE(r.ok()) << Text(r);
  ASSERT_EQ(r.value->normals.size(), 3u);
  EXPECT_NEAR(r.value->normals[0].z, 1, 1e-6);
  EXPECT_NEAR(r.value->normals[2].y, 1, 1e-6);
}

TEST(MeshIoTest, IdenticalCornersAreMergedAndSplitNormalsKept) {
  // Two triangles sharing an edge by value (not by index), and the same
  // position with two different normals.
  const Result<Mesh> r = Parse(
      "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 10 0 0\nv 0 10 0\nv 10 10 0\n"
      "vn 0 0 1\nvn 0 1 0\nf 1//1 2//1 3//1\nf 4//1 6//1 5//2\n");
  ASSERT_TRUE(r.ok()) << Text(r);
  EXPECT_EQ(r.value->positions.size(), 5u);
  EXPECT_EQ(r.value->indices[1], r.value->indices[3]);
}

TEST(MeshIoTest, UnknownMaterialIsAWarning) {
  const Result<Mesh> r = Parse(std::string(kTriangle) + "usemtl skin\nf 1 2 3\n");
  ASSERT_TRUE(r.ok()) << Text(r);
  ASSERT_EQ(r.problems.WarningCount(), 1) << Text(r);
  EXPECT_EQ(r.problems[0].path, "bad.obj");
}

TEST(MeshIoTest, FaceWithMissingVertexIsAnErrorOnItsLine) {
  const Result<Mesh> r = Parse(std::string(kTriangle) + "f 1 2 3\nf 1 2 4\n");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(Text(r),
            "bad.obj:5: error: face refers to vertex 4, but 3 vertices are "
            "defined\n");
  const Result<Mesh> before = Parse(std::string(kTriangle) + "f -1 -2 -4\n");
  EXPECT_EQ(Text(before), "bad.obj:4: error: face refers to a vertex before the first\n");
  const Result<Mesh> normal = Parse(std::string(kTriangle) + "vn 0 0 1\nf 1//1 2//1 3//2\n");
  EXPECT_EQ(Text(normal), "bad.obj:5: error: face refers to normal 2, but 1 normals are defined\n");
}

TEST(MeshIoTest, NotFiniteCoordinatesAreErrors) {
  for (const char* bad : {"nan", "-inf", "1e999", "NaN"}) {
    const Result<Mesh> r = Parse("v 0 0 0\nv 1 " + std::string(bad) + " 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_EQ(Text(r),
              "bad.obj:2: error: vertex: '" + std::string(bad) + "' is not a finite number\n");
  }
  EXPECT_EQ(Text(Parse("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n")),
            "bad.obj:2: error: vertex: 'x' is not a number\n");
  EXPECT_EQ(Text(Parse("v 0 0 0\nv 1 1\nv 0 1 0\nf 1 2 3\n")),
            "bad.obj:2: error: vertex needs three numbers\n");
  EXPECT_EQ(Text(Parse(std::string(kTriangle) + "vn 0 nan 1\nf 1//1 2//1 3//1\n")),
            "bad.obj:4: error: normal: 'nan' is not a finite number\n");
}

TEST(MeshIoTest, ZeroIndexIsAnErrorOnItsLine) {
  const Result<Mesh> r = Parse(std::string(kTriangle) + "\nf 0 1 2\n");
  EXPECT_FALSE(r.ok());
  ASSERT_GE(r.problems.ErrorCount(), 1);
  EXPECT_EQ(r.problems[0].line, 5) << Text(r);
}

TEST(MeshIoTest, FileWithoutTrianglesIsAnError) {
  for (const std::string obj : {"", "# nothing\n", kTriangle}) {
    const Result<Mesh> r = Parse(obj);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(Text(r), "bad.obj: error: no triangles\n");
  }
  const Result<Mesh> line_only = Parse(std::string(kTriangle) + "f 1 2\n");
  EXPECT_EQ(Text(line_only),
            "bad.obj:4: warning: face with fewer than three corners ignored\n"
            "bad.obj: error: no triangles\n");
}

TEST(MeshIoTest, OddInputNeverCrashes) {
  for (const char* obj : {"f", "f \n", "f 1/\n", "f 1//\n", "f /// // /\n", "v\nf 1 1 1\n",
                          "vn\nv 0 0 0\nf 1//1 1//1 1//1\n", "f 1 2 3\nv 0 0 0\n",
                          "\r\r\n\rv 1 2 3\r", "v 1 2 3\nf 1 1 1\n", "\xff\xfe\0garbage",
                          "f 2147483647 -2147483647 1\n", "v 1e-999 0 0\nf 1 1 1\n"}) {
    const Result<Mesh> r = Parse(obj);
    EXPECT_TRUE(r.ok() || r.problems.HasErrors()) << obj;
    for (const Problem& p : r.problems) EXPECT_EQ(p.path, "bad.obj");
  }
}

TEST(MeshIoTest, MissingFileIsAnErrorNamingIt) {
  const std::string path = testing::TestData("no_such_mesh.obj");
  const Result<Mesh> r = LoadObjMesh(path);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].path, path);
  EXPECT_NE(r.problems[0].message.find("cannot open"), std::string::npos);
}

TEST(MeshIoTest, HugeFileIsRefused) {
  testing::TempDir dir;
  const std::string path = dir.File("huge.obj");
  testing::WriteAll(path, "");
  ASSERT_EQ(truncate(path.c_str(), (64 << 20) + 1), 0);  // Sparse: no disk.
  const Result<Mesh> r = LoadObjMesh(path);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_NE(r.problems[0].ToString().find("huge.obj: error: file too large"), std::string::npos)
      << r.problems[0].ToString();
}

TEST(MeshIoTest, HandMeshesComeFromTheModelsFolder) {
  testing::TempDir dir;
  testing::WriteAll(dir.File("seg.obj"), testing::ReadAll(testing::TestData("paper_sample.obj")));
  std::vector<HandNode> nodes(5);
  const char* const kMeshes[] = {"seg.obj", "../seg.obj", "sub/seg.obj", "missing.obj", ""};
  for (int i = 0; i < 5; ++i) {
    nodes[i].name = "n" + std::to_string(i);
    nodes[i].parent = i - 1;
    nodes[i].mesh = kMeshes[i];
  }
  HandModel model;
  ASSERT_TRUE(model.Set(nodes, 1));
  const std::string model_path = dir.File("hand.json");
  const Result<std::vector<Mesh>> r = LoadHandMeshes(model, model_path);
  ASSERT_TRUE(r.value);
  ASSERT_EQ(r.value->size(), 5u);
  EXPECT_EQ((*r.value)[0].triangle_count(), 12);
  for (int i = 1; i < 5; ++i) EXPECT_EQ((*r.value)[i].triangle_count(), 0) << i;
  ASSERT_EQ(r.problems.ErrorCount(), 3) << r.problems.ToString();
  EXPECT_EQ(r.problems[0].path, model_path);
  EXPECT_NE(r.problems[0].message.find("node 'n1': mesh '../seg.obj'"), std::string::npos)
      << r.problems[0].message;
  EXPECT_EQ(r.problems[1].path, model_path);
  EXPECT_EQ(r.problems[2].path, dir.File("missing.obj"));
}

}  // namespace
}  // namespace dactyl

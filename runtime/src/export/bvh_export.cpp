// SPDX-License-Identifier: MIT
// BuildBvh: the spelled hand as Biovision motion capture
// (dactyl/export/bvh_export.h).
#include "dactyl/export/bvh_export.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "dactyl/io/file_util.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"

namespace dactyl {
namespace {

constexpr double kCentimetres = 100;  // A metre of model space.
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegrees = 180 / kPi;
constexpr int kProgressEvery = 64;  // Frames between progress reports.

// A rotation matrix in double, m[row][column].
struct Rotation {
  double m[3][3];
};

Rotation RotationOf(const Transform& t) {
  const Vec3 c[3] = {t.x, t.y, t.z};
  Rotation r;
  for (int col = 0; col < 3; ++col) {
    r.m[0][col] = c[col].x;
    r.m[1][col] = c[col].y;
    r.m[2][col] = c[col].z;
  }
  return r;
}

// a^T * b.
Rotation TransposeTimes(const Rotation& a, const Rotation& b) {
  Rotation r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = a.m[0][i] * b.m[0][j] + a.m[1][i] * b.m[1][j] + a.m[2][i] * b.m[2][j];
    }
  }
  return r;
}

// a * b^T.
Rotation TimesTranspose(const Rotation& a, const Rotation& b) {
  Rotation r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i][j] = a.m[i][0] * b.m[j][0] + a.m[i][1] * b.m[j][1] + a.m[i][2] * b.m[j][2];
    }
  }
  return r;
}

// a^T * v.
Vec3 TransposeApply(const Rotation& a, Vec3 v) {
  double out[3];
  for (int i = 0; i < 3; ++i) out[i] = a.m[0][i] * v.x + a.m[1][i] * v.y + a.m[2][i] * v.z;
  return {static_cast<float>(out[0]), static_cast<float>(out[1]), static_cast<float>(out[2])};
}

// `angle` plus the whole turns that bring it nearest `near` (degrees).
double Unwrapped(double angle, double near) {
  return angle - 360 * std::round((angle - near) / 360);
}

// r = Rz(z) * Ry(y) * Rx(x) in degrees, of the two solutions the one
// nearest `previous` (z, y, x), each angle unwrapped toward it, so that
// consecutive frames do not jump by a turn or flip at |y| = 90.
void EulerZyx(const Rotation& r, const double previous[3], double out[3]) {
  const double cos_y = std::hypot(r.m[0][0], r.m[1][0]);
  double z, y, x;
  y = std::atan2(-r.m[2][0], cos_y);
  if (cos_y > 1e-9) {
    z = std::atan2(r.m[1][0], r.m[0][0]);
    x = std::atan2(r.m[2][1], r.m[2][2]);
  } else {  // Gimbal lock: only z -/+ x is known; x is taken as 0.
    z = std::atan2(-r.m[0][1], r.m[1][1]);
    x = 0;
  }
  const double first[3] = {z * kDegrees, y * kDegrees, x * kDegrees};
  const double second[3] = {first[0] + 180, 180 - first[1], first[2] + 180};
  double a[3], b[3], distance_a = 0, distance_b = 0;
  for (int k = 0; k < 3; ++k) {
    a[k] = Unwrapped(first[k], previous[k]);
    b[k] = Unwrapped(second[k], previous[k]);
    distance_a += std::fabs(a[k] - previous[k]);
    distance_b += std::fabs(b[k] - previous[k]);
  }
  for (int k = 0; k < 3; ++k) out[k] = distance_b < distance_a ? b[k] : a[k];
}

// Appends `v` with four decimals (a micrometre in centimetres, 1.7e-6 rad
// in degrees: finer than float FK's own rounding, which the fifth and sixth
// decimals would show), without trailing zeros and without "-0".
void AppendNumber(double v, std::string* out) {
  char buffer[48];
  if (std::fabs(v) < 5e-5) v = 0;
  int n = std::snprintf(buffer, sizeof buffer, "%.4f", v);
  while (n > 1 && buffer[n - 1] == '0') --n;
  if (n > 1 && buffer[n - 1] == '.') --n;
  out->append(buffer, n);
}

void AppendVector(Vec3 v, double scale, std::string* out) {
  AppendNumber(v.x * scale, out);
  out->push_back(' ');
  AppendNumber(v.y * scale, out);
  out->push_back(' ');
  AppendNumber(v.z * scale, out);
}

// One BVH joint: a node of the model, in the order the hierarchy lists
// them (depth first), which is the order of the MOTION channels.
struct Joint {
  int node = -1;
  int parent = -1;         // Index into the joints, -1 for a root.
  bool positions = false;  // Position channels before the rotations.
};

bool Translates(const HandModel& model, int node) {
  for (int k = model.channel_begin(node); k < model.channel_begin(node + 1); ++k) {
    if (model.channels()[k].kind == Channel::Kind::kTranslate) return true;
  }
  return false;
}

// The hierarchy below joint `j` (written at `depth`), children in node
// order, appending every joint visited to `joints`.
void AppendHierarchy(const HandModel& model, const std::vector<std::vector<int>>& children,
                     const std::vector<Transform>& rest, bool left, int node, int parent_joint,
                     int depth, std::vector<Joint>* joints, std::string* out) {
  const std::string indent(depth, '\t');
  const int parent_node = model.nodes()[node].parent;
  Joint joint;
  joint.node = node;
  joint.parent = parent_joint;
  joint.positions = parent_node < 0 || Translates(model, node);
  const int index = static_cast<int>(joints->size());
  joints->push_back(joint);
  *out += indent + (parent_node < 0 ? "ROOT " : "JOINT ") +
          BvhJointName(model.nodes()[node].name, left) + "\n" + indent + "{\n";
  // A root's place is all in its position channels (readers that add the
  // OFFSET to them and readers that do not then agree).
  const Vec3 offset = parent_node < 0 ? Vec3{} : rest[node].t - rest[parent_node].t;
  *out += indent + "\tOFFSET ";
  AppendVector(offset, kCentimetres, out);
  *out += "\n" + indent + "\tCHANNELS " +
          (joint.positions ? "6 Xposition Yposition Zposition " : "3 ") +
          "Zrotation Yrotation Xrotation\n";
  if (children[node].empty()) {
    const Vec3 tip = rest[node].Rotate({0, model.nodes()[node].length, 0});
    *out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET ";
    AppendVector(tip, kCentimetres, out);
    *out += "\n" + indent + "\t}\n";
  }
  for (int child : children[node]) {
    AppendHierarchy(model, children, rest, left, child, index, depth + 1, joints, out);
  }
  *out += indent + "}\n";
}

}  // namespace

int BvhFrameCount(float duration, float fps) {
  if (!(duration > 0) || !(fps > 0)) return 1;
  return static_cast<int>(std::ceil(static_cast<double>(duration) * fps - 1e-4)) + 1;
}

std::string BvhJointName(const std::string& node, bool left) {
  const std::string side = left ? "l_" : "r_";
  if (node == "forearm") return side + "elbow";
  if (node == "palm") return side + "wrist";
  for (const char* digit : {"thumb", "index", "middle", "ring", "pinky"}) {
    const std::string prefix = std::string(digit) + "_";
    if (node.size() == prefix.size() + 1 && node.compare(0, prefix.size(), prefix) == 0 &&
        node.back() >= '0' && node.back() <= '9') {
      return side + digit + node.back();
    }
  }
  std::string name = side + node;
  for (char& c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!plain) c = '_';
  }
  return name;
}

BvhMotion BuildBvh(const HandModel& model, const Timeline& timeline, const BvhOptions& options,
                   const ProgressHook& progress) {
  const int n = model.node_count();
  const bool left = options.left;
  auto mirror = [&](const Transform& t) { return left ? MirroredX(t) : t; };
  std::vector<Transform> rest(n), now(n);
  ComputeForwardKinematics(model, Phase{}, rest.data(), n);
  for (Transform& t : rest) t = mirror(t);
  std::vector<std::vector<int>> children(n);
  for (int i = 0; i < n; ++i) {
    if (model.nodes()[i].parent >= 0) children[model.nodes()[i].parent].push_back(i);
  }

  BvhMotion motion;
  std::string& out = motion.text;
  out = "HIERARCHY\n";
  std::vector<Joint> joints;
  for (int i = 0; i < n; ++i) {
    if (model.nodes()[i].parent < 0) {
      AppendHierarchy(model, children, rest, left, i, -1, 0, &joints, &out);
    }
  }
  const int frames = BvhFrameCount(timeline.Duration(), options.fps);
  const double frame_time = 1.0 / options.fps;
  char line[64];
  std::snprintf(line, sizeof line, "MOTION\nFrames: %d\nFrame Time: %.10f\n", frames, frame_time);
  out += line;
  out.reserve(out.size() + static_cast<size_t>(frames) * joints.size() * 3 * 11);

  // A joint's frame turns from its rest frame (parallel to model space) by
  // turn = now * rest^-1; the BVH rotation is that relative to the parent's.
  std::vector<Rotation> rest_rotation(n), turn(joints.size());
  for (int i = 0; i < n; ++i) rest_rotation[i] = RotationOf(rest[i]);
  std::vector<double> angles(3 * joints.size(), 0.0);
  Phase pose;
  TimelineSampler sampler(timeline);
  for (int f = 0; f < frames; ++f) {
    sampler.Sample(static_cast<float>(f * frame_time), &pose);
    ComputeForwardKinematics(model, pose, now.data(), n);
    for (size_t j = 0; j < joints.size(); ++j) {
      const Joint& joint = joints[j];
      const Transform placed = mirror(now[joint.node]);
      turn[j] = TimesTranspose(RotationOf(placed), rest_rotation[joint.node]);
      if (j > 0) out.push_back(' ');
      if (joint.positions) {
        // A root's position in model space; another joint's offset from
        // its parent in the parent's turned frame.
        const Vec3 position =
            joint.parent < 0 ? placed.t
                             : TransposeApply(turn[joint.parent],
                                              placed.t - mirror(now[joints[joint.parent].node]).t);
        AppendVector(position, kCentimetres, &out);
        out.push_back(' ');
      }
      const Rotation local =
          joint.parent < 0 ? turn[j] : TransposeTimes(turn[joint.parent], turn[j]);
      double* zyx = &angles[3 * j];
      EulerZyx(local, zyx, zyx);
      for (int k = 0; k < 3; ++k) {
        if (k > 0) out.push_back(' ');
        AppendNumber(zyx[k], &out);
      }
    }
    out.push_back('\n');
    if ((f + 1) % kProgressEvery == 0 || f + 1 == frames) {
      if (!ReportProgress(progress, f + 1, frames)) return BvhMotion{};
    }
  }
  motion.joints = static_cast<int>(joints.size());
  motion.frames = frames;
  motion.frame_time = static_cast<float>(frame_time);
  motion.complete = true;
  return motion;
}

Problems WriteBvh(const std::string& path, const std::string& text) {
  if (!HasExtension(path, ".bvh")) {
    Problems problems;
    problems.AddError(path, 0, "the file name must end in .bvh");
    return problems;
  }
  return WriteFileAtomic(path, text);
}

}  // namespace dactyl

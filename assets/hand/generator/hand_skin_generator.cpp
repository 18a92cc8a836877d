// SPDX-License-Identifier: MIT
// dactyl-hand-skin-generator: writes the bundled skinned hand
// (assets/hand/skin.glb): one continuous, watertight mesh over the forearm,
// the palm and the digits, with skin weights bound to the hand model's
// nodes.
//
//   dactyl-hand-skin-generator assets/hand/hand.json assets/hand/skin.glb
//
// The surface is implicit: around each collision capsule of the hand
// (collision.h) a rounded cone that tapers from its joint's radius to the
// next one's, joined to its parent's with a smooth union (the fillets make
// the wrist, the thenar pad and the webs), plus small reliefs that never
// move the surface more than 1.5 mm off the capsules (finger pads, knuckles,
// nails, the hypothenar pad, the hollow of the palm). It is meshed by naive
// surface nets on a 1.8 mm grid, each vertex projected onto the surface and
// smoothed, with the surface's gradient as normal. The surface is built in a
// pose with the digits spread apart (so that no two fingers touch on the
// grid), weighted there (a vertex's weight for a node falls off with its
// distance from that node's surface, so the weights blend smoothly over a
// few millimetres around each joint) and then posed into the rest pose by
// the same dual-quaternion skinning the renderer uses; the file holds the
// rest pose. Where the heel still folds (the wrist at its flexion limits,
// the thumb's metacarpal flexed across the palm) corrective shapes carry
// the skin posed there onto the implicit hand posed there.
// docs/hand-meshes.md describes the shapes. The output depends only on the
// input: running the program twice writes the same bytes.
//
// Sections: geometry, the implicit hand, surface nets, weights, corrective
// shapes, the program.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dactyl/collision/collision.h"
#include "dactyl/collision/skin_fit.h"
#include "dactyl/export/gltf_export.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/skin.h"
#include "dactyl/motion/timeline.h"
#include "generator_geometry.h"

namespace {

using dactyl::HandModel;
using dactyl::Transform;
using dactyl::Vec3;

constexpr double kPi = 3.14159265358979323846;

// Grid spacing (mm) and how far the grid reaches past the capsules. 2.4 mm
// gives 27,452 triangles: a headless frame 1.27x the segments' on llvmpipe
// (2.0 mm gave 38,228 and 1.53x, past the 1.5x asked; 2.8 mm 20,432 and
// 1.09x, with softer nails: docs/benchmarks.md).
constexpr double kCell = 2.4;
// Down the forearm, from kFineFrom to kCoarseFrom (mm above the elbow), the
// cells lengthen to kForearmCell along it, and shorten again below
// 2 x kElbowFine.
constexpr double kForearmCell = 9, kFineFrom = 210, kCoarseFrom = 150, kElbowFine = 30;
constexpr double kMargin = 6;
// Smooth-union radii (mm) of a part with its parent: larger ones make
// wider fillets.
constexpr double kBlendWrist = 24, kBlendThenar = 16, kBlendKnuckle = 7, kBlendDigit = 0;
// Inside one node (the palm's and the forearm's capsules).
constexpr double kBlendWithinNode = 2;
// Weights blend across each joint over a band either side of it (mm, or a
// share of the digit's radius): wide at the wrist and the thumb's base, a
// little narrower than the digit at the knuckles and the finger joints.
constexpr double kKnuckleBand = 0.8, kDigitBand = 0.6;
constexpr double kLeastWeight = 0.01;
constexpr double kThenarWeightReach = 6;
// Skin standing this far (mm) out of every part's own surface (in a
// fillet) starts to be shared with the second-nearest part, half and half
// from kFilletFull.
constexpr double kFilletStart = 0.3, kFilletFull = 1.5;
// Reliefs (mm): at most kMaxRelief in or out of the capsules.
constexpr double kPad = 0.5, kTipPad = 0.9, kKnuckle = 0.8, kNail = 0.35;
constexpr double kHypothenar = 0.8, kPalmHollow = 0.7;
constexpr double kMaxRelief = 0.9;
// The spread bind pose (degrees).
constexpr float kSpreadIndex = 9, kSpreadRing = -7, kSpreadPinky = -14, kSpreadThumb = 2.5;
// The nail's albedo (linear RGB): paler than the skin.
constexpr Vec3 kNailColor{0.86f, 0.62f, 0.55f};

// A digit's cone tapers at most this much (mm) within one capsule.
constexpr double kMaxTaper = 1.0, kTaperSplit = 0.6;

// [SECTION] Geometry (double precision, millimetres)

using namespace dactyl::generator;  // NOLINT: P3 and its helpers.

P3 FromVec(Vec3 v) { return {v.x * 1000.0, v.y * 1000.0, v.z * 1000.0}; }
Vec3 ToVec(P3 p) {
  return {static_cast<float>(p.x / 1000), static_cast<float>(p.y / 1000),
          static_cast<float>(p.z / 1000)};
}
Vec3 ToDirection(P3 p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
}

double Bell(double x, double centre, double width) {
  const double u = (x - centre) / width;
  return std::exp(-u * u);
}
// Polynomial smooth minimum (blend radius k).
double SmoothMin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

// A rigid frame in millimetres: the node's axes and origin.
struct Frame {
  P3 x, y, z, o;
  P3 ToLocal(P3 p) const {
    const P3 d = p - o;
    return {Dot(d, x), Dot(d, y), Dot(d, z)};
  }
};
Frame ToFrame(const Transform& t) {
  return {{t.x.x, t.x.y, t.x.z}, {t.y.x, t.y.y, t.y.z}, {t.z.x, t.z.y, t.z.z}, FromVec(t.t)};
}

// [SECTION] The implicit hand

// A rounded cone from a (radius ra) to b (radius rb), in model space.
struct Cone {
  P3 a, b;
  double ra = 0, rb = 0;
  double Distance(P3 p) const {
    const P3 ab = b - a;
    const double t = std::clamp(Dot(p - a, ab) / Dot(ab, ab), 0.0, 1.0);
    return Length(p - (a + ab * t)) - (ra + (rb - ra) * t);
  }
};

enum class Part { kForearm, kPalm, kThumb, kFinger };

struct NodeShape {
  int node = 0;
  int parent = -1;
  Part part = Part::kFinger;
  int segment = 0;  // 1..3 along a digit.
  double length = 0, radius = 0;
  Frame frame;
  std::vector<Cone> cones;
  double blend_with_parent = 0;
};

// Two parts joined by a smooth union of radius k.
struct Blend {
  int a = 0, b = 0;
  double k = 0;
  bool nested = false;  // Part of the heel's nested union.
};

class ImplicitHand {
 public:
  ImplicitHand(const HandModel& model, const std::vector<Transform>& fk) {
    const dactyl::CollisionModel collisions(model);
    shapes_.resize(model.node_count());
    const int palm = model.FindNode("palm");
    for (int i = 0; i < model.node_count(); ++i) {
      const dactyl::HandNode& n = model.nodes()[i];
      NodeShape& s = shapes_[i];
      s.node = i;
      s.parent = n.parent;
      s.frame = ToFrame(fk[i]);
      s.length = n.length * 1000;
      s.radius = n.radius * 1000;
      if (n.parent < 0) {
        s.part = Part::kForearm;
        s.blend_with_parent = 0;
      } else if (i == palm) {
        s.part = Part::kPalm;
        s.blend_with_parent = kBlendWrist;
      } else {
        s.part = n.name.rfind("thumb", 0) == 0 ? Part::kThumb : Part::kFinger;
        s.segment = n.name.back() - '0';
        s.blend_with_parent = n.parent == palm
                                  ? (s.part == Part::kThumb ? kBlendThenar : kBlendKnuckle)
                                  : kBlendDigit;
      }
    }
    for (const dactyl::CollisionCapsule& c : collisions.capsules()) {
      const Transform& t = fk[c.node];
      Cone cone{FromVec(t.Apply(c.a)), FromVec(t.Apply(c.b)), c.radius * 1000.0, c.radius * 1000.0};
      // A digit tapers to its child's radius (the tip to 92 % of its own);
      // where the two differ by more than kMaxTaper, they meet at
      // kTaperSplit of the way (the child's end has the pads and knuckles).
      const NodeShape& s = shapes_[c.node];
      if (s.part == Part::kThumb || s.part == Part::kFinger) {
        cone.rb = cone.ra * 0.92;
        for (const dactyl::CollisionCapsule& child : collisions.capsules()) {
          if (model.nodes()[child.node].parent != c.node) continue;
          const double rc = child.radius * 1000.0;
          cone.rb = cone.ra - rc > kMaxTaper ? cone.ra - (cone.ra - rc) * kTaperSplit : rc;
        }
        const int up = model.nodes()[c.node].parent;
        for (const dactyl::CollisionCapsule& parent : collisions.capsules()) {
          if (parent.node != up || shapes_[up].part != s.part) continue;
          const double rp = parent.radius * 1000.0;
          if (rp - cone.ra > kMaxTaper) cone.ra = rp - (rp - cone.ra) * kTaperSplit;
        }
      }
      shapes_[c.node].cones.push_back(cone);
    }
    palm_ = palm;
    thumb_ = model.FindNode("thumb_1");
    forearm_ = model.FindNode("forearm");
    auto in_heel = [&](int n) { return n == palm_ || n == thumb_ || n == forearm_; };
    for (const NodeShape& s : shapes_) {
      if (s.parent >= 0) {
        blends_.push_back(
            {s.node, s.parent, s.blend_with_parent, in_heel(s.node) && in_heel(s.parent)});
      }
    }
    if (thumb_ >= 0 && forearm_ >= 0) blends_.push_back({thumb_, forearm_, kBlendThenar, true});
  }

  const std::vector<NodeShape>& shapes() const { return shapes_; }
  bool InHeel(int node) const { return node == palm_ || node == thumb_ || node == forearm_; }
  // How far (mm) beyond the nearer of two parts of the heel the skin is
  // still bound to the farther: the wrist's whole fillet, less of the
  // thenar pad's (which would stretch across the palm when the thumb
  // crosses it).
  double HeelWeightReach(int a, int b) const {
    return (a == thumb_ || b == thumb_) ? kThenarWeightReach : kBlendWrist;
  }

  // The signed distance (mm, negative inside) from node i's own surface:
  // its cones and its reliefs.
  double NodeDistance(int i, P3 p) const {
    const NodeShape& s = shapes_[i];
    double d = 1e9;
    for (const Cone& c : s.cones) d = SmoothMin(d, c.Distance(p), kBlendWithinNode);
    if (d > 8) return d;  // Far away: no relief matters.
    return d - Relief(s, s.frame.ToLocal(p));
  }

  // The whole hand: every part joined to its parent (and the thumb to the
  // forearm) by a smooth union, the others by a plain one.
  double Distance(P3 p) const {
    double own[dactyl::kMaxNodes];
    double d = 1e9;
    for (const NodeShape& s : shapes_) {
      own[s.node] = NodeDistance(s.node, p);
      d = std::min(d, own[s.node]);
    }
    // The heel of the hand: palm, forearm and the thumb's metacarpal in one
    // nested smooth union (pairwise fillets would meet in a crease).
    if (palm_ >= 0 && forearm_ >= 0 && thumb_ >= 0) {
      d = std::min(d, SmoothMin(SmoothMin(own[palm_], own[forearm_], kBlendWrist), own[thumb_],
                                kBlendThenar));
    }
    for (const Blend& blend : blends_) {
      if (!blend.nested) d = std::min(d, SmoothMin(own[blend.a], own[blend.b], blend.k));
    }
    return d;
  }

  P3 Gradient(P3 p) const {
    const double h = 0.05;
    return Normalized({Distance(p + P3{h, 0, 0}) - Distance(p - P3{h, 0, 0}),
                       Distance(p + P3{0, h, 0}) - Distance(p - P3{0, h, 0}),
                       Distance(p + P3{0, 0, h}) - Distance(p - P3{0, 0, h})});
  }

  // The nail's share of the albedo at p (0: skin, 1: nail).
  double NailAmount(P3 p) const {
    double most = 0;
    for (const NodeShape& s : shapes_) {
      if (s.segment != 3) continue;
      const P3 q = s.frame.ToLocal(p);
      if (q.y < 0 || q.y > s.length + s.radius) continue;
      most = std::max(most, NailMask(s, q));
    }
    return most;
  }

 private:
  // Where a distal segment's nail is, 0..1, at q in its frame (the back of
  // the digit is -z).
  static double NailMask(const NodeShape& s, P3 q) {
    const double t = q.y / s.length;
    const double around = std::atan2(q.x, -q.z);  // 0 on the back.
    return Smoothstep(0.40, 0.50, t) * (1 - Smoothstep(0.95, 1.04, t)) *
           (1 - Smoothstep(0.62, 0.80, std::abs(around)));
  }

  // How far the skin stands out of (positive) or sinks into the cones at
  // q, in node i's frame.
  static double Relief(const NodeShape& s, P3 q) {
    double r = 0;
    switch (s.part) {
      case Part::kFinger:
      case Part::kThumb: {
        const double t = q.y / s.length;
        const double len = std::sqrt(q.x * q.x + q.z * q.z);
        const double palmar = len > 0 ? std::max(q.z / len, 0.0) : 0;
        const double back = len > 0 ? std::max(-q.z / len, 0.0) : 0;
        // The pad of each phalanx, fuller at the tip.
        r += (s.segment == 3 ? kTipPad * Bell(t, 0.62, 0.28) : kPad * Bell(t, 0.5, 0.45)) * palmar *
             palmar;
        // A knuckle on the back of the PIP and DIP joints (the thumb's MCP
        // and IP are flatter).
        if (s.segment <= 2 && s.part == Part::kFinger)
          r += kKnuckle * 0.5 * Bell(q.y, s.length, 4.5) * back * back;
        if (s.segment == 3) r += kNail * NailMask(s, q);
        break;
      }
      case Part::kPalm: {
        const double palmar = Smoothstep(0, s.radius * 0.6, q.z);
        const double back = Smoothstep(0, s.radius * 0.6, -q.z);
        // The hypothenar pad along the little-finger side of the heel of
        // the hand, and the hollow in the middle of the palm.
        r += kHypothenar * palmar * Bell(q.x, -26, 9) * Bell(q.y, 28, 18);
        r -= kPalmHollow * palmar * Bell(q.x, 2, 14) * Bell(q.y, 46, 14);
        // The knuckles of the fist: the metacarpal heads on the back.
        for (double kx : {21.3, 0.0, -17.5, -34.2}) {
          const double ky = kx > 20 ? 84.5 : kx > -1 ? 84.3 : kx > -20 ? 77.3 : 69.6;
          r += kKnuckle * back * Bell(q.x, kx, 5.5) * Bell(q.y, ky - 4, 7);
        }
        break;
      }
      case Part::kForearm:
        break;
    }
    return std::clamp(r, -kMaxRelief, kMaxRelief);
  }

  std::vector<NodeShape> shapes_;
  std::vector<Blend> blends_;
  int palm_ = -1, thumb_ = -1, forearm_ = -1;
};

// [SECTION] Surface nets

struct SurfaceMesh {
  std::vector<P3> positions;
  std::vector<std::array<uint32_t, 4>> quads;  // Facing outward, in order.
  std::vector<std::array<uint32_t, 3>> triangles;
};

SurfaceMesh MeshSurface(const ImplicitHand& hand) {
  P3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const NodeShape& s : hand.shapes()) {
    for (const Cone& c : s.cones) {
      for (P3 e : {c.a, c.b}) {
        const double r = std::max(c.ra, c.rb) + kMargin;
        lo = {std::min(lo.x, e.x - r), std::min(lo.y, e.y - r), std::min(lo.z, e.z - r)};
        hi = {std::max(hi.x, e.x + r), std::max(hi.y, e.y + r), std::max(hi.z, e.z + r)};
      }
    }
  }
  const int nx = static_cast<int>(std::ceil((hi.x - lo.x) / kCell)) + 1;
  // Along the forearm (y) the cells grow from kCell at the wrist to
  // kForearmCell in its middle (and back toward the elbow's rounded end): a
  // plain tube needs fewer rings.
  std::vector<double> ys;
  for (double y = lo.y; y < hi.y + kCell;) {
    ys.push_back(y);
    const double t = std::min(std::clamp((kFineFrom - y) / (kFineFrom - kCoarseFrom), 0.0, 1.0),
                              std::clamp((y - kElbowFine) / kElbowFine, 0.0, 1.0));
    y += kCell + (kForearmCell - kCell) * t;
  }
  const int ny = static_cast<int>(ys.size());
  const int nz = static_cast<int>(std::ceil((hi.z - lo.z) / kCell)) + 1;
  auto at = [&](int i, int j, int k) { return P3{lo.x + i * kCell, ys[j], lo.z + k * kCell}; };
  auto index = [&](int i, int j, int k) { return (static_cast<size_t>(k) * ny + j) * nx + i; };
  std::vector<float> field(static_cast<size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i)
        field[index(i, j, k)] = static_cast<float>(hand.Distance(at(i, j, k)));
    }
  }
  // One vertex in every cell whose corners change sign: the mean of the
  // crossings on its edges.
  SurfaceMesh mesh;
  std::map<size_t, uint32_t> cell_vertex;
  static const int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                   {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (int k = 0; k + 1 < nz; ++k) {
    for (int j = 0; j + 1 < ny; ++j) {
      for (int i = 0; i + 1 < nx; ++i) {
        float v[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = field[index(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2])];
          inside += v[c] < 0;
        }
        if (inside == 0 || inside == 8) continue;
        P3 sum;
        int crossings = 0;
        for (const auto& e : kEdge) {
          const float a = v[e[0]], b = v[e[1]];
          if ((a < 0) == (b < 0)) continue;
          const double t = a / (a - b);
          const P3 pa = at(i + kCorner[e[0]][0], j + kCorner[e[0]][1], k + kCorner[e[0]][2]);
          const P3 pb = at(i + kCorner[e[1]][0], j + kCorner[e[1]][1], k + kCorner[e[1]][2]);
          sum = sum + pa + (pb - pa) * t;
          ++crossings;
        }
        cell_vertex[index(i, j, k)] = static_cast<uint32_t>(mesh.positions.size());
        mesh.positions.push_back(sum * (1.0 / crossings));
      }
    }
  }
  // A quad around every grid edge whose ends change sign, made of the four
  // cells that share the edge, wound so that it faces outward.
  for (int k = 1; k + 1 < nz; ++k) {
    for (int j = 1; j + 1 < ny; ++j) {
      for (int i = 1; i + 1 < nx; ++i) {
        const float here = field[index(i, j, k)];
        for (int axis = 0; axis < 3; ++axis) {
          const int di = axis == 0, dj = axis == 1, dk = axis == 2;
          const float there = field[index(i + di, j + dj, k + dk)];
          if ((here < 0) == (there < 0)) continue;
          // The four cells around the edge, in order around it.
          int cells[4][3];
          if (axis == 0) {
            const int c[4][3] = {{i, j - 1, k - 1}, {i, j, k - 1}, {i, j, k}, {i, j - 1, k}};
            std::copy(&c[0][0], &c[0][0] + 12, &cells[0][0]);
          } else if (axis == 1) {
            const int c[4][3] = {{i - 1, j, k - 1}, {i - 1, j, k}, {i, j, k}, {i, j, k - 1}};
            std::copy(&c[0][0], &c[0][0] + 12, &cells[0][0]);
          } else {
            const int c[4][3] = {{i - 1, j - 1, k}, {i, j - 1, k}, {i, j, k}, {i - 1, j, k}};
            std::copy(&c[0][0], &c[0][0] + 12, &cells[0][0]);
          }
          uint32_t q[4];
          for (int c = 0; c < 4; ++c)
            q[c] = cell_vertex.at(index(cells[c][0], cells[c][1], cells[c][2]));
          // Inside at the edge's start: the quad faces +axis; flip otherwise.
          if (here >= 0) std::swap(q[1], q[3]);
          mesh.quads.push_back({q[0], q[1], q[2], q[3]});
        }
      }
    }
  }
  return mesh;
}

// Moves p onto the surface along the gradient (Newton steps).
P3 Project(const ImplicitHand& hand, P3 p) {
  for (int it = 0; it < 4; ++it) {
    const double d = hand.Distance(p);
    if (std::abs(d) < 1e-4) break;
    p = p - hand.Gradient(p) * d;
  }
  return p;
}

// Each quad as two triangles: split along its shorter diagonal unless
// that folds a triangle against the surface's normal and the other does
// not.
void Triangulate(const ImplicitHand& hand, SurfaceMesh* mesh) {
  auto faces_out = [&](uint32_t a, uint32_t b, uint32_t c) {
    const P3 pa = mesh->positions[a], pb = mesh->positions[b], pc = mesh->positions[c];
    return Dot(Cross(pb - pa, pc - pa), hand.Gradient((pa + pb + pc) * (1.0 / 3))) > 0;
  };
  mesh->triangles.clear();
  for (const auto& q : mesh->quads) {
    const P3 d02 = mesh->positions[q[2]] - mesh->positions[q[0]];
    const P3 d13 = mesh->positions[q[3]] - mesh->positions[q[1]];
    const bool split02_ok = faces_out(q[0], q[1], q[2]) && faces_out(q[0], q[2], q[3]);
    const bool split13_ok = faces_out(q[0], q[1], q[3]) && faces_out(q[1], q[2], q[3]);
    const bool use02 = split02_ok != split13_ok ? split02_ok : Dot(d02, d02) <= Dot(d13, d13);
    if (use02) {
      mesh->triangles.push_back({q[0], q[1], q[2]});
      mesh->triangles.push_back({q[0], q[2], q[3]});
    } else {
      mesh->triangles.push_back({q[0], q[1], q[3]});
      mesh->triangles.push_back({q[1], q[2], q[3]});
    }
  }
}

// Laplacian smoothing toward the neighbours' mean, each step projected back
// onto the surface: evens out the triangles without changing the shape.
void Relax(const ImplicitHand& hand, SurfaceMesh* mesh, int steps) {
  const size_t n = mesh->positions.size();
  std::vector<std::vector<uint32_t>> neighbours(n);
  for (const auto& q : mesh->quads) {
    for (int e = 0; e < 4; ++e) {
      neighbours[q[e]].push_back(q[(e + 1) % 4]);
      neighbours[q[(e + 1) % 4]].push_back(q[e]);
    }
  }
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  for (size_t v = 0; v < n; ++v) mesh->positions[v] = Project(hand, mesh->positions[v]);
  for (int step = 0; step < steps; ++step) {
    std::vector<P3> next(n);
    for (size_t v = 0; v < n; ++v) {
      P3 mean;
      for (uint32_t w : neighbours[v]) mean = mean + mesh->positions[w];
      mean = mean * (1.0 / std::max<size_t>(neighbours[v].size(), 1));
      next[v] = Project(hand, mesh->positions[v] + (mean - mesh->positions[v]) * 0.5);
    }
    mesh->positions = std::move(next);
  }
}

// What is wrong with the mesh as a closed surface: edges not shared by
// exactly two triangles, and triangles facing against their vertices'
// normals (folded).
struct MeshFaults {
  int open_edges = 0;
  int folded = 0;
};

MeshFaults FindFaults(const dactyl::Mesh& mesh) {
  MeshFaults faults;
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    for (int e = 0; e < 3; ++e) {
      ++uses[{std::min(v[e], v[(e + 1) % 3]), std::max(v[e], v[(e + 1) % 3])}];
    }
    const Vec3 a = mesh.positions[v[0]], b = mesh.positions[v[1]], c = mesh.positions[v[2]];
    const P3 face = Cross(FromVec(b - a), FromVec(c - a));
    const P3 n = FromVec(mesh.normals[v[0]] + mesh.normals[v[1]] + mesh.normals[v[2]]);
    if (Dot(face, n) <= 0) ++faults.folded;
  }
  for (const auto& [edge, count] : uses) faults.open_edges += count != 2;
  return faults;
}

// [SECTION] Weights

struct Influences {
  std::array<uint8_t, 4> joints{};
  std::array<float, 4> weights{};
};

// How a node's skin blends into its parent's across its joint: over a
// band `half_width` either side of the joint's plane (along the node's
// axis), and only where the skin lies within `reach` of the node's own
// surface (full up to reach.first, none past reach.second).
struct JointBand {
  double half_width = 0;
  std::pair<double, double> reach;
};

JointBand BandOf(const NodeShape& s) {
  switch (s.part) {
    case Part::kThumb:
      return {s.radius * kDigitBand, {0.6, 1.6}};
    case Part::kFinger:
      return {s.radius * (s.segment == 1 ? kKnuckleBand : kDigitBand), {0.6, 1.6}};
    case Part::kPalm:  // The heel weighs itself (Weigh).
    case Part::kForearm:
      break;
  }
  return {};
}

// The weights of the skin at p: the nearest part's, blended with its
// parent's across its own joint and with each child's across the child's.
// Outside the bands a vertex is bound wholly to one part, so it moves with
// that part's capsule.
Influences Weigh(const ImplicitHand& hand, P3 p) {
  const std::vector<NodeShape>& shapes = hand.shapes();
  const int n = static_cast<int>(shapes.size());
  int nearest = 0;
  std::vector<double> d(n);
  for (int i = 0; i < n; ++i) {
    d[i] = hand.NodeDistance(i, p);
    if (d[i] < d[nearest]) nearest = i;
  }
  // The share of node c's side of its joint at p, 0..1.
  auto child_side = [&](int c) {
    const JointBand band = BandOf(shapes[c]);
    const double t = shapes[c].frame.ToLocal(p).y;
    const double near = 1 - Smoothstep(band.reach.first, band.reach.second, d[c]);
    return Smoothstep(-band.half_width, band.half_width, t) * near;
  };
  std::vector<double> w(n, 0);
  const int parent = shapes[nearest].parent;
  if (hand.InHeel(nearest)) {
    // The heel of the hand (forearm, palm, thumb's metacarpal): its
    // fillets are wide and bound to the parts they join.
    // Only where the smooth union acts (within its radius), as the union
    // does: half and half where the two parts are equally near.
    double total = 0;
    for (int i = 0; i < n; ++i) {
      if (!hand.InHeel(i)) continue;
      const double h =
          i == nearest ? 1
                       : std::max(1 - (d[i] - d[nearest]) / hand.HeelWeightReach(i, nearest), 0.0);
      w[i] = i == nearest ? 1 : h * h * h;
      total += w[i];
    }
    for (double& v : w) v /= total;
  } else if (parent >= 0) {
    const JointBand band = BandOf(shapes[nearest]);
    const double t = shapes[nearest].frame.ToLocal(p).y;
    const double own = Smoothstep(-band.half_width, band.half_width, t);
    w[nearest] = own;
    w[parent] = 1 - own;
  } else {
    w[nearest] = 1;
  }
  // Children that are not in the heel take their side of their joints
  // from their parent's weight.
  const std::vector<double> before = w;
  for (int c = 0; c < n; ++c) {
    const int up = shapes[c].parent;
    if (up < 0 || hand.InHeel(c) || c == nearest || before[up] <= 0) continue;
    const double share = child_side(c) * before[up];
    w[c] += share;
    w[up] = std::max(w[up] - share, 0.0);
  }
  // Skin the smooth unions added (a fillet: the surface stands out of
  // every part's own) is shared with the second-nearest part, up to half.
  const double fillet = d[nearest] - hand.Distance(p);
  if (fillet > kFilletStart) {
    int second = nearest == 0 ? 1 : 0;
    for (int i = 0; i < n; ++i) {
      if (i != nearest && d[i] < d[second]) second = i;
    }
    const double mix = 0.5 * Smoothstep(kFilletStart, kFilletFull, fillet);
    for (double& v : w) v *= 1 - mix;
    w[second] += mix;
  }
  std::vector<std::pair<double, int>> scored;
  for (int i = 0; i < n; ++i) {
    if (w[i] > kLeastWeight) scored.push_back({w[i], i});
  }
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  scored.resize(std::min<size_t>(scored.size(), 4));
  double total = 0;
  for (const auto& s : scored) total += s.first;
  Influences out;
  for (size_t k = 0; k < scored.size(); ++k) {
    out.joints[k] = static_cast<uint8_t>(scored[k].second);
    out.weights[k] = static_cast<float>(scored[k].first / total);
  }
  return out;
}

// [SECTION] Corrective shapes

// Where the heel folds: the wrist at both limits of its flexion, the
// thumb's metacarpal flexed across the palm. Each is driven by its node's
// flexion (its long axis's swing about its x axis), from rest to the
// limit.
struct CorrectiveSpec {
  const char* name;
  const char* node;
  dactyl::Dof dof;
  double from, to;  // Degrees of the DOF.
};
constexpr CorrectiveSpec kCorrectives[] = {
    {"wrist_x 80", "palm", dactyl::Dof::kWristX, 0, 80},
    {"wrist_x -70", "palm", dactyl::Dof::kWristX, 0, -70},
    {"thumb_1x 60", "thumb_1", dactyl::Dof::kThumb1x, 0, 60},
};

std::vector<Transform> Fk(const HandModel& model, const dactyl::Phase& phase) {
  std::vector<Transform> out(model.node_count());
  dactyl::ComputeForwardKinematics(model, phase, out.data(), model.node_count());
  return out;
}

// How far (mm) a corrective may move a vertex, how many rounds relax the
// moved skin over the posed surface and how far each goes toward its
// neighbours' mean, and how far (mm) under the posed surface skin sunk
// into it stays.
constexpr double kMaxCorrection = 10;
constexpr int kCorrectionRelaxSteps = 25;
constexpr double kCorrectionRelaxRate = 0.8;
constexpr double kSunkLayer = 1.0;
// A vertex bound this much to each of the turning node and its parent
// takes its whole move; less, less of it.
constexpr double kFullBlend = 0.05;

// True when node `n` is `top` or below it.
bool Within(const HandModel& model, int n, int top) {
  for (; n >= 0; n = model.nodes()[n].parent) {
    if (n == top) return true;
  }
  return false;
}

// `q` moved along `hand`'s gradient until it stands `distance` (mm) off
// its surface.
P3 ToDistance(const ImplicitHand& hand, P3 q, double distance, int steps) {
  for (int it = 0; it < steps; ++it) q = q - hand.Gradient(q) * (hand.Distance(q) - distance);
  return q;
}

// The offsets (model space at rest, metres) and normal offsets that carry
// `skin` (bound at rest, `rest` its FK, `rest_hand` the implicit hand
// there) posed at `pose` onto the implicit hand posed there: each vertex
// of the joint's blend moved along the posed surface's gradient until it
// stands off that surface as far as it stands off the rest one, then the
// moved skin relaxed over the posed surface (each vertex toward its
// neighbours' mean, kept at its distance off it: skin the turn crowds
// together would otherwise crumple), and the moves turned back into the
// rest frame by the vertex's own skinning rotation.
void CorrectiveOffsets(const HandModel& model, const dactyl::Skin& skin,
                       const std::vector<Transform>& rest, const ImplicitHand& rest_hand,
                       const dactyl::Phase& pose, int node, std::vector<Vec3>* offsets,
                       std::vector<Vec3>* normal_offsets) {
  const std::vector<Transform> fk = Fk(model, pose);
  const ImplicitHand posed_hand(model, fk);
  std::vector<Transform> transforms(skin.joint_count());
  dactyl::PoseSkinJoints(skin, rest.data(), fk.data(), transforms.data());
  std::vector<Vec3> posed, axes[3];
  dactyl::SkinVertices(skin, transforms.data(), nullptr, &posed, nullptr);
  // The vertices' skinning rotations: their columns, as normals.
  dactyl::Skin probe = skin;
  const Vec3 units[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a) {
    std::fill(probe.mesh.normals.begin(), probe.mesh.normals.end(), units[a]);
    std::vector<Vec3> unused;
    dactyl::SkinVertices(probe, transforms.data(), nullptr, &unused, &axes[a]);
  }
  const size_t n = posed.size();
  std::vector<P3> move(n);
  std::vector<double> fade(n, 0);   // How much of its move a vertex takes.
  std::vector<double> stand(n, 0);  // How far off the posed surface it stays (mm).
  for (size_t v = 0; v < n; ++v) {
    // Only the joint's own blend moves: skin bound both to the node that
    // turns (or a node below it: the web between the thumb's phalanx and
    // the palm) and to its parent, as the posed hand says; skin bound
    // wholly to one side moves with its capsules (which must fit it), and
    // between the two a little of the move.
    double driver = 0, parent = 0;
    for (int k = 0; k < dactyl::kMaxSkinInfluences; ++k) {
      const int joint = skin.joint_indices[v][k];
      if (Within(model, joint, node)) driver += skin.weights[v][k];
      if (joint == model.nodes()[node].parent) parent += skin.weights[v][k];
    }
    fade[v] = Smoothstep(0, kFullBlend, std::min(driver, parent));
    if (fade[v] <= 0) continue;
    // Skin that stands out of the posed hand is drawn onto it, and skin
    // folded into it lifted to kSunkLayer under it (so that two layers
    // never coincide).
    double keep = rest_hand.Distance(FromVec(skin.mesh.positions[v]));
    P3 q = FromVec(posed[v]);
    const double now = posed_hand.Distance(q);
    if (now < keep - kSunkLayer)
      keep -= kSunkLayer;
    else if (now < keep)
      keep = now;
    stand[v] = keep;
    move[v] = ToDistance(posed_hand, q, keep, 4) - FromVec(posed[v]);
  }
  std::vector<std::vector<uint32_t>> neighbours(n);
  for (size_t t = 0; t + 2 < skin.mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = skin.mesh.indices[t + e], b = skin.mesh.indices[t + (e + 1) % 3];
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
  }
  std::vector<P3> at(n);
  for (size_t v = 0; v < n; ++v) at[v] = FromVec(posed[v]) + move[v];
  for (int step = 0; step < kCorrectionRelaxSteps; ++step) {
    std::vector<P3> next = at;
    for (size_t v = 0; v < n; ++v) {
      if (fade[v] <= 0 || neighbours[v].empty()) continue;
      P3 mean;
      for (uint32_t w : neighbours[v]) mean = mean + at[w];
      mean = mean * (1.0 / neighbours[v].size());
      P3 q = ToDistance(posed_hand, at[v] + (mean - at[v]) * kCorrectionRelaxRate, stand[v], 3);
      // At most kMaxCorrection from where blending puts it, on the surface.
      const P3 m = q - FromVec(posed[v]);
      if (Length(m) > kMaxCorrection) {
        q = ToDistance(posed_hand, FromVec(posed[v]) + m * (kMaxCorrection / Length(m)), stand[v],
                       3);
      }
      next[v] = q;
    }
    at = std::move(next);
  }
  for (size_t v = 0; v < n; ++v) {
    if (fade[v] <= 0) continue;
    P3 m = at[v] - FromVec(posed[v]);
    if (Length(m) > kMaxCorrection) m = m * (kMaxCorrection / Length(m));
    move[v] = m;
  }
  for (size_t v = 0; v < n; ++v) move[v] = move[v] * fade[v];
  offsets->assign(n, Vec3{});
  normal_offsets->assign(n, Vec3{});
  for (size_t v = 0; v < n; ++v) {
    // R^T m: the rows of R are its columns' components.
    const P3 c0 = FromVec(axes[0][v]) * 0.001, c1 = FromVec(axes[1][v]) * 0.001,
             c2 = FromVec(axes[2][v]) * 0.001;
    const P3 m = move[v];
    (*offsets)[v] = ToVec(P3{Dot(c0, m), Dot(c1, m), Dot(c2, m)});
    // The normal turned toward the posed surface's, as much as it moves.
    if (fade[v] <= 0) continue;
    const P3 target = posed_hand.Gradient(FromVec(posed[v]) + m);
    const Vec3 bind_normal = ToDirection(P3{Dot(c0, target), Dot(c1, target), Dot(c2, target)});
    (*normal_offsets)[v] = (bind_normal - skin.mesh.normals[v]) * static_cast<float>(fade[v]);
  }
}

// [SECTION] The program

dactyl::Phase SpreadPose() {
  dactyl::Phase p;
  p[dactyl::Dof::kIndex1z] = kSpreadIndex;
  p[dactyl::Dof::kRing1z] = kSpreadRing;
  p[dactyl::Dof::kPinky1z] = kSpreadPinky;
  p[dactyl::Dof::kThumb1z] = kSpreadThumb;
  return p;
}

// The rest-pose surface as Wavefront OBJ (mm), for a look at it.
void WriteObj(const dactyl::Skin& skin, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return;
  for (const Vec3& p : skin.mesh.positions)
    std::fprintf(f, "v %.3f %.3f %.3f\n", p.x * 1000, p.y * 1000, p.z * 1000);
  for (const Vec3& n : skin.mesh.normals) std::fprintf(f, "vn %.4f %.4f %.4f\n", n.x, n.y, n.z);
  for (size_t t = 0; t + 2 < skin.mesh.indices.size(); t += 3) {
    const uint32_t a = skin.mesh.indices[t] + 1, b = skin.mesh.indices[t + 1] + 1,
                   c = skin.mesh.indices[t + 2] + 1;
    std::fprintf(f, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
  }
  std::fclose(f);
}

int Run(const std::string& model_path, const std::string& out_path, const std::string& obj_path) {
  dactyl::Result<HandModel> loaded = dactyl::LoadHandModel(model_path);
  for (const dactyl::Problem& p : loaded.problems)
    std::fprintf(stderr, "%s\n", p.ToString().c_str());
  if (!loaded.ok()) return 1;
  const HandModel& model = *loaded.value;
  const std::vector<Transform> spread = Fk(model, SpreadPose());
  const std::vector<Transform> rest = Fk(model, dactyl::Phase{});
  const ImplicitHand hand(model, spread);
  SurfaceMesh surface = MeshSurface(hand);
  Relax(hand, &surface, 3);
  Triangulate(hand, &surface);

  // The skin in the spread pose, bound to the nodes there.
  dactyl::Skin skin;
  for (int i = 0; i < model.node_count(); ++i) {
    const dactyl::HandNode& node = model.nodes()[i];
    skin.joints.push_back({node.name, node.parent, spread[i], i, Transform{}});
  }
  for (const P3& p : surface.positions) {
    skin.mesh.positions.push_back(ToVec(p));
    skin.mesh.normals.push_back(ToDirection(hand.Gradient(p)));
    const Influences in = Weigh(hand, p);
    skin.joint_indices.push_back(in.joints);
    skin.weights.push_back(in.weights);
    const float nail = static_cast<float>(hand.NailAmount(p));
    skin.colors.push_back(dactyl::kSkinAlbedo + (kNailColor - dactyl::kSkinAlbedo) * nail);
  }
  for (const auto& t : surface.triangles)
    skin.mesh.indices.insert(skin.mesh.indices.end(), t.begin(), t.end());

  // Posed into the rest pose and bound there.
  std::vector<Transform> transforms(model.node_count());
  dactyl::PoseSkinJoints(skin, spread.data(), rest.data(), transforms.data());
  std::vector<Vec3> positions, normals;
  dactyl::SkinVertices(skin, transforms.data(), nullptr, &positions, &normals);
  skin.mesh.positions = std::move(positions);
  skin.mesh.normals = std::move(normals);
  for (int i = 0; i < model.node_count(); ++i) skin.joints[i].bind = rest[i];

  // The corrective shapes of the heel's limits (docs/hand-meshes.md).
  const ImplicitHand rest_hand(model, rest);
  for (const CorrectiveSpec& spec : kCorrectives) {
    dactyl::SkinCorrective c;
    c.name = spec.name;
    c.node = model.FindNode(spec.node);
    if (c.node < 0 || model.nodes()[c.node].parent < 0) {
      std::fprintf(stderr, "%s: the hand model has no node '%s' under another for the shape %s\n",
                   model_path.c_str(), spec.node, spec.name);
      return 1;
    }
    c.parent = model.nodes()[c.node].parent;
    c.axis = {1, 0, 0};
    c.from = static_cast<float>(spec.from * kPi / 180);
    c.to = static_cast<float>(spec.to * kPi / 180);
    dactyl::Phase pose;
    pose[spec.dof] = static_cast<float>(spec.to);
    CorrectiveOffsets(model, skin, rest, rest_hand, pose, c.node, &c.offsets, &c.normal_offsets);
    double most = 0;
    int moved = 0;
    for (const Vec3& o : c.offsets) {
      most = std::max(most, Length(FromVec(o)));
      moved += Length(FromVec(o)) > 0.1;
    }
    std::printf("corrective %-12s %5d vertices moved more than 0.1 mm, at most %.1f mm\n",
                spec.name, moved, most);
    skin.correctives.push_back(std::move(c));
  }

  // How closely the capsules follow the skin at rest (docs/hand-meshes.md).
  const dactyl::CollisionModel collisions(model);
  const std::vector<dactyl::CapsuleFit> fits =
      dactyl::MeasureSkinFit(collisions, skin, dactyl::TintNodes(skin), rest.data(),
                             skin.mesh.positions, skin.mesh.normals);
  for (const dactyl::CapsuleFit& fit : fits) {
    std::printf("%-22s %5d vertices %4d samples  skin->capsule %.2f mm  capsule->skin %.2f mm\n",
                collisions.capsules()[fit.capsule].name.c_str(), fit.skin_vertices,
                fit.surface_samples, fit.skin_to_capsule * 1000, fit.capsule_to_skin * 1000);
  }

  const MeshFaults faults = FindFaults(skin.mesh);
  if (faults.open_edges != 0) {
    std::fprintf(stderr, "%s: not written: %d open edges\n", out_path.c_str(), faults.open_edges);
    return 1;
  }

  std::string why;
  if (!dactyl::ValidateSkin(skin, model, &why)) {
    std::fprintf(stderr, "%s: %s\n", out_path.c_str(), why.c_str());
    return 1;
  }
  if (!obj_path.empty()) WriteObj(skin, obj_path);
  const dactyl::GltfAsset asset = dactyl::BuildSkinnedGltf(model, skin, dactyl::Timeline{}, "");
  const dactyl::Problems written = dactyl::WriteGltf(out_path, asset);
  for (const dactyl::Problem& p : written) std::fprintf(stderr, "%s\n", p.ToString().c_str());
  if (written.HasErrors()) return 1;
  std::printf("%s: %d vertices, %d triangles (%d folded in the webs), %d joints\n",
              out_path.c_str(), skin.vertex_count(), skin.mesh.triangle_count(), faults.folded,
              skin.joint_count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--obj")) {
    std::fprintf(stderr,
                 "usage: %s HAND_JSON OUT.glb [--obj OUT.obj]\n"
                 "Writes the skinned hand (one continuous mesh bound to the hand model's "
                 "nodes).\n",
                 argv[0]);
    return 2;
  }
  return Run(argv[1], argv[2], argc == 5 ? argv[4] : "");
}

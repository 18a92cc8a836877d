// SPDX-License-Identifier: MIT
// dactyl-hand-mesh-generator: writes the mesh of every node of the hand
// model (forearm.obj, palm.obj, thumb_1.obj ... pinky_3.obj) from the
// hand-model file, so that the meshes follow the model's proportions.
//
//   dactyl-hand-mesh-generator assets/hand/hand.json assets/hand/
//
// Each mesh is a closed surface in its node's frame: the origin at the
// node's joint, the segment along +y, the palm side toward +z, lengths in
// millimetres, triangles counter-clockwise seen from outside. A digit
// segment is a tapering tube with an elliptical cross-section whose ends
// are half-ellipsoids centred on the joints; because such an end is a solid
// of revolution about the joint's flexion axis (x), the two segments of a
// joint cover its outside at every flexion. docs/hand-meshes.md describes
// the shapes. The output depends only on the input: running the program
// twice writes the same bytes.
//
// Sections: shape constants, geometry, surface meshes, tubes (digit
// segments and the forearm), the palm, the program.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dactyl/io/file_util.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/model/hand_model.h"
#include "generator_geometry.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// [SECTION] Shape constants (mm, or fractions)

// Digit cross-sections: depth (z) over width (x), and the exponent of the
// superellipse that makes the middle of the palm side a flatter pad (2 is
// the ellipse of the ends).
constexpr double kDepthOverWidth = 0.85;
constexpr double kPadExponent = 2.8;
// How much narrower a phalanx is at mid-shaft than at its joints.
constexpr double kWaist = 0.05;
// The fingertip: its half-width over the DIP's, the length of its rounded
// end over that half-width, and how far the pulp reaches past the segment
// length (the model's lengths run joint centre to joint centre and fall
// about 1% short of the hand length).
constexpr double kTipWidth = 0.9;
constexpr double kTipRoundness = 1.05;
constexpr double kTipPastLength = 1.0;
// The nail: a raised pad on the back (-z) of each distal segment.
constexpr double kNailThickness = 0.45;
constexpr double kNailStart = 0.42;                // Cuticle, as a fraction of length.
constexpr double kNailShortOfTip = 2.5;            // Free edge, before the tip.
constexpr double kNailHalfAngle = 46 * kPi / 180;  // Around the back.
constexpr double kNailEdge = 1.0;                  // Width of its rounded edge.
constexpr double kNailEdgeAngle = 8 * kPi / 180;

// The forearm: half-width and half-depth at the elbow and at the wrist
// (60 x 40 mm), what its muscles add to them at their widest, 40% of the
// way down, and the lengths of its rounded ends.
constexpr double kElbowHalfWidth = 34, kElbowHalfDepth = 29;
constexpr double kWristHalfWidth = 30, kWristHalfDepth = 20;
constexpr double kBellyWidth = 3.6, kBellyDepth = 1.2;
constexpr double kElbowEnd = 24, kWristEnd = 18;

// The palm: how far its base reaches back into the forearm, past the MCP
// line, and past the outer fingers' sides; how round its outline's corners
// and its rim are; its half-thickness on the back and on the palm side at
// the wrist, at mid-palm and at the MCP line (28-30 mm at mid-palm).
constexpr double kPalmBase = -8;
constexpr double kPalmPastMcp = 3;
constexpr double kPalmRadialMargin = 5, kPalmUlnarMargin = 7;
constexpr double kPalmCorner = 14;
constexpr double kRimRoundness = 0.75;  // Rim width over half-thickness.
constexpr double kBackWrist = 17, kBackMid = 12.5, kBackMcp = 9.5;
constexpr double kFrontWrist = 17, kFrontMid = 15.5, kFrontMcp = 11;

// Resolution: vertices around a tube, rings in its ends, and the spacing of
// the rings along its body (mm).
struct Resolution {
  int around;
  int base_rings;
  int tip_rings;
  double ring_spacing;
  int min_body_rings;
};
constexpr Resolution kSegmentResolution = {24, 5, 5, 7.0, 3};
constexpr Resolution kDistalResolution = {28, 5, 7, 2.0, 5};
constexpr Resolution kForearmResolution = {40, 6, 6, 20.0, 6};
constexpr int kPalmAround = 64, kPalmRings = 26;

// [SECTION] Geometry

using namespace dactyl::generator;  // NOLINT: P3 and its helpers.

// A smooth curve through points (x, y) sorted by x: cubic Hermite pieces
// with finite-difference slopes, continued straight past the ends.
class Curve {
 public:
  explicit Curve(std::vector<std::pair<double, double>> points)
      : p_(std::move(points)), slope_(p_.size()) {
    const size_t n = p_.size();
    for (size_t i = 0; i < n; ++i) {
      const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
      slope_[i] = (p_[b].second - p_[a].second) / (p_[b].first - p_[a].first);
    }
  }
  double operator()(double x) const {
    if (x <= p_.front().first) {
      return p_.front().second + slope_.front() * (x - p_.front().first);
    }
    if (x >= p_.back().first) {
      return p_.back().second + slope_.back() * (x - p_.back().first);
    }
    size_t i = 0;
    while (x > p_[i + 1].first) ++i;
    const double h = p_[i + 1].first - p_[i].first;
    const double t = (x - p_[i].first) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p_[i].second + (t3 - 2 * t2 + t) * h * slope_[i] +
           (-2 * t3 + 3 * t2) * p_[i + 1].second + (t3 - t2) * h * slope_[i + 1];
  }

 private:
  std::vector<std::pair<double, double>> p_;
  std::vector<double> slope_;
};

// [SECTION] Surface meshes

class SurfaceMesh {
 public:
  // A closed surface from rings of equally many points between two poles:
  // fans at the poles, strips of quads between rings, each split along its
  // shorter diagonal. Turned so that the triangles face outward.
  static SurfaceMesh FromRings(P3 first_pole, const std::vector<std::vector<P3>>& rings,
                               P3 last_pole) {
    SurfaceMesh mesh;
    const int n = static_cast<int>(rings.front().size());
    const int first = mesh.Add(first_pole);
    std::vector<int> start;
    for (const std::vector<P3>& ring : rings) {
      start.push_back(static_cast<int>(mesh.positions_.size()));
      for (const P3& p : ring) mesh.Add(p);
    }
    const int last = mesh.Add(last_pole);
    auto at = [&](size_t ring, int j) { return start[ring] + (j % n); };
    for (int j = 0; j < n; ++j) mesh.triangles_.push_back({first, at(0, j + 1), at(0, j)});
    for (size_t k = 0; k + 1 < rings.size(); ++k) {
      for (int j = 0; j < n; ++j) {
        const int a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
        if (Length(mesh.positions_[b] - mesh.positions_[d]) <
            Length(mesh.positions_[a] - mesh.positions_[c])) {
          mesh.triangles_.push_back({a, b, d});
          mesh.triangles_.push_back({b, c, d});
        } else {
          mesh.triangles_.push_back({a, b, c});
          mesh.triangles_.push_back({a, c, d});
        }
      }
    }
    const size_t k = rings.size() - 1;
    for (int j = 0; j < n; ++j) mesh.triangles_.push_back({last, at(k, j), at(k, j + 1)});
    if (mesh.SignedVolume() < 0) {
      for (std::array<int, 3>& t : mesh.triangles_) std::swap(t[1], t[2]);
    }
    return mesh;
  }

  // Moves every vertex along its normal by height(position).
  void Displace(const std::function<double(P3)>& height) {
    const std::vector<P3> normals = Normals();
    for (size_t i = 0; i < positions_.size(); ++i) {
      positions_[i] = positions_[i] + normals[i] * height(positions_[i]);
    }
  }

  // Unit vertex normals: the triangles' normals around each vertex,
  // weighted by their angle there.
  std::vector<P3> Normals() const {
    std::vector<P3> sum(positions_.size());
    for (const std::array<int, 3>& t : triangles_) {
      const P3 cross =
          Cross(positions_[t[1]] - positions_[t[0]], positions_[t[2]] - positions_[t[0]]);
      if (Length(cross) == 0) continue;
      const P3 n = Normalized(cross);
      for (int k = 0; k < 3; ++k) {
        const P3 a = Normalized(positions_[t[(k + 1) % 3]] - positions_[t[k]]);
        const P3 b = Normalized(positions_[t[(k + 2) % 3]] - positions_[t[k]]);
        sum[t[k]] = sum[t[k]] + n * std::acos(std::clamp(Dot(a, b), -1.0, 1.0));
      }
    }
    for (P3& n : sum) n = Normalized(n);
    return sum;
  }

  double SignedVolume() const {
    double six = 0;
    for (const std::array<int, 3>& t : triangles_) {
      six += Dot(positions_[t[0]], Cross(positions_[t[1]], positions_[t[2]]));
    }
    return six / 6;
  }

  // True when every edge is shared by exactly two triangles that run it in
  // opposite directions.
  bool IsClosedAndOriented() const {
    std::map<std::pair<int, int>, int> edges;
    for (const std::array<int, 3>& t : triangles_) {
      for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    }
    for (const auto& [edge, count] : edges) {
      const auto back = edges.find({edge.second, edge.first});
      if (count != 1 || back == edges.end() || back->second != 1) return false;
    }
    return true;
  }

  // True when every triangle faces away from `centre`: the surface has no
  // folds as seen from there.
  bool FacesAwayFrom(P3 centre) const {
    for (const std::array<int, 3>& t : triangles_) {
      const P3 a = positions_[t[0]], b = positions_[t[1]], c = positions_[t[2]];
      if (Dot(Cross(b - a, c - a), a + b + c - centre * 3) <= 0) return false;
    }
    return true;
  }

  void Bounds(P3* lo, P3* hi) const {
    *lo = *hi = positions_.front();
    for (const P3& p : positions_) {
      lo->x = std::min(lo->x, p.x), hi->x = std::max(hi->x, p.x);
      lo->y = std::min(lo->y, p.y), hi->y = std::max(hi->y, p.y);
      lo->z = std::min(lo->z, p.z), hi->z = std::max(hi->z, p.z);
    }
  }

  int triangle_count() const { return static_cast<int>(triangles_.size()); }

  // Wavefront OBJ: `v` (mm, to 0.1 um), `vn`, `f v//vn`.
  std::string ToObj(const std::string& header) const {
    std::string out = header;
    char line[128];
    auto fixed = [](double v, double scale) {
      const double r = std::round(v * scale) / scale;
      return r == 0 ? 0.0 : r;  // No "-0.0000".
    };
    for (const P3& p : positions_) {
      std::snprintf(line, sizeof line, "v %.4f %.4f %.4f\n", fixed(p.x, 1e4), fixed(p.y, 1e4),
                    fixed(p.z, 1e4));
      out += line;
    }
    for (const P3& n : Normals()) {
      std::snprintf(line, sizeof line, "vn %.5f %.5f %.5f\n", fixed(n.x, 1e5), fixed(n.y, 1e5),
                    fixed(n.z, 1e5));
      out += line;
    }
    for (const std::array<int, 3>& t : triangles_) {
      std::snprintf(line, sizeof line, "f %d//%d %d//%d %d//%d\n", t[0] + 1, t[0] + 1, t[1] + 1,
                    t[1] + 1, t[2] + 1, t[2] + 1);
      out += line;
    }
    return out;
  }

 private:
  int Add(P3 p) {
    positions_.push_back(p);
    return static_cast<int>(positions_.size()) - 1;
  }

  std::vector<P3> positions_;
  std::vector<std::array<int, 3>> triangles_;
};

// [SECTION] Tubes: digit segments and the forearm

// A tube along +y: a body from body_start to body_end whose cross-section
// at t in 0..1 is an ellipse of the given half-width and half-depth, a
// superellipse of exponent palm_exponent on the +z side; each end a
// half-ellipsoid that continues the end's cross-section, reaching
// base_length before body_start and tip_length past body_end.
struct Tube {
  double body_start = 0, body_end = 0;
  std::function<double(double)> half_width, half_depth, palm_exponent;
  double base_length = 0, tip_length = 0;
  Resolution resolution{};
};

// Distance from the axis to the cross-section's outline in direction theta
// (theta = 0 toward +x, pi/2 toward +z).
double SectionRadius(double theta, double w, double b, double palm_exponent) {
  const double n = std::sin(theta) > 0 ? palm_exponent : 2.0;
  const double c = std::fabs(std::cos(theta)) / w, s = std::fabs(std::sin(theta)) / b;
  return 1 / std::pow(std::pow(c, n) + std::pow(s, n), 1 / n);
}

SurfaceMesh BuildTube(const Tube& tube) {
  const Resolution& res = tube.resolution;
  auto ring = [&](double t, double y, double scale) {
    const double w = tube.half_width(t), b = tube.half_depth(t);
    const double n = tube.palm_exponent(t);
    std::vector<P3> points;
    for (int j = 0; j < res.around; ++j) {
      const double theta = 2 * kPi * j / res.around;
      const double r = SectionRadius(theta, w, b, n) * scale;
      points.push_back({r * std::cos(theta), y, r * std::sin(theta)});
    }
    return points;
  };
  std::vector<std::vector<P3>> rings;
  for (int k = 1; k < res.base_rings; ++k) {
    const double lat = kPi / 2 * (1 - double(k) / res.base_rings);
    rings.push_back(ring(0, tube.body_start - tube.base_length * std::sin(lat), std::cos(lat)));
  }
  const double length = tube.body_end - tube.body_start;
  const int body = std::max(res.min_body_rings, int(std::lround(length / res.ring_spacing)));
  for (int i = 0; i <= body; ++i) {
    const double t = double(i) / body;
    rings.push_back(ring(t, tube.body_start + t * length, 1));
  }
  for (int k = 1; k < res.tip_rings; ++k) {
    const double lat = kPi / 2 * double(k) / res.tip_rings;
    rings.push_back(ring(1, tube.body_end + tube.tip_length * std::sin(lat), std::cos(lat)));
  }
  return SurfaceMesh::FromRings({0, tube.body_start - tube.base_length, 0}, rings,
                                {0, tube.body_end + tube.tip_length, 0});
}

// The shape of a phalanx (or thumb metacarpal) from the joint at its base,
// of half-width r0, to the next joint at `length`, of half-width r1; the
// ends are solids of revolution about x centred on the joints. A distal
// segment (r1 = 0) ends in a fingertip with a nail.
SurfaceMesh BuildDigitSegment(double r0, double r1, double length) {
  const bool distal = r1 == 0;
  Tube tube;
  tube.resolution = distal ? kDistalResolution : kSegmentResolution;
  const double tip_half_width = distal ? kTipWidth * r0 : r1;
  tube.half_width = [=](double t) {
    const double waist = std::sin(kPi * t);
    return Lerp(r0, tip_half_width, Smoothstep(0, 1, t)) * (1 - kWaist * waist * waist);
  };
  tube.half_depth = [w = tube.half_width](double t) { return kDepthOverWidth * w(t); };
  tube.palm_exponent = [](double t) {
    const double pad = std::sin(kPi * t);
    return 2 + (kPadExponent - 2) * pad * pad;
  };
  tube.base_length = kDepthOverWidth * r0;
  if (distal) {
    tube.tip_length = kTipRoundness * tip_half_width;
    tube.body_end = length + kTipPastLength - tube.tip_length;
  } else {
    tube.tip_length = kDepthOverWidth * r1;
    tube.body_end = length;
  }
  SurfaceMesh mesh = BuildTube(tube);
  if (distal) {
    const double start = kNailStart * length;
    const double end = length + kTipPastLength - kNailShortOfTip;
    mesh.Displace([=](P3 p) {
      // Angle from the back (-z) around the axis.
      const double from_back = std::fabs(std::atan2(p.x, -p.z));
      const double across = 1 - Smoothstep(kNailHalfAngle - kNailEdgeAngle,
                                           kNailHalfAngle + kNailEdgeAngle, from_back);
      const double along =
          Smoothstep(start, start + kNailEdge, p.y) * (1 - Smoothstep(end - kNailEdge, end, p.y));
      return kNailThickness * across * along;
    });
  }
  return mesh;
}

SurfaceMesh BuildForearm(double length) {
  Tube tube;
  tube.resolution = kForearmResolution;
  tube.body_start = kElbowEnd;
  tube.body_end = length;
  auto profile = [](double elbow, double wrist, double belly) {
    return [=](double t) {
      // sin^2(pi t) (1 - t) peaks at 0.5448 near t = 0.41.
      const double s = std::sin(kPi * t);
      return Lerp(elbow, wrist, Smoothstep(0, 1, t)) + belly * s * s * (1 - t) / 0.5448;
    };
  };
  tube.half_width = profile(kElbowHalfWidth, kWristHalfWidth, kBellyWidth);
  tube.half_depth = profile(kElbowHalfDepth, kWristHalfDepth, kBellyDepth);
  tube.palm_exponent = [](double) { return 2.0; };
  tube.base_length = kElbowEnd;
  tube.tip_length = kWristEnd;
  return BuildTube(tube);
}

// [SECTION] The palm

// The palm as an implicit surface (negative inside): a slab whose outline
// runs from the wrist to the arc of the MCP joints, with a rounded rim and
// a thickness that tapers toward the fingers, merged smoothly with the
// thenar and hypothenar eminences.
class PalmShape {
 public:
  struct Finger {
    double x, y, radius;  // MCP position and the proximal phalanx' radius.
  };
  // `fingers` sorted by x (little finger first); `thumb` is the CMC
  // position and `thumb_axis` the direction of the thumb metacarpal.
  PalmShape(const std::vector<Finger>& fingers, P3 thumb, P3 thumb_axis)
      : top_(Top(fingers)),
        ulnar_(Side(fingers.front(), -1, kPalmUlnarMargin, 0.8)),
        radial_(Side(fingers.back(), 1, kPalmRadialMargin, 0.6)),
        back_(Thickness(McpY(fingers), kBackWrist, kBackMid, kBackMcp)),
        front_(Thickness(McpY(fingers), kFrontWrist, kFrontMid, kFrontMcp)) {
    const double mcp = McpY(fingers);
    x_mid_ = (radial_(mcp) + ulnar_(mcp)) / 2;
    half_breadth_ = (radial_(mcp) - ulnar_(mcp)) / 2;
    top_y_ = 0;
    for (const Finger& f : fingers) top_y_ = std::max(top_y_, f.y + kPalmPastMcp);
    // The thenar eminence lies on the palm side of the thumb metacarpal,
    // the hypothenar along the little finger's side of the palm.
    const P3 depth = Normalized(P3{0, 0, 1} - thumb_axis * thumb_axis.z);
    thenar_ = {thumb + thumb_axis * 15 + P3{0, 0, 2},
               thumb_axis,
               Cross(thumb_axis, depth),
               depth,
               {20, 12, 9}};
    const double y = 0.45 * fingers.front().y;
    hypothenar_ = {P3{ulnar_(y) + 6, y, 8}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {22, 7.5, 8}};
  }

  double operator()(P3 p) const {
    return SmoothMin(SmoothMin(Slab(p), Ellipsoid(thenar_, p), 10), Ellipsoid(hypothenar_, p), 8);
  }

  // A point well inside, from which every ray leaves the palm once.
  P3 Centre() const { return {x_mid_, (kPalmBase + top_y_) / 2, 1}; }

 private:
  struct Blob {
    P3 centre, along, across, depth;
    P3 semi_axes;  // Along, across, depth.
  };

  static double McpY(const std::vector<Finger>& fingers) {
    double y = 0;
    for (const Finger& f : fingers) y = std::max(y, f.y);
    return y;
  }
  // The distal edge: the arc of the MCP joints, a little past them.
  static Curve Top(const std::vector<Finger>& fingers) {
    std::vector<std::pair<double, double>> points;
    for (const Finger& f : fingers) points.push_back({f.x, f.y + kPalmPastMcp});
    return Curve(points);
  }
  // x of one side of the palm against y: the wrist's width at the base,
  // widening (from `widen` of the way to the finger) to the outer finger's
  // side plus `margin`; `sign` is -1 for the ulnar side.
  static Curve Side(const Finger& outer, double sign, double margin, double widen) {
    const double wrist = kWristHalfWidth - 0.5;
    const double edge = std::fabs(outer.x) + outer.radius + margin;
    return Curve({{kPalmBase, sign * (wrist - 0.5)},
                  {0, sign * wrist},
                  {widen * outer.y, sign * (edge - 0.5)},
                  {outer.y, sign * edge},
                  {outer.y + 20, sign * edge}});
  }
  static Curve Thickness(double mcp, double wrist, double mid, double at_mcp) {
    return Curve(
        {{kPalmBase, wrist}, {0, wrist}, {0.5 * mcp, mid}, {mcp, at_mcp}, {mcp + 20, at_mcp}});
  }

  static double SmoothMin(double a, double b, double k) {
    const double h = std::max(k - std::fabs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k / 4;
  }

  static double Ellipsoid(const Blob& e, P3 p) {
    const P3 d = p - e.centre;
    const P3 q{Dot(d, e.along) / e.semi_axes.x, Dot(d, e.across) / e.semi_axes.y,
               Dot(d, e.depth) / e.semi_axes.z};
    return (Length(q) - 1) * std::min({e.semi_axes.x, e.semi_axes.y, e.semi_axes.z});
  }

  double Slab(P3 p) const {
    // The outline in the x-y plane, as a rounded box with curved sides.
    const double dx = std::max(ulnar_(p.y) - p.x, p.x - radial_(p.y));
    const double dy = std::max(p.y - top_(p.x), kPalmBase - p.y);
    const double qx = dx + kPalmCorner, qy = dy + kPalmCorner;
    const double outline = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) +
                           std::min(std::max(qx, qy), 0.0) - kPalmCorner;
    // The back is domed across the hand.
    const double across = (p.x - x_mid_) / half_breadth_;
    const double h =
        p.z > 0 ? front_(p.y) : back_(p.y) * (1 - 0.12 * std::min(across * across, 1.0));
    const double rim = kRimRoundness * h;
    return h * (std::hypot(std::max(outline + rim, 0.0) / rim, p.z / h) - 1);
  }

  Curve top_, ulnar_, radial_, back_, front_;
  double x_mid_ = 0, half_breadth_ = 1, top_y_ = 0;
  Blob thenar_, hypothenar_;
};

// Where the ray from `from` along `direction` leaves the shape for the last
// time.
template <typename Shape>
P3 CastRay(const Shape& shape, P3 from, P3 direction) {
  constexpr double kFar = 150, kStep = 1.5;
  double outside = kFar, inside = kFar;
  while (inside > 0 && shape(from + direction * inside) >= 0) {
    outside = inside;
    inside -= kStep;
  }
  inside = std::max(inside, 0.0);
  for (int i = 0; i < 40; ++i) {
    const double mid = (inside + outside) / 2;
    (shape(from + direction * mid) < 0 ? inside : outside) = mid;
  }
  return from + direction * ((inside + outside) / 2);
}

// The palm's surface as rings around z, from the palm side's pole to the
// back's. Along each meridian the rings are spread evenly in arc length
// plus turning (mm + kTurnWeight mm per radian), so the rim gets more of
// them than the flat faces.
SurfaceMesh BuildPalm(const PalmShape& shape) {
  constexpr int kFine = 240;
  constexpr double kTurnWeight = 10;
  const P3 centre = shape.Centre();
  auto direction = [](double azimuth, double polar) {
    return P3{std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
              std::cos(polar)};
  };
  std::vector<std::vector<P3>> rings(kPalmRings - 1);
  for (int j = 0; j < kPalmAround; ++j) {
    const double azimuth = 2 * kPi * j / kPalmAround;
    std::vector<P3> fine;
    for (int i = 0; i <= kFine; ++i) {
      fine.push_back(CastRay(shape, centre, direction(azimuth, kPi * i / kFine)));
    }
    std::vector<double> cost(kFine + 1, 0);
    for (int i = 1; i <= kFine; ++i) {
      double turn = 0;
      if (i >= 2) {
        const P3 a = Normalized(fine[i - 1] - fine[i - 2]);
        const P3 b = Normalized(fine[i] - fine[i - 1]);
        turn = std::acos(std::clamp(Dot(a, b), -1.0, 1.0));
      }
      cost[i] = cost[i - 1] + Length(fine[i] - fine[i - 1]) + kTurnWeight * turn;
    }
    int i = 0;
    for (int k = 1; k < kPalmRings; ++k) {
      const double target = cost[kFine] * k / kPalmRings;
      while (cost[i + 1] < target) ++i;
      const double step = cost[i + 1] - cost[i];
      const double f = step > 0 ? (target - cost[i]) / step : 0;
      const double polar = kPi * (i + f) / kFine;
      rings[k - 1].push_back(CastRay(shape, centre, direction(azimuth, polar)));
    }
  }
  return SurfaceMesh::FromRings(CastRay(shape, centre, {0, 0, 1}), rings,
                                CastRay(shape, centre, {0, 0, -1}));
}

// [SECTION] The program

double Mm(float metres) { return double(metres) * 1000; }

int Run(const std::string& model_path, const std::string& out_dir) {
  const dactyl::Result<dactyl::HandModel> loaded = dactyl::LoadHandModel(model_path);
  for (const dactyl::Problem& p : loaded.problems) {
    std::fprintf(stderr, "%s\n", p.ToString().c_str());
  }
  if (!loaded.ok()) return 1;
  const dactyl::HandModel& model = *loaded.value;
  const std::vector<dactyl::HandNode>& nodes = model.nodes();
  const int palm = model.FindNode("palm");
  const int thumb = model.FindNode("thumb_1");
  if (palm < 0 || thumb < 0) {
    std::fprintf(stderr, "%s: the model needs a 'palm' and a 'thumb_1' node\n", model_path.c_str());
    return 1;
  }
  // The node whose parent is `i` (the next segment of a digit), or -1.
  auto child_of = [&](int i) {
    for (int c = 0; c < model.node_count(); ++c) {
      if (nodes[c].parent == i) return c;
    }
    return -1;
  };

  std::vector<PalmShape::Finger> fingers;
  for (int i = 0; i < model.node_count(); ++i) {
    if (nodes[i].parent == palm && i != thumb) {
      fingers.push_back({Mm(nodes[i].offset.x), Mm(nodes[i].offset.y), Mm(nodes[i].radius)});
    }
  }
  std::sort(fingers.begin(), fingers.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  if (fingers.size() < 2) {
    std::fprintf(stderr, "%s: the palm needs at least two fingers\n", model_path.c_str());
    return 1;
  }
  const dactyl::Vec3 t = nodes[thumb].offset, axis = nodes[thumb].rest.y;
  const PalmShape palm_shape(fingers, P3{Mm(t.x), Mm(t.y), Mm(t.z)},
                             Normalized(P3{axis.x, axis.y, axis.z}));

  int total = 0, failures = 0;
  for (int i = 0; i < model.node_count(); ++i) {
    const dactyl::HandNode& node = nodes[i];
    if (node.mesh.empty()) continue;
    SurfaceMesh mesh;
    if (i == palm) {
      mesh = BuildPalm(palm_shape);
    } else if (node.parent < 0) {
      mesh = BuildForearm(Mm(node.length));
    } else {
      const int child = child_of(i);
      mesh = BuildDigitSegment(Mm(node.radius), child < 0 ? 0 : Mm(nodes[child].radius),
                               Mm(node.length));
    }
    const bool folded = i == palm && !mesh.FacesAwayFrom(palm_shape.Centre());
    if (!mesh.IsClosedAndOriented() || folded) {
      std::fprintf(stderr, "%s: internal error: the mesh is %s\n", node.name.c_str(),
                   folded ? "folded" : "not closed");
      ++failures;
      continue;
    }
    const std::string header = "# Dactyl hand mesh '" + node.name +
                               "': " + std::to_string(mesh.triangle_count()) +
                               " triangles, millimetres, in the node's frame.\n"
                               "# Written by dactyl-hand-mesh-generator from the hand model; see "
                               "docs/hand-meshes.md.\n";
    const std::string path = dactyl::JoinPath(out_dir, node.mesh);
    bool written = false;
    const dactyl::Problems problems =
        dactyl::WriteFileIfChanged(path, mesh.ToObj(header), &written);
    for (const dactyl::Problem& p : problems) {
      std::fprintf(stderr, "%s\n", p.ToString().c_str());
    }
    failures += problems.HasErrors();
    P3 lo, hi;
    mesh.Bounds(&lo, &hi);
    std::printf(
        "%-12s %6d triangles  x %7.1f..%6.1f  y %7.1f..%6.1f  "
        "z %6.1f..%5.1f mm%s\n",
        node.mesh.c_str(), mesh.triangle_count(), lo.x, hi.x, lo.y, hi.y, lo.z, hi.z,
        written ? "" : "  (unchanged)");
    total += mesh.triangle_count();
  }
  std::printf("%-12s %6d triangles\n", "total", total);
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: %s HAND_JSON OUT_DIR\n"
                 "Writes the OBJ mesh of every node of the hand model into "
                 "OUT_DIR.\n",
                 argv[0]);
    return 2;
  }
  return Run(argv[1], argv[2]);
}

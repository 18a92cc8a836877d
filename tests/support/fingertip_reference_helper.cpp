// SPDX-License-Identifier: MIT
// dactyl_fingertips DIR TEXT FPS [--left]: where our FK puts the thumb,
// index and pinky tips (the distal segment's frame applied to (0, length,
// 0)) at three frames of `dactyl export DIR TEXT --out FILE.bvh --fps FPS`,
// for tests/blender/check_bvh.py. TEXT is spelled as the export spells it;
// frame k is at k / FPS (0-based, as the file counts them), the tips in
// metres of model space, x negated for the left hand. Prints one JSON
// object on stdout:
//   {"frames": 86, "samples": [{"frame": 26, "time": 0.433,
//    "tips": {"r_thumb3": [x, y, z], "r_index3": [...], "r_pinky3": [...]}}, ...]}
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dactyl/export/bvh_export.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "spelled_reference.h"

using namespace dactyl;  // NOLINT: a test program.

int main(int argc, char** argv) {
  const std::optional<testing::SpelledReference> spelled =
      testing::LoadSpelledReference(argc, argv, "usage: dactyl_fingertips DIR TEXT FPS [--left]\n");
  if (!spelled) return argc < 4 ? 2 : 1;
  const bool left = spelled->left;
  const float fps = spelled->fps;
  const HandModel* hand = &spelled->model;
  const Timeline& timeline = spelled->timeline;
  const int frames = BvhFrameCount(timeline.Duration(), fps);
  if (frames < 10) return 1;
  const int n = hand->node_count();
  std::vector<Transform> now(n);
  std::printf("{\"frames\": %d, \"samples\": [", frames);
  for (int k = 0; k < 3; ++k) {
    // Three frames well inside the spelling.
    const int frame = static_cast<int>(std::lround((frames - 1) * (0.3 + 0.25 * k)));
    const double time = frame / static_cast<double>(fps);
    Phase pose;
    SampleTimeline(timeline, static_cast<float>(time), &pose);
    ComputeForwardKinematics(*hand, pose, now.data(), n);
    std::printf("%s{\"frame\": %d, \"time\": %.9g, \"tips\": {", k == 0 ? "" : ", ", frame, time);
    const char* const digits[] = {"thumb_3", "index_3", "pinky_3"};
    for (int d = 0; d < 3; ++d) {
      const int node = hand->FindNode(digits[d]);
      if (node < 0) return 1;
      Vec3 tip = now[node].Apply({0, hand->nodes()[node].length, 0});
      if (left) tip.x = -tip.x;
      std::printf("%s\"%s\": [%.9g, %.9g, %.9g]", d == 0 ? "" : ", ",
                  BvhJointName(digits[d], left).c_str(), tip.x, tip.y, tip.z);
    }
    std::printf("}}");
  }
  std::printf("]}\n");
  return 0;
}

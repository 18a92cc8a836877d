// SPDX-License-Identifier: MIT
// A spelled text as Biovision motion capture (BVH): the hand's joints as a
// HIERARCHY and one MOTION frame per sample of the same timeline the player
// plays, for animators who retarget it onto their own characters.
//
// The joints are the hand model's nodes, named after H-Anim LOA-2 where a
// name exists (BvhJointName: `r_wrist` for the palm's joint, `r_thumb1` ..
// `r_pinky3` for the digits' segments, `l_` for a left hand) and `r_elbow`
// for the forearm's base, the root. Every joint's rest frame is parallel to
// model space (a BVH hierarchy has offsets but no rest rotations), its
// OFFSET the joint's rest position (all DOFs zero) relative to its parent's,
// and an End Site at the tip of every childless segment. The root has six
// channels "Xposition Yposition Zposition Zrotation Yrotation Xrotation",
// every other joint three "Zrotation Yrotation Xrotation" (a joint whose
// model node translates also gets the three positions first, holding its
// offset at that frame). Rotations are in degrees, each joint's turn from
// its rest frame relative to its parent's: R = Rz(z) * Ry(y) * Rx(x).
// Lengths are centimetres; axes are model space (+y up, +z the palm's
// normal at rest). Composing a frame down the hierarchy gives our forward
// kinematics. docs/export.md describes the file for its readers.
#ifndef DACTYL_EXPORT_BVH_EXPORT_H_
#define DACTYL_EXPORT_BVH_EXPORT_H_

#include <string>

#include "dactyl/model/hand_model.h"
#include "dactyl/motion/timeline.h"
#include "dactyl/problem.h"
#include "dactyl/progress.h"

namespace dactyl {

struct BvhOptions {
  float fps = 60;     // Frames a second, > 0 (the CLI allows 1..240).
  bool left = false;  // Mirror into a left hand (x -> -x) with `l_` names.
};

// The BVH text and what it holds.
struct BvhMotion {
  std::string text;       // The whole file; empty when stopped early.
  int joints = 0;         // ROOT and JOINT entries (End Sites not counted).
  int frames = 0;         // MOTION frames.
  float frame_time = 0;   // Seconds between frames: 1 / fps.
  bool complete = false;  // False when the progress hook stopped it.
};

// The number of frames for `duration` seconds at `fps`: frame k samples
// the timeline at k / fps, and the last frame is the first at or past the
// end (which shows the end pose), so ceil(duration * fps) + 1 frames (a
// hair's rounding, 1e-4 of a frame, is not a frame). 1 for no duration.
int BvhFrameCount(float duration, float fps);

// The BVH name of hand-model node `node`: "forearm" -> "r_elbow", "palm" ->
// "r_wrist", "index_2" -> "r_index2" (likewise thumb, middle, ring and
// pinky), any other name prefixed with "r_" and every character that is not
// a letter, digit or '_' made '_'; "l_" for the left hand.
std::string BvhJointName(const std::string& node, bool left);

// The BVH file of `timeline` for `model`. `progress` hears the frames done
// of BvhFrameCount (every 64 frames and the last); when it returns false
// the result is empty and incomplete. Deterministic: the same input gives
// the same bytes.
BvhMotion BuildBvh(const HandModel& model, const Timeline& timeline, const BvhOptions& options = {},
                   const ProgressHook& progress = {});

// Writes `text` to `path`, which must end in .bvh, atomically (the old
// file or the whole new one, never a part). Problems name the path.
Problems WriteBvh(const std::string& path, const std::string& text);

}  // namespace dactyl

#endif  // DACTYL_EXPORT_BVH_EXPORT_H_

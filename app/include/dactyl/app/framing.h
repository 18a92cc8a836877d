// SPDX-License-Identifier: MIT
// The hand's extent and how a view is framed on it: one definition for the
// CLI's contact sheet and the editor's "Frame the letter" (they used to
// disagree: the editor boxed the collision capsules, the CLI the joints).
#ifndef DACTYL_APP_FRAMING_H_
#define DACTYL_APP_FRAMING_H_

#include "dactyl/gl/camera.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/model/transform.h"

namespace dactyl::app {

// The box around every segment's joint and tip in `pose`, the forearm's
// (the root's) left out: it runs out of any view. `empty` for a model of
// the root alone.
struct HandExtent {
  Vec3 lo, hi;
  bool empty = true;
  Vec3 Centre() const { return {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2}; }
};
HandExtent MeasureHand(const HandModel& model, const Phase& pose);

// Points `camera` at the middle of the hand in `pose`, as drawn (mirrored
// across x = 0 for a left hand), keeping its angle and distance. Leaves it
// alone when the extent is empty.
void FrameHand(const HandModel& model, const Phase& pose, bool left, gl::Camera* camera);

}  // namespace dactyl::app

#endif  // DACTYL_APP_FRAMING_H_

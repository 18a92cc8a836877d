// SPDX-License-Identifier: MIT
// The viewport's orientation indicator: which way the hand's up, its thumb
// side and the viewer (the reader, in front of the palm) lie as the camera
// sees them, drawn as three labelled axes in a corner of the view.
#ifndef DACTYL_APP_ORIENTATION_GIZMO_H_
#define DACTYL_APP_ORIENTATION_GIZMO_H_

#include <array>

#include "dactyl/gl/camera.h"

struct ImDrawList;

namespace dactyl::app {

struct GizmoAxis {
  const char* label;  // "up", "thumb", "viewer".
  float x, y;         // On screen (y down), as long as 1 when in the view plane.
  float depth;        // Toward the camera: > 0 points out of the screen.
};

// The three axes as `camera` sees them; `mirrored` (a left hand) puts the
// thumb on the other side.
std::array<GizmoAxis, 3> OrientationAxes(const gl::Camera& camera, bool mirrored);

// Draws the indicator `size` pixels across with its top-left corner at
// (x, y): the farther axes first, so the nearer ones cross over them.
void DrawOrientationGizmo(ImDrawList* draw, const gl::Camera& camera, bool mirrored, float x,
                          float y, float size);

}  // namespace dactyl::app

#endif  // DACTYL_APP_ORIENTATION_GIZMO_H_

// SPDX-License-Identifier: MIT
// An orbit camera around the hand, with the preset views used to judge a
// letter's legibility: the viewer's view (facing the palm, how
// fingerspelling is read), the signer's own view, the side and the top.
// Pure math: no GL calls.
#ifndef DACTYL_GL_CAMERA_H_
#define DACTYL_GL_CAMERA_H_

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string_view>

namespace dactyl::gl {

enum class View { kViewer, kSigner, kSide, kTop };

// "viewer", "signer", "side" or "top".
std::string_view ViewName(View view);
std::optional<View> ParseView(std::string_view name);

class Camera {
 public:
  Camera() { SetView(View::kViewer); }

  // Jumps to a preset: yaw/pitch and the default framing of the hand.
  void SetView(View view);
  // Drag by (dx, dy) pixels in a viewport `height` pixels high.
  void Orbit(float dx_pixels, float dy_pixels, float height);
  // Moves the target in the view plane by a drag of (dx, dy) pixels.
  void Pan(float dx_pixels, float dy_pixels, float height);
  // Wheel steps: positive zooms in.
  void Zoom(float steps);

  glm::mat4 ViewMatrix() const;
  glm::mat4 ProjectionMatrix(float aspect) const;
  glm::vec3 Eye() const;

  // Angles in degrees; yaw 0 looks from +z (the viewer), 90 from +x (the
  // thumb side), pitch 90 from above.
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }
  float distance() const { return distance_; }
  glm::vec3 target() const { return target_; }
  void set_yaw(float degrees) { yaw_ = degrees; }
  void set_pitch(float degrees);
  void set_distance(float metres);
  void set_target(glm::vec3 target) { target_ = target; }

  // The hand's default framing: the middle of the rest hand (model space).
  static constexpr float kTargetY = 0.335f;
  static constexpr float kDefaultDistance = 0.62f;
  static constexpr float kFovYDegrees = 30.f;

 private:
  float yaw_ = 0;
  float pitch_ = 0;
  float distance_ = kDefaultDistance;
  glm::vec3 target_{0, kTargetY, 0};
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_CAMERA_H_

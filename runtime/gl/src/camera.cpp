// SPDX-License-Identifier: MIT
#include "dactyl/gl/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace dactyl::gl {
namespace {

constexpr float kMinDistance = 0.15f;
constexpr float kMaxDistance = 3.f;
constexpr float kMaxPitch = 89.f;

}  // namespace

std::string_view ViewName(View view) {
  switch (view) {
    case View::kViewer:
      return "viewer";
    case View::kSigner:
      return "signer";
    case View::kSide:
      return "side";
    case View::kTop:
      return "top";
  }
  return "";
}

std::optional<View> ParseView(std::string_view name) {
  for (View v : {View::kViewer, View::kSigner, View::kSide, View::kTop}) {
    if (ViewName(v) == name) return v;
  }
  return std::nullopt;
}

void Camera::SetView(View view) {
  target_ = {0, kTargetY, 0};
  distance_ = kDefaultDistance;
  switch (view) {
    case View::kViewer:
      yaw_ = 0;
      pitch_ = 0;
      break;
    // Over the signer's shoulder: from behind the hand, a little above.
    case View::kSigner:
      yaw_ = 180;
      pitch_ = 20;
      break;
    // From the thumb side (the signer's left for a right hand).
    case View::kSide:
      yaw_ = 90;
      pitch_ = 0;
      break;
    case View::kTop:
      yaw_ = 0;
      pitch_ = kMaxPitch;
      break;
  }
}

void Camera::Orbit(float dx, float dy, float height) {
  const float degrees_per_pixel = 180.f / std::max(height, 1.f);
  yaw_ -= dx * degrees_per_pixel;
  set_pitch(pitch_ + dy * degrees_per_pixel);
  yaw_ = std::fmod(yaw_, 360.f);
}

void Camera::Pan(float dx, float dy, float height) {
  const float view_height = 2 * distance_ * std::tan(glm::radians(kFovYDegrees) / 2);
  const float metres_per_pixel = view_height / std::max(height, 1.f);
  const glm::mat4 view = ViewMatrix();
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
  const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
  target_ += (-dx * right + dy * up) * metres_per_pixel;
}

void Camera::Zoom(float steps) { set_distance(distance_ * std::pow(0.9f, steps)); }

void Camera::set_pitch(float degrees) { pitch_ = std::clamp(degrees, -kMaxPitch, kMaxPitch); }

void Camera::set_distance(float metres) {
  distance_ = std::clamp(metres, kMinDistance, kMaxDistance);
}

glm::vec3 Camera::Eye() const {
  const float yaw = glm::radians(yaw_);
  const float pitch = glm::radians(pitch_);
  const glm::vec3 direction(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                            std::cos(yaw) * std::cos(pitch));
  return target_ + direction * distance_;
}

glm::mat4 Camera::ViewMatrix() const { return glm::lookAt(Eye(), target_, glm::vec3(0, 1, 0)); }

glm::mat4 Camera::ProjectionMatrix(float aspect) const {
  return glm::perspective(glm::radians(kFovYDegrees), aspect, 0.02f, 10.f);
}

}  // namespace dactyl::gl

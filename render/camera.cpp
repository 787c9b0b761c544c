#include "render/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace kosei {

namespace {

constexpr float kMaxPitch = 1.5f;
constexpr float kMinDistance = 0.05f;
constexpr float kMaxDistance = 500.0f;

// Unit vector from the target towards the eye.
glm::vec3 camera_back(const OrbitCamera& c) {
  return {std::cos(c.pitch) * std::sin(c.yaw), std::sin(c.pitch),
          std::cos(c.pitch) * std::cos(c.yaw)};
}

}  // namespace

glm::vec3 camera_eye(const OrbitCamera& c) {
  return c.target + camera_back(c) * c.distance;
}

CameraView camera_view(const OrbitCamera& c, int width, int height) {
  CameraView v;
  v.viewport = {static_cast<float>(std::max(width, 1)), static_cast<float>(std::max(height, 1))};
  v.eye = camera_eye(c);
  v.view = glm::lookAt(v.eye, c.target, glm::vec3(0.0f, 1.0f, 0.0f));
  const float near_plane = std::max(0.01f, c.distance * 0.02f);
  const float far_plane = std::max(200.0f, c.distance * 40.0f);
  const glm::mat4 shift =
      glm::translate(glm::mat4(1.0f), glm::vec3(c.screen_offset.x, c.screen_offset.y, 0.0f));
  v.projection =
      shift * glm::perspective(c.fov_y, v.viewport.x / v.viewport.y, near_plane, far_plane);
  return v;
}

void camera_orbit(OrbitCamera& c, float dx, float dy) {
  constexpr float kRadiansPerPixel = 0.006f;
  c.yaw -= dx * kRadiansPerPixel;
  c.pitch = std::clamp(c.pitch + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void camera_pan(OrbitCamera& c, float dx, float dy, float viewport_height) {
  const glm::vec3 back = camera_back(c);
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), back));
  const glm::vec3 up = glm::cross(back, right);
  // World units per pixel at the target's depth.
  const float scale =
      2.0f * c.distance * std::tan(c.fov_y * 0.5f) / std::max(viewport_height, 1.0f);
  c.target += (-dx * right + dy * up) * scale;
}

void camera_zoom(OrbitCamera& c, float steps) {
  c.distance = std::clamp(c.distance * std::pow(0.88f, steps), kMinDistance, kMaxDistance);
}

void camera_frame_box(OrbitCamera& c, const glm::vec3& lo, const glm::vec3& hi, float aspect,
                      const ScreenRegion& region) {
  c.target = (lo + hi) * 0.5f;
  c.screen_offset = (region.lo + region.hi) * 0.5f;
  const glm::vec2 half = glm::max((region.hi - region.lo) * 0.5f, glm::vec2(0.05f));
  const glm::vec3 back = camera_back(c);
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), back));
  const glm::vec3 up = glm::cross(back, right);
  const float tan_y = std::tan(c.fov_y * 0.5f) * half.y;
  const float tan_x = std::tan(c.fov_y * 0.5f) * std::max(aspect, 0.1f) * half.x;
  // Each corner must lie inside the frustum: |x| <= tan_x * depth, |y| <= tan_y * depth, where
  // depth = distance - dot(corner, back). Take the largest distance any corner needs.
  float needed = kMinDistance;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    const glm::vec3 d = corner - c.target;
    const float along = glm::dot(d, back);
    needed = std::max({needed, along + std::abs(glm::dot(d, right)) / tan_x,
                       along + std::abs(glm::dot(d, up)) / tan_y});
  }
  c.distance = std::clamp(needed * 1.05f, kMinDistance, kMaxDistance);
}

bool project_to_screen(const CameraView& v, const glm::vec3& p, glm::vec2& out) {
  const glm::vec4 clip = v.projection * v.view * glm::vec4(p, 1.0f);
  if (clip.w <= 1e-6f) return false;
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  out = {(ndc.x * 0.5f + 0.5f) * v.viewport.x, (0.5f - ndc.y * 0.5f) * v.viewport.y};
  return true;
}

}  // namespace kosei

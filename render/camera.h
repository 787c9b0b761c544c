// An orbit camera (turntable around a target point, Y up) with perspective projection, and the
// mouse gestures of a 3D viewer: orbit, pan, zoom, and framing a bounding box.
#pragma once

#include <glm/glm.hpp>

namespace kosei {

struct OrbitCamera {
  glm::vec3 target{0.0f, 1.0f, 0.0f};  // point looked at and orbited around (world units)
  float yaw = 0.0f;                    // radians about +Y; 0 looks from +Z towards -Z
  float pitch = 0.25f;                 // radians above the horizon, clamped to (-1.5, 1.5)
  float distance = 6.0f;               // from the eye to the target (> 0)
  float fov_y = 0.6f;                  // vertical field of view, radians
  // Where the target appears on screen, in normalised device coordinates ((0, 0) = the centre):
  // a lens shift that keeps the scene in the part of the window not covered by panels.
  glm::vec2 screen_offset{0.0f};
};

// A sub-rectangle of the viewport in normalised device coordinates, [-1, 1] on both axes.
struct ScreenRegion {
  glm::vec2 lo{-1.0f};
  glm::vec2 hi{1.0f};
};

// Matrices and eye position for one viewport.
struct CameraView {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f};
  glm::vec2 viewport{1.0f};  // size in pixels
};

// The eye position of `camera` in world coordinates.
glm::vec3 camera_eye(const OrbitCamera& camera);

// View and projection for a viewport of `width` x `height` pixels (both > 0). Near and far
// planes follow the distance so that depth precision stays good at every zoom.
CameraView camera_view(const OrbitCamera& camera, int width, int height);

// Turntable rotation by a mouse drag of (dx, dy) pixels (right/down positive).
void camera_orbit(OrbitCamera& camera, float dx, float dy);
// Moves the target in the view plane so that the point under the cursor follows a drag of
// (dx, dy) pixels in a viewport `viewport_height` pixels high.
void camera_pan(OrbitCamera& camera, float dx, float dy, float viewport_height);
// Dolly towards (steps > 0) or away from the target; one step is about 12% of the distance.
void camera_zoom(OrbitCamera& camera, float steps);

// Places the target at the centre of the box [lo, hi] and sets the distance and screen offset so
// that the whole box fits inside `region` of a viewport of aspect `aspect` (width / height) at
// the camera's current yaw and pitch.
void camera_frame_box(OrbitCamera& camera, const glm::vec3& lo, const glm::vec3& hi, float aspect,
                      const ScreenRegion& region = {});

// Screen position in pixels (origin top-left) of world point `p`; returns false when the point is
// behind the eye.
bool project_to_screen(const CameraView& view, const glm::vec3& p, glm::vec2& out);

}  // namespace kosei

#include "render/skeleton_renderer.h"

#include <algorithm>
#include <cmath>

namespace kosei {

namespace {

glm::vec3 to_glm(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

constexpr float kMinBoneLength = 1e-4f;       // display units; shorter bones are not drawn
constexpr float kFullThicknessLength = 6.0f;  // bones this many thicknesses long get it all

// Bone radius: sub-linear in length, so spine segments stay sturdy while fingers get slim.
float bone_radius(float length, float thickness) {
  const float relative = length / (kFullThicknessLength * thickness);
  return thickness * std::clamp(std::pow(relative, 0.75f), 0.15f, 1.0f);
}

// The head as a sphere: around the head's bone to its End Site, or resting on the joint.
glm::vec4 head_sphere(const glm::vec3& joint, const glm::vec3* tip, const glm::vec3& up,
                      float thickness) {
  if (tip != nullptr) {
    const float r =
        std::clamp(0.45f * glm::length(*tip - joint), 1.5f * thickness, 2.1f * thickness);
    return {(joint + *tip) * 0.5f, r};
  }
  const float r = 1.9f * thickness;
  return {joint + up * r, r};
}

// True for the bone root -> child when it only places the child (animated translation).
bool is_placement_bone(const Skeleton& skeleton, int child) {
  return skeleton.parents[child] == 0 && skeleton.has_position_channels(child);
}

// Any unit vector perpendicular to unit `d`.
glm::vec3 perpendicular(const glm::vec3& d) {
  const glm::vec3 helper = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  return glm::normalize(glm::cross(helper, d));
}

MeshInstance bone_instance(const BoneSegment& bone, const glm::vec4& colour) {
  const glm::vec3 axis = bone.to - bone.from;
  const glm::vec3 d = glm::normalize(axis);
  const glm::vec3 x = perpendicular(d);
  const glm::vec3 z = glm::cross(x, d);
  return {x * bone.radius, axis, z * bone.radius, bone.from, colour};
}

MeshInstance sphere_instance(const glm::vec4& joint, const glm::vec4& colour) {
  const float r = joint.w;
  return {{r, 0, 0}, {0, r, 0}, {0, 0, r}, glm::vec3(joint), colour};
}

// A flat unit quad in the XZ plane ([-1, 1]^2), facing +Y, for the contact shadows.
MeshData make_disc_quad() {
  MeshData quad;
  const glm::vec3 up(0, 1, 0);
  quad.vertices = {{{-1, 0, -1}, up}, {{1, 0, -1}, up}, {{1, 0, 1}, up}, {{-1, 0, 1}, up}};
  quad.indices = {0, 2, 1, 0, 3, 2};
  return quad;
}

// The floor shadow of a segment: an ellipse around its ground projection, fading with height.
// The shadow's alpha lives in the instance colour's alpha.
void append_shadow(std::vector<MeshInstance>& out, glm::vec3 a, glm::vec3 b, float radius,
                   float strength) {
  const float height = std::max(0.0f, std::min(a.y, b.y));
  const float fade = 1.0f - std::clamp(height / 1.2f, 0.0f, 1.0f);
  if (fade <= 0.0f) return;
  a.y = b.y = 0.0f;
  glm::vec3 along = b - a;
  const float length = glm::length(along);
  const float spread = radius * (2.5f + 4.0f * height);
  const glm::vec3 dir = length > 1e-5f ? along / length : glm::vec3(1, 0, 0);
  const glm::vec3 side(-dir.z, 0.0f, dir.x);
  const glm::vec3 origin = (a + b) * 0.5f + glm::vec3(0, 0.002f, 0);
  out.push_back({dir * (0.5f * length + spread),
                 {0, 1, 0},
                 side * spread,
                 origin,
                 {0, 0, 0, strength * fade * fade}});
}

// A wide, faint ellipse under the whole body: the ambient occlusion of an actor standing on the
// floor, which grounds it even when its limbs are in the air.
void append_body_shadow(std::vector<MeshInstance>& out, const SkeletonPose& pose, float strength) {
  if (pose.joints.empty()) return;
  glm::vec3 centre(0.0f);
  float lowest = 1e30f;
  for (const glm::vec4& j : pose.joints) {
    centre += glm::vec3(j);
    lowest = std::min(lowest, j.y);
  }
  centre /= static_cast<float>(pose.joints.size());
  glm::vec2 extent(0.0f);
  for (const glm::vec4& j : pose.joints)
    extent = glm::max(extent, glm::abs(glm::vec2(j.x - centre.x, j.z - centre.z)));
  extent = glm::clamp(extent * 1.3f, glm::vec2(0.18f), glm::vec2(0.8f));
  const float fade = 1.0f - std::clamp(std::max(lowest, 0.0f) / 0.8f, 0.0f, 1.0f);
  out.push_back({{extent.x, 0, 0},
                 {0, 1, 0},
                 {0, 0, extent.y},
                 {centre.x, 0.002f, centre.z},
                 {0, 0, 0, 0.55f * strength * fade}});
}

constexpr float kJointTint = 0.12f;             // joints a touch lighter than the bones
constexpr float kGhostRimBoost = 2.5f;          // a ghost's rim light, relative to the lighting's
constexpr float kGhostSilhouetteAlpha = 0.75f;  // how far a ghost's silhouette goes to opaque
constexpr float kGhostLighten = 0.3f;           // a ghost's colour, mixed this far towards white

bool is_opaque(const SkeletonPose& pose) {
  return pose.opacity >= 1.0f;
}

bool is_ghost(const SkeletonPose& pose) {
  return pose.opacity > 0.0f && pose.opacity < 1.0f;
}

// The contact shadow strength of `pose`: proportional to its opacity.
float shadow_strength_of(const SkeletonPose& pose, float strength) {
  return is_opaque(pose) ? strength : strength * std::max(pose.opacity, 0.0f);
}

// Appends the bone and joint instances of `pose` in `colour` (sRGB + alpha).
void append_instances(const SkeletonPose& pose, const glm::vec4& colour,
                      std::vector<MeshInstance>& bones, std::vector<MeshInstance>& spheres) {
  for (const BoneSegment& bone : pose.bones) bones.push_back(bone_instance(bone, colour));
  for (const glm::vec4& joint : pose.joints) spheres.push_back(sphere_instance(joint, colour));
}

// The squared distance from `eye` to the mean of the pose's joints (0 without joints).
float distance2_from(const glm::vec3& eye, const SkeletonPose& pose) {
  if (pose.joints.empty()) return 0.0f;
  glm::vec3 centre(0.0f);
  for (const glm::vec4& j : pose.joints) centre += glm::vec3(j);
  const glm::vec3 d = centre / static_cast<float>(pose.joints.size()) - eye;
  return glm::dot(d, d);
}

}  // namespace

namespace {

// Joint positions and End Site tips (the joint itself where there is none) in display space.
struct PlacedSkeleton {
  std::vector<glm::vec3> joints;
  std::vector<glm::vec3> tips;
};

PlacedSkeleton place_skeleton(const Skeleton& skeleton, std::span<const Transform> world,
                              const glm::mat4& placement) {
  const auto place = [&](const Vec3& p) {
    return glm::vec3(placement * glm::vec4(to_glm(p), 1.0f));
  };
  PlacedSkeleton out;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    out.joints.push_back(place(world[j].translation));
    const auto& site = skeleton.end_sites[j];
    out.tips.push_back(site ? place(world[j].translation + world[j].rotation * *site)
                            : out.joints.back());
  }
  return out;
}

// Bones between parents and children, and from joints to their End Sites (except the head's);
// `joint_radius` receives the sphere radius each joint needs to round off its bones.
void add_bones(const Skeleton& skeleton, const PlacedSkeleton& placed, const SkeletonStyle& style,
               SkeletonPose& pose, std::vector<float>& joint_radius) {
  const auto add = [&](int from_joint, int to_joint, const glm::vec3& from, const glm::vec3& to) {
    const float length = glm::length(to - from);
    if (length < kMinBoneLength) return;
    const float r = bone_radius(length, style.thickness);
    pose.bones.push_back({from, to, r});
    joint_radius[from_joint] = std::max(joint_radius[from_joint], 0.6f * r);
    if (to_joint >= 0) joint_radius[to_joint] = std::max(joint_radius[to_joint], 0.35f * r);
  };
  for (int j = 1; j < skeleton.joint_count(); ++j) {
    const int p = skeleton.parents[j];
    if (p >= 0 && !is_placement_bone(skeleton, j)) add(p, j, placed.joints[p], placed.joints[j]);
  }
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (skeleton.end_sites[j] && j != style.head_joint)
      add(j, -1, placed.joints[j], placed.tips[j]);
  }
}

// The head sphere of `style.head_joint`, oriented by the neck when the head has no End Site.
glm::vec4 head_of(const Skeleton& skeleton, const PlacedSkeleton& placed,
                  const SkeletonStyle& style) {
  const int h = style.head_joint;
  const glm::vec3& joint = placed.joints[h];
  const int parent = skeleton.parents[h];
  const glm::vec3 from_parent = parent >= 0 ? joint - placed.joints[parent] : glm::vec3(0.0f);
  const glm::vec3 up =
      glm::length(from_parent) > 1e-6f ? glm::normalize(from_parent) : glm::vec3(0, 1, 0);
  const bool has_tip = skeleton.end_sites[h].has_value();
  return head_sphere(joint, has_tip ? &placed.tips[h] : nullptr, up, style.thickness);
}

}  // namespace

SkeletonPose make_skeleton_pose(const Skeleton& skeleton, std::span<const Transform> world,
                                const glm::mat4& placement, const SkeletonStyle& style) {
  SkeletonPose pose;
  pose.colour = style.colour;
  pose.opacity = style.opacity;
  const PlacedSkeleton placed = place_skeleton(skeleton, world, placement);
  std::vector<float> joint_radius(placed.joints.size(), 0.0f);
  add_bones(skeleton, placed, style, pose, joint_radius);
  for (size_t j = 0; j < placed.joints.size(); ++j)
    if (joint_radius[j] > 0.0f) pose.joints.emplace_back(placed.joints[j], joint_radius[j]);
  if (style.head_joint >= 0 && style.head_joint < skeleton.joint_count())
    pose.joints.push_back(head_of(skeleton, placed, style));
  return pose;
}

Status SkeletonRenderer::init() {
  auto solid = embedded_program("skeleton.vert.glsl", "skeleton.frag.glsl");
  if (!solid) return solid.error();
  auto shadow = embedded_program("shadow.vert.glsl", "shadow.frag.glsl");
  if (!shadow) return shadow.error();
  solid_ = std::move(solid).value();
  shadow_ = std::move(shadow).value();
  bone_mesh_.upload(make_bone_mesh(20));
  sphere_mesh_.upload(make_sphere_mesh(12, 20));
  disc_mesh_.upload(make_disc_quad());
  if (std::string error = gl::check_error("SkeletonRenderer::init"); !error.empty())
    return Error{"render/skeleton_renderer.cpp", 0, error};
  return Ok{};
}

void SkeletonRenderer::draw_shadows(std::span<const SkeletonPose> poses, const CameraView& view,
                                    float strength) {
  shadows_.clear();
  for (const SkeletonPose& pose : poses) {
    const float pose_strength = shadow_strength_of(pose, strength);
    if (pose_strength <= 0.0f) continue;
    append_body_shadow(shadows_, pose, pose_strength);
    for (const BoneSegment& bone : pose.bones)
      append_shadow(shadows_, bone.from, bone.to, bone.radius, pose_strength);
  }
  if (shadows_.empty()) return;
  // Pass 1: the darkest shadow per pixel goes into destination alpha (MAX, so overlapping
  // ellipses do not pile up). Pass 2 (in the shader's composite mode, one full-screen draw)
  // multiplies the colour by (1 - alpha) and resets alpha to 1.
  shadow_.use();
  shadow_.set("u_view_projection", view.projection * view.view);
  shadow_.set("u_mode", 0);
  glEnable(GL_BLEND);
  glBlendEquationSeparate(GL_FUNC_ADD, GL_MAX);
  glBlendFuncSeparate(GL_ZERO, GL_ONE, GL_ONE, GL_ONE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glDepthMask(GL_FALSE);
  disc_mesh_.draw(shadows_);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_ZERO, GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ZERO);
  glDisable(GL_DEPTH_TEST);
  shadow_.set("u_mode", 1);
  const MeshInstance screen{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0, 1}};
  disc_mesh_.draw(std::span(&screen, 1));
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void SkeletonRenderer::draw_solids() {
  bone_mesh_.draw(bones_);
  solid_.set("u_tint", kJointTint);
  sphere_mesh_.draw(spheres_);
  solid_.set("u_tint", 0.0f);
}

void SkeletonRenderer::draw_ghosts(std::span<const SkeletonPose> poses, const CameraView& view,
                                   const SkeletonLighting& lighting) {
  ghost_order_.clear();
  for (size_t i = 0; i < poses.size(); ++i)
    if (is_ghost(poses[i])) ghost_order_.push_back(i);
  if (ghost_order_.empty()) return;
  std::stable_sort(ghost_order_.begin(), ghost_order_.end(), [&](size_t a, size_t b) {
    return distance2_from(view.eye, poses[a]) > distance2_from(view.eye, poses[b]);
  });
  solid_.set("u_rim_strength", lighting.rim_strength * kGhostRimBoost);
  solid_.set("u_silhouette_alpha", kGhostSilhouetteAlpha);
  glEnable(GL_BLEND);
  // Premultiplied colour over the destination; destination alpha stays 1 (after the shadows).
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  for (size_t i : ghost_order_) {
    bones_.clear();
    spheres_.clear();
    const glm::vec3 lighter = glm::mix(poses[i].colour, glm::vec3(1.0f), kGhostLighten);
    append_instances(poses[i], glm::vec4(lighter, poses[i].opacity), bones_, spheres_);
    // Pre-pass: the ghost's front-most depth. Then only fragments on that surface (LEQUAL on
    // identical geometry) are blended, once per pixel.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_TRUE);
    draw_solids();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    draw_solids();
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  solid_.set("u_rim_strength", lighting.rim_strength);
  solid_.set("u_silhouette_alpha", 0.0f);
}

void SkeletonRenderer::draw(std::span<const SkeletonPose> poses, const CameraView& view,
                            const SkeletonLighting& lighting) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (lighting.shadow_strength > 0.0f) draw_shadows(poses, view, lighting.shadow_strength);

  bones_.clear();
  spheres_.clear();
  for (const SkeletonPose& pose : poses)
    if (is_opaque(pose)) append_instances(pose, glm::vec4(pose.colour, 1.0f), bones_, spheres_);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  solid_.use();
  solid_.set("u_view_projection", view.projection * view.view);
  solid_.set("u_eye", view.eye);
  solid_.set("u_key_direction", glm::normalize(lighting.key_direction));
  solid_.set("u_rim_strength", lighting.rim_strength);
  solid_.set("u_silhouette_alpha", 0.0f);
  draw_solids();
  draw_ghosts(poses, view, lighting);
  glDisable(GL_CULL_FACE);
}

}  // namespace kosei

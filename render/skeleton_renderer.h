// Draws posed skeletons as lit solid bones: a tapered bone between each parent and child joint
// (and from a joint to its End Site), a sphere at every joint, and a soft contact shadow on the
// floor (y = 0). Each skeleton has its own colour and opacity; translucent skeletons are "ghosts"
// (e.g. a blend's basic motion drawn over the blend). Inputs are display-space positions (metres,
// Y up) built from core's forward kinematics.
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "core/model/motion.h"
#include "render/camera.h"
#include "render/mesh.h"
#include "render/shader.h"

namespace kosei {

// One bone to draw: a tapered solid from `from` to `to` with the given largest radius.
struct BoneSegment {
  glm::vec3 from;
  glm::vec3 to;
  float radius;
};

// One skeleton's pose in display space.
struct SkeletonPose {
  std::vector<BoneSegment> bones;
  std::vector<glm::vec4> joints;       // xyz centre, w sphere radius
  glm::vec3 colour{0.9f, 0.6f, 0.3f};  // sRGB
  float opacity = 1.0f;                // 1: solid; (0, 1): a translucent ghost; <= 0: not drawn
};

// How one skeleton is drawn.
struct SkeletonStyle {
  glm::vec3 colour{0.9f, 0.6f, 0.3f};  // sRGB
  float opacity = 1.0f;                // copied into the pose, see SkeletonPose::opacity
  float thickness = 0.035f;            // radius of the thickest bones, display units
  int head_joint = -1;                 // drawn as a head-sized sphere instead of a bone (-1: none)
};

// Builds the pose of `skeleton` from its world transforms (`world.size()` == joint_count, from
// world_transforms()), mapped to display space by `placement` (a similarity: uniform scale,
// rotation, translation; e.g. file units to metres and a performer's lane). Long bones get the full
// thickness; short ones (spine segments, fingers) get thinner with their length. The head joint's
// bone to its End Site becomes a sphere around that segment (or one above the joint when it has
// no End Site). A bone from the root joint to a child whose translation is animated is skipped:
// it is a placement (e.g. Bandai's joint_Root at the origin holding the moving Hips), not a limb.
SkeletonPose make_skeleton_pose(const Skeleton& skeleton, std::span<const Transform> world,
                                const glm::mat4& placement, const SkeletonStyle& style);

// Light and material settings shared by every skeleton in a frame.
struct SkeletonLighting {
  glm::vec3 key_direction = glm::normalize(glm::vec3(-0.45f, 0.85f, 0.55f));  // towards the light
  float rim_strength = 0.35f;
  float shadow_strength = 0.6f;  // 0 disables the contact shadows
};

// GPU resources for drawing skeletons; create after a GL 3.3 context is current.
class SkeletonRenderer {
 public:
  // Compiles the shaders and uploads the meshes. Errors carry the shader info log.
  Status init();
  // Draws every pose with depth testing into the bound framebuffer. Opaque poses (opacity >= 1)
  // come first. Translucent poses follow, farthest first, each as one clean layer: a depth-only
  // pre-pass of the pose, then its colour alpha-blended (colour * opacity over what is behind)
  // where it is the front-most surface, so its own bones never show through each other while
  // the opaque actors behind or inside it stay visible. Ghosts are tinted 30% towards white and
  // get a stronger, glowing rim light and more opaque silhouettes (a fresnel term). A pose's
  // contact shadow is scaled by its opacity; poses with opacity <= 0 are not drawn at all.
  // Afterwards the depth buffer holds the front surface of the ghosts too, so lines drawn later
  // are hidden behind a ghost as behind a solid actor.
  void draw(std::span<const SkeletonPose> poses, const CameraView& view,
            const SkeletonLighting& lighting = {});

 private:
  void draw_shadows(std::span<const SkeletonPose> poses, const CameraView& view, float strength);
  void draw_ghosts(std::span<const SkeletonPose> poses, const CameraView& view,
                   const SkeletonLighting& lighting);
  void draw_solids();  // bones_ and spheres_ with solid_, which must be in use

  ShaderProgram solid_;
  ShaderProgram shadow_;
  InstancedMesh bone_mesh_;
  InstancedMesh sphere_mesh_;
  InstancedMesh disc_mesh_;
  std::vector<MeshInstance> bones_, spheres_, shadows_;  // scratch, reused every frame
  std::vector<size_t> ghost_order_;                      // scratch: translucent poses, far first
};

}  // namespace kosei

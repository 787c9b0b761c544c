// glTF 2.0 import of skeletal animation (.gltf with embedded or external buffers, and .glb),
// through tinygltf.
//
// What becomes the Motion:
// * Joints: the first skin's joints; without a skin, the nodes that the first animation targets
//   (translation, rotation or scale). Nodes between them and their lowest common ancestor are
//   added, so the hierarchy is connected; that ancestor is the root joint. Joints are ordered
//   depth-first (parent before child, siblings in glTF order). Names are the node names with
//   white space replaced by '_' ("node<i>" for an unnamed node; a repeated name gets "_<i>"
//   appended). Channels that target other nodes, and animations after the first, are ignored.
// * Rest offsets are the nodes' translations (TRS or matrix). A leaf child node that is not a
//   joint and holds no mesh, camera or skin is the joint's End Site (the first one if several).
// * The static transform of the nodes above the root joint is folded into the root (uniform scale
//   scales every length); their animation, if any, is ignored.
// * Frames: the first animation's key times. When the distinct key times of all its channels that
//   move a joint are uniform (each within 1% of a frame of the regular grid), there is one frame
//   per key, at that key's time, and the frame time is normalise_frame_time() of the mean key
//   spacing; otherwise the channels are resampled at 30 Hz from the first key to the last. A
//   single key gives one frame with a frame time of 1/30 s. Frame 0 is the first key.
// * Sampling: LINEAR (slerp along the shorter arc for rotations), STEP, and CUBICSPLINE (the
//   Hermite spline of the glTF specification, rotations normalised). Channels hold their first
//   value before their first key and their last value after the last key; a joint property
//   without a channel keeps the node's rest value.
// * Each joint's rotation is its node's local rotation. The root's translation goes into
//   root_positions; animated translations of other joints go into Motion::translations.
// * Channel layout for a later BVH export: the root and every joint with an animated translation
//   get "Xposition Yposition Zposition Zrotation Xrotation Yrotation", the others
//   "Zrotation Xrotation Yrotation".
// Errors name the file: "FILE: no animation", "FILE: no skin or animated nodes", a joint with a
// scale other than 1 (static or animated: not supported), non-uniform scale above the root,
// joints without a common root, malformed accessors or key times, and tinygltf's own messages.
// Units are whatever the file uses (glTF: metres).
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/model/motion.h"

namespace kosei {

// Loads the glTF or GLB file at `path` (the container is recognised by its content).
Result<Motion> load_gltf(const std::string& path);

// Parses glTF JSON text or GLB bytes. `name` is used in error messages; external buffers are
// looked up relative to `base_dir`.
Result<Motion> parse_gltf(std::string_view bytes, const std::string& name,
                          const std::string& base_dir = "");

}  // namespace kosei

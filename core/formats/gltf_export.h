// glTF 2.0 export of a Motion, for any glTF viewer or engine: the skeleton as a node hierarchy, a
// skin with a simple body mesh (core/model/body_mesh.h) so that the figure is visible, and one
// animation.
//
// Layout of the file (what load_gltf and the tests rely on):
// * Units are metres (file units times units_to_metres), Y up, as in the Motion.
// * Nodes 0 .. J-1 are the joints in the Motion's order, named after them, with the hierarchy of
//   the skeleton. Their TRS is the first frame's pose: rotation = frame 0's local rotation,
//   translation = frame 0's local translation (the rest offset for every joint whose translation
//   is not animated), so a viewer that does not play the animation shows frame 0.
// * Each End Site is a leaf child node "<joint>_end" of its joint, translated by the End Site
//   offset; it is not a joint of the skin.
// * The last node, "body", is a scene root holding the mesh and the skin. The bind pose is the
//   skeleton with identity rotations and the node translations above; inverseBindMatrices are the
//   inverses of the joints' world transforms in that pose.
// * One animation, LINEAR, one key per frame at t_f = f * frame_time (single precision, strictly
//   increasing): a rotation channel for every joint (quaternion signs continuous from key to key)
//   and a translation channel for the root and for every joint whose translation is animated
//   (Motion::translations non-empty, and the joint has position channels or moves off its rest
//   offset).
// * .glb: one binary chunk. .gltf: one self-contained JSON file with the buffer as a base64 data
//   URI. Buffer views are 4-byte aligned; accessors carry min/max where glTF requires them.
#pragma once

#include <optional>
#include <string>

#include "core/base/result.h"
#include "core/model/motion.h"

namespace kosei {

struct GltfExportOptions {
  // Metres per file unit (> 0). Unset: gltf_units_to_metres(motion).
  std::optional<double> units_to_metres;
};

enum class GltfContainer { Glb, Gltf };

// Guesses the unit of a motion from its standing height (core/model/motion_height.h): a figure
// taller than 3.0 units is taken to be in centimetres (returns 0.01), otherwise in metres (1.0).
double gltf_units_to_metres(const Motion& motion);

// The bytes of the exported file. Errors: "cannot export an invalid motion: ...", "cannot
// export a motion without frames", an invalid units_to_metres, more than 65,536 joints, and a clip
// so long that consecutive key times are equal in single precision.
Result<std::string> gltf_file_bytes(const Motion& motion, GltfContainer container,
                                    const GltfExportOptions& options = {});

// Writes the motion to `path` atomically: .glb (case-insensitive) as binary glTF, anything else
// as a self-contained .gltf. Errors name the path.
Status save_gltf(const Motion& motion, const std::string& path,
                 const GltfExportOptions& options = {});

}  // namespace kosei

// Motion: the one animation type the rest of kosei uses. Data-oriented: frames x joints arrays,
// one array per quantity, with cheap per-frame views.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/model/skeleton.h"

namespace kosei {

struct Motion {
  Skeleton skeleton;
  double frame_time = 1.0 / 120.0;  // seconds between frames (> 0)
  int frame_count = 0;
  // The root joint's local translation per frame (replaces skeleton.offsets[0]); frame_count
  // entries.
  std::vector<Vec3> root_positions;
  // Local unit rotation of every joint relative to its parent; frame_count * joint_count entries,
  // frame-major: rotations[f * J + j].
  std::vector<Quat> rotations;
  // Local translations of non-root joints whose file animates them; either empty (no joint other
  // than the root is translated) or frame_count * joint_count entries, where joints that are not
  // animated hold their rest offset. Index like `rotations`.
  std::vector<Vec3> translations;

  int joint_count() const { return skeleton.joint_count(); }
  double fps() const { return 1.0 / frame_time; }
  double duration() const { return frame_count > 1 ? (frame_count - 1) * frame_time : 0.0; }

  std::span<Quat> pose(int frame) {
    return {rotations.data() + static_cast<size_t>(frame) * joint_count(),
            static_cast<size_t>(joint_count())};
  }
  std::span<const Quat> pose(int frame) const {
    return {rotations.data() + static_cast<size_t>(frame) * joint_count(),
            static_cast<size_t>(joint_count())};
  }
  Quat& rotation(int frame, int joint) {
    return rotations[static_cast<size_t>(frame) * joint_count() + joint];
  }
  const Quat& rotation(int frame, int joint) const {
    return rotations[static_cast<size_t>(frame) * joint_count() + joint];
  }
  // The translation of `joint` relative to its parent at `frame`: the root position for the
  // root, the animated translation where there is one, the rest offset otherwise.
  Vec3 local_translation(int frame, int joint) const {
    if (joint == 0) return root_positions[frame];
    if (!translations.empty())
      return translations[static_cast<size_t>(frame) * joint_count() + joint];
    return skeleton.offsets[joint];
  }

  // Allocates arrays for `frames` frames: identity rotations, root at its rest offset, and
  // (when `with_translations`) per-joint translations set to the rest offsets.
  void resize(int frames, bool with_translations);
};

// Checks sizes, finiteness and unit quaternions (|q| within 1e-6 of 1). Ok when valid, otherwise
// an Error describing the first problem.
Status validate_motion(const Motion& motion);

// World-space transform of one joint.
struct Transform {
  Quat rotation = Quat::Identity();
  Vec3 translation = Vec3::Zero();
};

// Forward kinematics of one frame: world transforms of every joint (out.size() == joint_count).
void world_transforms(const Motion& motion, int frame, std::vector<Transform>& out);

// `joints` (valid indices, any order, repeats allowed) and all their ancestors, in increasing
// order: a parent comes before its children, as world_transforms_of() needs.
std::vector<int> with_ancestors(const Skeleton& skeleton, std::span<const int> joints);

// Forward kinematics of some joints of one frame: out[j] for every j of `joints` (a list from
// with_ancestors()) is world_transforms()'s, bit for bit (the same products, root first); the
// other entries of `out` are left as they are. Resizes `out` to joint_count if it is smaller.
// For a few joints (the hips, the waist) of a large skeleton this is far cheaper.
void world_transforms_of(const Motion& motion, int frame, std::span<const int> joints,
                         std::vector<Transform>& out);
// World positions of every joint at `frame`.
std::vector<Vec3> world_positions(const Motion& motion, int frame);
// World positions of every joint's End Site at `frame` (NaN-free; joints without one get their
// own position).
std::vector<Vec3> end_site_positions(const Motion& motion, int frame);

}  // namespace kosei

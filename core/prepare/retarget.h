// Retargeting: a motion on one skeleton re-expressed on another (the reference's), so that
// performers captured on different skeletons (CMU/DAZ names against Bandai names, 43 joints
// against 22, T-pose against bones-along-X rests) can be analysed and blended together.
//
// Correspondence (from the body maps and joint-name classification, never from local angles):
//  * the waist with the waist; the chest with the chest and the head with the head when both have
//    them; the spine joints between waist and chest (or head) and the neck joints between chest
//    and head matched by their relative position along that part of the chain;
//  * for each limb, the chain from where it leaves the spine down to the hand or foot: the hand
//    or foot with its counterpart, the joints above it (collar/shoulder, upper arm, forearm;
//    hip, thigh, shin) matched by the relative position of their bones' midpoints along the
//    limb, in order, as many as the shorter limb has (so collars pair where both have them);
//  * a toe with the toe where both feet have one (classify_joint_name() JointKind::Toe);
//  * any other joint (fingers, face, an unanimated root above the waist) with the source joint
//    of the same name when their parents correspond, otherwise with nothing.
//
// Rotations, per frame, in world space:
//  * framed joints, the waist (by its legs) and the joint both arms leave the spine from (the
//    chest, when it is matched and has a bone): the frame of the joint's bone and of its limbs'
//    left-right axis (between the first matched joints of the two limbs) is the source's;
//  * a matched joint with a matched joint further down its chain ("its bone"): the source joint's
//    world rotation, times a constant alignment, then swung by the smallest rotation that makes
//    the bone point exactly where the source's corresponding bone points. The alignment is fixed
//    on frame 0: the alignment of the nearest matched ancestor (so the twist comes down the
//    chain from the framed joints) followed by the smallest swing onto the source bone. From
//    then on the twist about the bone follows the source joint's own twist. A hand, foot, toe or
//    head without a matched child uses the bone to its single child or End Site in the same way
//    when both skeletons have one ("its tip");
//  * any other matched joint: the source joint's world rotation times the alignment of its nearest
//    matched ancestor (identity when there is none);
//  * an unmatched joint keeps its rest rotation relative to its parent (identity).
// Translations: the waist is placed at the source waist's world position times the leg-length
// ratio leg_length(reference) / leg_length(source), as link normalisation scales the trajectory
// (through the waist's own position channels when it has them, else through the root). Every
// other joint takes the reference's rest offset, except a joint identical in both skeletons
// (same name, same rest offset), which keeps the source's local translation.
//
// Contract:
//  * exact: the output has the reference's joints (names, order, parents, offsets, End Sites,
//    channel layout) and the source's frame time and frame count; every bone of bone_end() points
//    in the world direction of its source bone to within 1e-9 rad (rounding, about 1e-15);
//    the waist lies at the scaled source waist position to rounding;
//  * identity: retargeting a motion onto its own skeleton gives it back to rounding (every joint
//    is matched with itself, every alignment is the identity);
//  * approximate: positions of hands and feet relative to the waist differ by the difference in
//    proportions of the two skeletons (in leg lengths: up to about 0.12 between the CMU salsa,
//    Bandai and demo skeletons, mostly a constant offset from where each puts its waist joint
//    relative to the hip sockets); the twist of a bone and the rotation of joints without a bone
//    follow the source only up to the constant alignment chosen on frame 0; unmatched joints are
//    not animated; a framed joint whose limbs line up with its bone on some frame keeps its
//    previous frame's twist there.
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// How the joints of a reference skeleton correspond to the joints of a source skeleton.
struct JointCorrespondence {
  // Per reference joint: its source joint, or -1 when it has none.
  std::vector<int> source;
  // Per reference joint: the matched reference joint its bone points at (the next matched joint
  // down its chain), or -1 (the waist, ends of chains, joints off the chains, unmatched joints).
  // Retargeting makes the direction from the joint to bone_end equal the source's direction
  // between the two counterparts.
  std::vector<int> bone_end;
};

// True when normalise_link_lengths() accepts `motion` against `reference` as far as joints go:
// the same joint count and every joint of `motion` named like a joint of `reference` whose parent
// has the name of its own parent.
bool joints_match_by_name(const Skeleton& motion, const Skeleton& reference);

// The correspondence described above. Errors when either skeleton's map lacks the waist, a hand,
// a foot or the head, or a chain from the waist to one of them is empty: "cannot retarget: the
// source skeleton has no head".
Result<JointCorrespondence> correspond_joints(const Skeleton& source, const BodyMap& source_map,
                                              const Skeleton& reference,
                                              const BodyMap& reference_map);

// `motion` (with body map `map`) retargeted onto `reference` as described above. Errors: an
// invalid motion or reference skeleton, correspond_joints() errors, a leg length of zero, and
// reference hips without left-right extent.
Result<Motion> retarget(const Motion& motion, const BodyMap& map, const Skeleton& reference,
                        const BodyMap& reference_map);

}  // namespace kosei

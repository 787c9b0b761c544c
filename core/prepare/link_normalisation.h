// Link-length normalisation (NOTES "Analysis" 1): a performance re-expressed with the bone lengths
// of a reference skeleton, so that performers of different sizes can be compared and blended.
//
// Every bone keeps its own direction and takes the reference's length; local rotations are kept.
// The body's trajectory (the translation of the joints from the root down to the waist) is scaled
// by the ratio of the leg lengths instead, so that the feet stay on the floor.
#pragma once

#include <vector>

#include "core/base/result.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// The joints from the root down to the waist, both inclusive, root first: their translations are
// the body's trajectory (CMU files: just the root; Bandai: joint_Root, which stays at the origin,
// and Hips, which carries the world translation). {0} when the map has no waist; empty for an
// empty skeleton.
std::vector<int> root_to_waist(const Skeleton& skeleton, const BodyMap& map);

// The leg length of the skeleton: the bone-length path from the waist (exclusive) down to the
// foot (inclusive), map.chains of both feet, averaged over the two legs. 0 when a foot is missing.
double leg_length(const Skeleton& skeleton, const BodyMap& map);

// The motion with the bone lengths of `reference`, joints matched by name.
//
// * Offsets and End Sites: own direction, the reference's length. A zero-length bone (no
//   direction) stays zero. An End Site the reference lacks keeps its own length.
// * Animated joint translations (Motion::translations): per frame, own direction, length scaled
//   by the bone's factor |reference offset| / |own offset|, so a translation equal to the offset
//   takes exactly the reference length. (Bandai files animate every joint with its offset, up to
//   capture noise of ~0.1%: the factor keeps that noise instead of snapping it, so normalising to
//   the own skeleton stays the identity.) A zero-length own bone keeps its translations.
// * The joints of root_to_waist(motion.skeleton, map): offsets, root positions and animated
//   translations are scaled by ratio = leg_length(reference) / leg_length(own skeleton).
// * Rotations, frame time, names, parents and channel layout are the motion's.
// Normalising a motion to its own skeleton returns it unchanged, bit for bit.
// The motion is rescaled in its own arrays (its rotations are not touched): pass it with
// std::move when it is not needed any more (no copy).
// Errors: a joint of the motion has no joint of that name in the reference ("joint 'X' of the
// motion has no counterpart in the reference skeleton"), a matched joint has a different parent,
// the joint counts differ, or either skeleton's map lacks a foot (zero leg length).
Result<Motion> normalise_link_lengths(Motion motion, const BodyMap& map, const Skeleton& reference,
                                      const BodyMap& reference_map);

}  // namespace kosei

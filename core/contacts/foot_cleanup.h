// Foot clean-up of a blended motion: during each contact (blend_contacts.h) the foot is pinned.
//
// For every foot and contact interval:
//  * the pivot of each step from a frame to the next is the foot point (heel or toe) that moves
//    least horizontally (the heel when the foot rolls on it, the toe when it rolls onto the ball);
//    the horizontal correction d(t) accumulates the pivot's negated travel along the interval and
//    is then shifted by its mean, so the pin lies where the foot is on average over the contact
//    and a heel-to-toe roll neither jumps nor drags the planted point;
//  * the vertical correction puts the point nearer its ground level exactly on it (removing both
//    penetration and hovering);
//  * outside the interval the corrections are held at the interval's end values and faded in
//    and out by a smoothstep weight over `window_s` before its first and after its last frame
//    (the blend-in/out windows), so the swing before and after a contact is moved by no more
//    than the contact's own correction; in a gap shorter than two windows the correction glides
//    (smoothstep) from one contact's to the next's;
//  * the ankle (the foot joint) is moved by the weighted correction: two-bone IK on the leg
//    (the last three joints of the body map's foot chain: thigh, shin, foot; solve_two_bone(), so
//    the knee bends in its own plane and never flips), the foot's world rotation kept;
//  * where a leg cannot reach (beyond `max_reach` of its length) the root is lowered (Y) by the
//    largest drop either leg needs, spread smoothly (a running maximum, then a running mean, each
//    over half a window: never less than needed, and only within the windows).
//  * a strength s in [0, 1] (CleanupOptions::strength) fades the whole clean-up: each cleaned
//    frame's changed channels (the root position, both legs' thigh, shin and ankle rotations) are
//    moved the share s of the way from the raw frame to the fully cleaned one (lerp, slerp), so
//    every frame is a continuous function of s; 1 is the full clean-up, 0 changes nothing (bit
//    for bit). clean_blend() fades the clean-up out towards a single performer (blend_cleanup.h).
//    The fade blends the results rather than scaling the corrections because the full clean-up
//    is not continuous at a vanishing correction: a leg straighter than max_reach is bent back
//    to it (and the root lowered) by any correction, however small.
// Frames outside every contact and window are left bit for bit unchanged. The clean-up of a
// frame range gives the same frames as the full clean-up within it.
#pragma once

#include "core/base/result.h"
#include "core/contacts/ground_contact.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

struct CleanupOptions {
  double window_s = 0.15;    // blend-in/out time (seconds) before and after each contact
  double max_reach = 0.999;  // fraction of the leg's length the IK may stretch it to
  double strength = 1.0;     // in [0, 1]: how far towards the full clean-up (see above)
  // Frames [first_frame, last_frame] are cleaned (last_frame -1: to the end); others are left
  // unchanged. For interactive use: the viewer recomputes only the frames it shows.
  int first_frame = 0;
  int last_frame = -1;
};

// What a clean-up did.
struct CleanupStats {
  int frames_changed = 0;       // frames where some joint or the root changed
  int root_lowered_frames = 0;  // frames with a lowered root
  double max_root_drop = 0.0;   // file units, after the strength
  // Largest distance of an ankle from its target (file units) in the full-strength clean-up,
  // before the strength: the accuracy of the pin.
  double max_target_error = 0.0;
};

// Ok when the options are valid (window >= 0, max_reach in (0, 1], strength in [0, 1], a frame
// range inside the motion), otherwise an Error naming the first problem.
Status validate_cleanup_options(const CleanupOptions& options, int frame_count);

// Cleans `motion` in place (see above). `contacts` are the motion's (their flags have
// motion.frame_count entries), `map` its body map. Errors: invalid options, contacts of another
// length, a foot chain of fewer than three joints.
Result<CleanupStats> clean_foot_contacts(Motion& motion, const BodyMap& map,
                                         const GroundContacts& contacts,
                                         const CleanupOptions& options = {});

}  // namespace kosei

// Incremental foot clean-up of the edited blend (core/contacts/foot_cleanup.h): which frames of the
// blend a ratio edit can change, which of its cleaned frames that can change, and which frames the
// clean-up of those reads, so that BlendEditor re-cleans only them and still gets what a full
// clean-up gives.
//
// Dependencies (foot_cleanup.cpp): a cleaned frame t depends on the raw frame t, on the
// corrections of the frames within a window W of t (the root drop's running maximum and mean),
// and the correction of a frame depends on the contacts within 2 W + 1 of it (fades and glides
// between neighbouring contacts) and on every raw frame of those contacts (the pin is their mean
// travel). The floor and ground levels move every correction, and so does the clean-up's strength
// (core/contacts/blend_cleanup.h: it fades near a performer), so a change of either needs a full
// clean-up.
#pragma once

#include <vector>

#include "core/contacts/foot_cleanup.h"
#include "core/contacts/ground_contact.h"
#include "core/model/motion.h"
#include "core/synthesis/blend_ratios.h"
#include "core/synthesis/synthesis.h"

namespace kosei {

// Frames first..last (both included); empty when last < first.
struct FrameRange {
  int first = 0;
  int last = -1;
  bool empty() const { return last < first; }
  // Grows the range to hold lo..hi (lo <= hi).
  void add(int lo, int hi);
  bool operator==(const FrameRange&) const = default;
};

// The blend-in/out window of `options` in frames at `fps`, as clean_foot_contacts() rounds it.
int cleanup_window_frames(const CleanupOptions& options, double fps);

// The frames of the blend whose raw output can differ between the synthesis with `before` ratios
// and boundary frames (`before_frames[l]` = boundary_frames(l) then) and `now`'s: the frames of
// every segment whose boundary frames, stop poses at either end or style weights changed (in any
// list), or every frame when the style gain changed. Precondition: the frame count is unchanged.
FrameRange changed_blend_frames(const std::vector<std::vector<double>>& before_frames,
                                const BlendRatios& before, const Synthesiser& now);

// The frames where the planted flags of `a` and `b` (of equally many frames) differ.
FrameRange changed_contact_frames(const GroundContacts& a, const GroundContacts& b);

// True when `a` and `b` have the same floor, points and ground levels (the clean-up's targets;
// the standing height, which the clean-up does not read, may differ).
bool same_contact_levels(const GroundContacts& a, const GroundContacts& b);

// The cleaned frames that can change when the raw frames `dirty` changed (and the contacts went
// from `before` to `after`, their flag changes within `dirty`): see the header comment. `window`
// from cleanup_window_frames(); clamped to 0..frame_count - 1.
FrameRange affected_cleaned_frames(FrameRange dirty, const GroundContacts& before,
                                   const GroundContacts& after, int window, int frame_count);

// The frames clean_foot_contacts() reads to clean `range` with `contacts`: the range widened by
// 3 W + 2 and then to whole contacts. Clamped to 0..frame_count - 1.
FrameRange cleanup_reads(FrameRange range, const GroundContacts& contacts, int window,
                         int frame_count);

// Copies frames range.first..range.last of `from` into `to` (same skeleton and frame count).
void copy_frames(const Motion& from, Motion& to, FrameRange range);

}  // namespace kosei

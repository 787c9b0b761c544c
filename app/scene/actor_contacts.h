// The ground contacts each shown actor (actors.h) has, on the playback clock and at the shown
// frame: for the timeline's contact bars and the markers under planted feet. A performer's
// contacts are in its prepared motion's frames at the analysis frame rate
// (BlendEditor::performer_contacts()); playing aligned they follow the blend's clock through
// BlendEditor::performer_frame, as boundary_times() does for the boundaries: blend frame t shows
// performer k planted when k's foot is planted at frame round(performer_frame(k, t)). The blend's
// contacts are in its own frames. No GL, no ImGui.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "app/editor/app_state.h"
#include "core/contacts/ground_contact.h"

namespace kosei {

// A planted interval on the playback clock: from the time of its first planted frame to that of
// its last (equal for a one-frame contact), seconds on make_timeline(state).
struct ContactSpan {
  double start = 0.0;
  double end = 0.0;
  bool operator==(const ContactSpan&) const = default;
};

// The contacts of `actor` (one of actors(state)): the blend's for the blend actor, performer
// k's for performer k; null before a blend, when detection failed, or when the performers no
// longer match the adopted analysis.
const GroundContacts* actor_contacts(const AppState& state, const Performer& actor);

// The frame of actor_contacts() that `actor` shows at the playback time (clamped to them), or
// -1 when it has none.
int contact_frame_now(const AppState& state, const Performer& actor);

// Per foot ([0] left, [1] right), the planted intervals of `actor` on the playback clock,
// increasing. Empty when it has no contacts.
std::array<std::vector<ContactSpan>, 2> contact_spans(const AppState& state,
                                                      const Performer& actor);

// The flags of performer k's foot `side` carried to every blend frame through the time warp:
// flags[t] = planted at round(performer_frame(k, t)). Preconditions: ready(), k and side valid
// indices of performer_contacts().
std::vector<std::uint8_t> aligned_planted(const BlendEditor& blend, int k, int side);

// The display-space point on the floor under foot `side` of `actor` posed by `world` (its
// world_transforms() at the shown frame): below the middle of its heel and toe (the heel alone
// without a toe), at height `lift` above the floor (y = 0). False when the contacts' points are
// not joints of the actor's skeleton.
bool foot_marker_point(const Performer& actor, const GroundContacts& contacts, int side,
                       std::span<const Transform> world, float lift, glm::vec3& out);

}  // namespace kosei

// How well a motion keeps its feet on the floor, given its contacts (ground_contact.h or
// blend_contacts.h), in centimetres through the length-unit guess (length_unit.h) from the
// contacts' standing height.
//
// Sliding: during contacts, the horizontal (XZ) travel of the planted point from each contact
// frame to the next frame of the same contact: of the foot's points (heel, toe), the one that
// moves least (the pivot: a foot rolling on its heel or ball is planted there), summed and
// divided by the contacts' duration (frames - 1 per interval, times the frame time): cm per
// second of contact. Positions are first averaged over kSlidingSmoothing_s (within the contact),
// so capture jitter of a few millimetres per frame does not add up to a large travel at 120 Hz.
// Penetration: per frame, the depth of the foot points below their ground levels (the deepest
// point of either foot); the maximum, the mean over all frames, and the share of frames with any
// depth above 1e-9 cm.
#pragma once

#include <array>

#include "core/contacts/ground_contact.h"
#include "core/model/motion.h"

namespace kosei {

// The window (seconds) positions are averaged over before their travel is summed.
inline constexpr double kSlidingSmoothing_s = 0.05;

// The sliding of one foot.
struct FootSliding {
  double travel_cm = 0.0;  // total horizontal travel during its contacts
  double contact_s = 0.0;  // total duration of its contacts
  double cm_per_s = 0.0;   // travel_cm / contact_s (0 without contact time)
};

struct ContactMetrics {
  double cm_per_unit = 1.0;         // the unit guess used
  std::array<FootSliding, 2> feet;  // [0] left, [1] right
  double sliding_cm_per_s = 0.0;    // both feet: total travel / total contact time
  double penetration_max_cm = 0.0;
  double penetration_mean_cm = 0.0;  // over all frames
  double penetration_share = 0.0;    // frames below the floor / frames
};

// The metrics of `motion` with `contacts` (see above). Precondition: the contacts' flags have
// motion.frame_count entries and their points are joints of the motion's skeleton.
ContactMetrics measure_contacts(const Motion& motion, const GroundContacts& contacts);

}  // namespace kosei

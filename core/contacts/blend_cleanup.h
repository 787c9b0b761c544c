// The whole foot clean-up of a blend in one call, for the CLI and the viewer: the blend's contacts
// (blend_contacts.h) from the performers', the cleaned motion (foot_cleanup.h), and the measures
// of every stage (contact_metrics.h).
#pragma once

#include <span>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/contacts/blend_contacts.h"
#include "core/contacts/contact_metrics.h"
#include "core/contacts/foot_cleanup.h"
#include "core/contacts/ground_contact.h"
#include "core/synthesis/synthesis.h"

namespace kosei {

// A blend with its feet cleaned.
struct CleanedBlend {
  GroundContacts contacts;  // the blend's contacts
  Motion motion;            // the synthesiser's motion after clean_foot_contacts()
  CleanupStats stats;
};

// --- What a ratio of 1 means with the clean-up on ----------------------------------------------
//
// Every ratio on performer k gives back k's prepared motion, with the clean-up on as well: the
// clean-up fades out as the blend approaches a single performer, so "100% A" exports A as
// captured (what the viewer shows in A's own lane), and nothing jumps when a slider leaves 1.
// The strength of the clean-up (CleanupOptions::strength) is
//     s = smoothstep(min(1, d / kCleanupFadeDistance)),
// d = blend_distance_from_performer(): 0 on a performer, full from 0.05 away from every
// performer. Why fade rather than clean "100% A" too: a performer's capture is the reference a
// researcher compares blends with (the contact report measures the inputs uncleaned), and
// pinning its feet would make "ratio 1" a different motion from the input. Why 0.05: the raw
// blend's artefacts grow quickly as it leaves a performer (foot sliding with all ratios at 0.99 /
// 0.95 / 0.9: salsa 12.1 / 22.0 / 34.0 cm/s against the leader's own 11.4, Bandai walks 5.0 /
// 16.2 / 30.4 against 3.1 and 5.0), so the clean-up is whole from 0.05 on, and within it the
// faded blend slides no more than the worse input (0.99 / 0.98 / 0.97: salsa 10.9 / 9.4 / 6.1,
// walks 4.5 / 4.6 / 3.6, demo 5.2 / 3.8 / 2.1 against 5.96 and 5.33). The smoothstep keeps the
// path smooth at both ends of the fade (no kink where the clean-up becomes whole), and near a
// performer the clean-up's share of the change vanishes faster than the blend's own.
//
// On the path between performers, the clean-up still changes at once where a blended contact
// starts, ends or changes hands (a foot is planted when performers with more than half the
// stop-time weight are: blend_contacts.h; on the salsa pair the stop times passing 0.5 move a
// joint by up to half the standing height); the fade makes every such change vanish as the
// ratios approach a performer.

// The fade distance of the clean-up (see above), in weight units.
inline constexpr double kCleanupFadeDistance = 0.05;

// How far `r` is from a single performer: the smallest, over performers k, of the largest
// difference between a weight and k's one-hot weight (1 for k, 0 for the others) over every
// weight that affects the motion (every stop pose and style, and every stop time but the two
// that have none: boundary 0's and a limb's last, blend_ratios.h), and |style gain - 1|. 0 when
// every such weight is on one performer with gain 1: the blend is then that performer's prepared
// motion (synthesis.h, "Exactness"). A continuous function of the ratios; 1 for style transfer
// (timing of one performer, style of the other).
double blend_distance_from_performer(const BlendRatios& r);

// The clean-up strength for `r`: smoothstep(min(1, d / kCleanupFadeDistance)) of the distance
// above; 0 on a performer, 1 from kCleanupFadeDistance away.
double blend_cleanup_strength(const BlendRatios& r);

// Cleans the synthesiser's current blend: blend_contacts() from `performers` (performer_contacts()
// of the same analysis), then clean_foot_contacts() on a copy of its motion with the reference
// performer's body map, at cleanup_options.strength times blend_cleanup_strength() of its ratios.
// A blend that is one performer is returned unchanged (strength 0), so every ratio on performer
// k still gives back k's prepared motion exactly, and the cleaned blend is continuous in the
// ratios near every performer; its contacts are still those of the blend. Errors: those of both.
Result<CleanedBlend> clean_blend(const Analysis& analysis, const Synthesiser& synthesiser,
                                 std::span<const GroundContacts> performers,
                                 const ContactOptions& contact_options = {},
                                 const CleanupOptions& cleanup_options = {});

// Sliding and penetration of the inputs (each with its own contacts, on its prepared motion), the
// raw blend and the cleaned blend (both with the blend's contacts).
struct BlendContactReport {
  std::vector<ContactMetrics> inputs;
  ContactMetrics raw;
  ContactMetrics cleaned;
};

// The report for `cleaned`, a clean_blend() of the synthesiser's blend.
BlendContactReport blend_contact_report(const Analysis& analysis, const Synthesiser& synthesiser,
                                        std::span<const GroundContacts> performers,
                                        const CleanedBlend& cleaned);

}  // namespace kosei

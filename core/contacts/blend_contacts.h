// Ground contacts of a blend, carried over from the performers' contacts through the alignment
// the synthesis uses (synthesis.h).
//
// Mapping: in a segment [e_s, e_s+1] of the blend's boundary list of a foot (the list of the foot
// joint: the body's, or the foot's own in per-part mode), blend frame t corresponds to performer
// k's frame x_k = f_k,s + u (f_k,s+1 - f_k,s), u = (t - e_s) / (e_s+1 - e_s): piecewise linear
// between the boundaries, so contact timing follows the stop-time ratios exactly as the style
// does. Performer k is "in contact" at t when its foot is planted at frame round(x_k).
//
// Combination: the weights of t are the stop-time weights of its two boundaries, interpolated by
// u, clamped to [0, 1] and normalised (extrapolated ratios count as their nearer performer). The
// blend's foot is in contact when the weighted share of performers in contact is above 0.5, or
// exactly 0.5 and the heaviest performer (the first of equals) is in contact: with more weight on
// one of two performers, when that one is; at an equal blend, when the first is. A tie thus takes
// the contacts its neighbours on one side have: the even blend (the default ratios) is the limit
// of the blends just above it instead of an isolated point with every performer's contacts,
// whose merged contacts span whole steps (salsa, stop times 0.5: the right foot planted for 1.7 s
// and a knee moved 72 cm). The contacts still flip at the tie, between the two performers'
// (blend_cleanup.h). The flags then go through clean_contact_flags() with the options' gap and
// duration at the blend's frame rate. Works for any K >= 2.
//
// Floor and points: the blend has the reference performer's skeleton, so its feet are the
// reference's heel and toe joints; the floor, each point's ground level and the standing height
// are the performers' values averaged with the stop-pose weights (mean over the body's
// boundaries), since heights follow the stop poses.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/base/result.h"
#include "core/contacts/ground_contact.h"
#include "core/synthesis/synthesis.h"

namespace kosei {

// The contacts of every performer of `analysis`, each on its prepared motion and body map.
// Errors: detect_ground_contacts() errors, naming the performer.
Result<std::vector<GroundContacts>> performer_contacts(const Analysis& analysis,
                                                       const ContactOptions& options = {});

// Per blend frame (frame_count of them): the flags of the performers carried through one
// boundary list (see above, before clean_contact_flags()). flags[k] has performer k's frames;
// `frames` is boundaries x K (entry-major, as CorrespondingBoundaries::frames), `boundaries` the
// blend's frames of the same boundaries, `weights` boundaries x K. Preconditions: sizes agree,
// flags.size() == performers >= 1, boundaries non-decreasing from 0 to a last boundary whose
// blend_frame_count() is frame_count (synthesis.h: the last boundary is real).
std::vector<std::uint8_t> transfer_contact_flags(std::span<const std::vector<std::uint8_t>> flags,
                                                 std::span<const int> frames,
                                                 std::span<const double> boundaries,
                                                 std::span<const double> weights, int performers,
                                                 int frame_count);

// The contacts of the synthesiser's current blend (see above), from the performers' contacts
// (performer_contacts() of the same analysis). Errors: invalid options, contacts that do not
// match the analysis (performer count, frame counts).
Result<GroundContacts> blend_contacts(const Analysis& analysis, const Synthesiser& synthesiser,
                                      std::span<const GroundContacts> performers,
                                      const ContactOptions& options = {});

}  // namespace kosei

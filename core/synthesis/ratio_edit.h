// Reading and setting blend ratios the way the editor shows them: one number per ratio, the weight
// of performer 0 (the paper's r^A; the other performers share 1 - r, blend_ratios.h
// performer_weights()). Lists are numbered 0 = the body's, 1.. = the limbs' (kLimbParts order) in
// per-part mode. Stop time and stop pose have one entry per boundary (segments + 1), style one
// per segment.
#pragma once

#include <string>

#include "core/synthesis/blend_ratios.h"

namespace kosei {

enum class Aspect { StopTime, StopPose, Style };
inline constexpr Aspect kAspects[] = {Aspect::StopTime, Aspect::StopPose, Aspect::Style};

// "stop time", "stop pose", "style".
const char* aspect_label(Aspect aspect);
// "stop_time", "stop_pose", "style" (as in session files and scripts); parse_aspect() is the
// inverse and returns false for anything else.
const char* aspect_key(Aspect aspect);
bool parse_aspect(const std::string& key, Aspect& aspect);

// The ratio that reproduces no performer in particular: every weight performer_weights(K, 0.5).
BlendRatios even_ratios(const RatioShape& shape);

// Number of boundary lists (1 + limbs).
int list_count(const BlendRatios& ratios);
// "body", "left hand", ... for list `list`.
std::string list_label(int list);
// The list's ratios. Precondition: 0 <= list < list_count(ratios).
const ListRatios& list_ratios(const BlendRatios& ratios, int list);
ListRatios& list_ratios(BlendRatios& ratios, int list);

// The weights of one aspect of a list: stop_time, stop_pose or style.
const std::vector<double>& aspect_values(const ListRatios& l, Aspect aspect);
std::vector<double>& aspect_values(ListRatios& l, Aspect aspect);

// Number of entries of `aspect` in `list` (boundaries for stop time/pose, segments for style).
int entry_count(const BlendRatios& ratios, int list, Aspect aspect);

// Performer 0's weight at entry `entry`. Preconditions: valid list and entry.
double ratio_value(const BlendRatios& ratios, int list, Aspect aspect, int entry);
// Sets entry `entry` to performer_weights(K, r).
void set_ratio_value(BlendRatios& ratios, int list, Aspect aspect, int entry, double r);
// Master slider: every entry of `aspect` in every list set to performer_weights(K, r).
void set_aspect_value(BlendRatios& ratios, Aspect aspect, double r);
// The master slider's value: performer 0's weight when every entry of `aspect` (in every list)
// has the same weights, else NaN (a mixed aspect).
double aspect_value(const BlendRatios& ratios, Aspect aspect);

// Whether an entry has an effect on the blend (blend_ratios.h: stop time at boundary 0, and a
// limb's stop time at its last boundary, do not).
bool entry_has_effect(const BlendRatios& ratios, int list, Aspect aspect, int entry);

}  // namespace kosei

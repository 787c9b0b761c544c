// The demo's choreography as a file: assets/demo/choreography.json is the one source of the key
// poses (embedded into kosei_core_demo at build time, see core/demo/CMakeLists.txt), and a file
// of the same format can replace it (kosei-cli demo --choreography FILE).
//
// Format: one JSON object {"format": "kosei-demo-choreography", "version": 1, "about": "...",
// "keys": [...]} ("about" optional). Each key is an object with "time", "hold", "left_foot" and
// "right_foot" ({"x", "z", "yaw"}), "pelvis" ({"weight_left", "drop", "yaw", "pitch", "roll"}),
// "torso" ({"bend", "side", "twist", "head_pitch", "head_yaw", "head_roll"}), "left_arm" and
// "right_arm" ({"clavicle_up", "clavicle_forward", "swing_forward", "raise", "twist", "elbow",
// "wrist"}) and an optional "note" string; the fields and their units are DemoKeyPose's
// (choreography.h). Every field is required and unknown keys are refused, so that a typo is an
// error rather than a silent zero. Numbers are read as doubles exactly as written (the closest
// double to the decimal literal, as the C++ compiler reads the same literal).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/demo/choreography.h"

namespace kosei {

// The longest choreography accepted (seconds): the demo is generated in memory at up to a few
// hundred frames per second, so a mistyped time must not ask for billions of frames.
inline constexpr double kMaxDemoChoreographySeconds = 600.0;

// Parses a choreography (format above). `file` names the text in errors ("FILE:LINE: message").
// Besides the format, refused: fewer than two keys, a first key not at time 0, times not
// increasing, a last key later than kMaxDemoChoreographySeconds, a negative hold, holds of
// neighbouring keys that overlap, and weight_left outside [0, 1].
Result<std::vector<DemoKeyPose>> parse_demo_choreography(std::string_view text,
                                                         const std::string& file);

// Reads and parses the choreography file at `path` (errors name `path`).
Result<std::vector<DemoKeyPose>> read_demo_choreography(const std::string& path);

}  // namespace kosei

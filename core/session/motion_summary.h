// A JSON summary of a motion (what `kosei-cli info` prints and the viewer shows).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// Keys: file, frames, fps, frame_time_s, duration_s, joints, channels, root, height (standing
// height from motion_height()), chain_height (bone-length path, skeleton_height()),
// animated_joint_translations, body_map {waist, chest, head, left_hand, right_hand, left_foot,
// right_foot: joint name or null}, body_map_method.
nlohmann::ordered_json motion_summary(const Motion& motion, const BodyMap& map,
                                      const std::string& file);

}  // namespace kosei

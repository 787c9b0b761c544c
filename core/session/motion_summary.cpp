#include "core/session/motion_summary.h"

#include "core/model/motion_height.h"

namespace kosei {

nlohmann::ordered_json motion_summary(const Motion& motion, const BodyMap& map,
                                      const std::string& file) {
  nlohmann::ordered_json j;
  const Skeleton& s = motion.skeleton;
  int channels = 0;
  for (const auto& c : s.channels) channels += static_cast<int>(c.size());
  j["file"] = file;
  j["frames"] = motion.frame_count;
  j["fps"] = motion.fps();
  j["frame_time_s"] = motion.frame_time;
  j["duration_s"] = motion.duration();
  j["joints"] = s.joint_count();
  j["channels"] = channels;
  j["root"] = s.names.empty() ? std::string() : s.names[0];
  j["height"] = motion_height(motion, map);
  j["chain_height"] = skeleton_height(s, map);
  j["animated_joint_translations"] = !motion.translations.empty();
  nlohmann::ordered_json parts;
  for (int p = 0; p < kBodyPartCount; ++p) {
    const int joint = map.joints[p];
    const char* key = body_part_name(static_cast<BodyPart>(p));
    if (joint >= 0)
      parts[key] = s.names[joint];
    else
      parts[key] = nullptr;
  }
  j["body_map"] = parts;
  j["body_map_method"] = map.method;
  return j;
}

}  // namespace kosei

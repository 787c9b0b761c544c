// Internal to retargeting (retarget.cpp, joint_correspondence.cpp): the body parts it needs and
// the body map's chains cut into segments.
#pragma once

#include <array>
#include <vector>

#include "core/model/body_map.h"

namespace kosei::retarget_detail {

constexpr std::array<BodyPart, 5> kRequired = {BodyPart::Head, BodyPart::LeftHand,
                                               BodyPart::RightHand, BodyPart::LeftFoot,
                                               BodyPart::RightFoot};

// One stretch of a chain: its anchor (matched elsewhere, or the waist), the joints strictly
// between, and its end (matched with the other skeleton's end).
struct Segment {
  int anchor = -1;
  std::vector<int> interior;
  int end = -1;
};
// The joints from the waist (exclusive) down to `part`.
const std::vector<int>& chain(const BodyMap& map, BodyPart part);

// A limb from where its chain leaves the chain to the head down to its end.
Segment limb_segment(const BodyMap& map, BodyPart part);

}  // namespace kosei::retarget_detail

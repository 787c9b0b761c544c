// The standing height of a performer, measured from its motion rather than its rest pose: rest
// poses are not always upright (Bandai files keep each bone along its local X axis, so their rest
// pose lies sideways), and bone-length sums overstate the height of bent pelvis and foot chains.
#pragma once

#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// The 90th percentile over frames of the height of the top of the head (the highest point of the
// head joint, its End Site and its descendants) above the lowest joint or End Site, in file units:
// the height of the figure standing upright, unaffected by raised arms and robust to crouches and
// to a few glitched frames. Without a head in `map`, the vertical extent of the whole figure is
// used instead. At most 2,000 evenly spaced frames are examined; a motion without frames is
// measured in its rest pose. Always >= 0.
double motion_height(const Motion& motion, const BodyMap& map);

}  // namespace kosei

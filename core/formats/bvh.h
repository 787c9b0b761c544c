// BVH import and export.
//
// Import parses the text into a faithful BvhFile (hierarchy, channel layout, raw channel values)
// and converts it into a Motion. Export goes the other way and writes Euler angles that are
// continuous from frame to frame, in each joint's original channel order.
//
// Accepted input: any subset and order of position and rotation channels per joint; position
// channels replace the corresponding OFFSET component; End Sites; CRLF or LF line ends, tabs, a
// UTF-8 byte order mark, numbers in scientific notation. Errors read "FILE:LINE: message".
// A malformed file never crashes and never hangs; the declared frame count is not trusted for
// allocation (memory grows only with the data actually present).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/model/motion.h"

namespace kosei {

// The file as written: the hierarchy (joints depth-first, as in the file) and one row of raw
// channel values per frame, in file order (degrees for rotations, file units for positions).
struct BvhFile {
  Skeleton skeleton;
  double frame_time = 0.0;  // exactly as written in the file
  int frame_count = 0;
  int channel_count = 0;       // sum of all joints' channels
  std::vector<double> values;  // frame_count * channel_count
};

// Parses BVH text. `name` is used in error messages (normally the path).
Result<BvhFile> parse_bvh_text(std::string_view text, const std::string& name);

// Converts raw channels to a Motion (rotations composed in each joint's channel order; position
// channels replace the OFFSET). The frame time is normalised with normalise_frame_time().
Result<Motion> motion_from_bvh(const BvhFile& file, const std::string& name);

// parse_bvh_text + motion_from_bvh on the file at `path`.
Result<Motion> load_bvh(const std::string& path);
Result<Motion> parse_bvh(std::string_view text, const std::string& name);

// Options for writing BVH.
struct BvhWriteOptions {
  int precision = 17;  // significant digits (17 round-trips doubles exactly)
};

// Text of a BVH file for `motion`, in each joint's channel layout (joints without rotation
// channels must have identity rotations; missing axes are dropped). Euler angles are unwrapped so
// that no angle jumps by 360 degrees between frames.
std::string bvh_text(const Motion& motion, const BvhWriteOptions& options = {});

// Writes bvh_text(motion) to `path` atomically.
Status save_bvh(const Motion& motion, const std::string& path, const BvhWriteOptions& options = {});

}  // namespace kosei

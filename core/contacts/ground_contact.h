// Ground contacts of one performance: when each foot is planted on the floor.
//
// Each foot has up to two contact points: the heel (the foot joint of the body map, the ankle)
// and the toe (the foot joint's first child, else the foot joint's End Site; none when the
// skeleton has neither). Per performance:
//  * floor: the `floor_percentile` of the lowest foot point's height (Y) over frames, robust to
//    a few glitched frames and to the feet being off the floor most of the time;
//  * each point's ground level: the same percentile of that point's own height (the heel joint
//    stands an ankle's height above the floor even when planted);
//  * each point's height above its ground level and its speed: the smaller of its displacements
//    over half of `speed_window_s` before and after the frame, per second (one-sided, so contacts
//    start on the frame the foot lands and end on the last frame before it lifts);
//  * a point is planted from the frame where it is below `enter_height` and slower than
//    `enter_speed` until the frame before it rises above `exit_height` or moves faster than
//    `exit_speed` (hysteresis: exit thresholds are looser, so noise does not make it flicker);
//  * a foot is planted where either of its points is; gaps shorter than `min_gap_s` are filled,
//    then contacts shorter than `min_duration_s` dropped.
// Heights are fractions of motion_height() (the standing height), speeds in standing heights per
// second and windows in seconds, so the same movement in centimetres or metres, at 30 or 120 Hz,
// gives the same contacts in time.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// Thresholds of contact detection (see above); the defaults suit human capture.
struct ContactOptions {
  double floor_percentile = 0.05;  // 0..1
  double enter_height = 0.03;      // standing heights above the point's ground level
  double exit_height = 0.05;       // >= enter_height
  double enter_speed = 0.15;       // standing heights per second
  double exit_speed = 0.30;        // >= enter_speed
  double speed_window_s = 0.1;
  double min_gap_s = 0.05;
  double min_duration_s = 0.1;
};

// Ok when the options are valid (finite, non-negative, exit >= enter, percentile in [0, 1]),
// otherwise an Error naming the first problem.
Status validate_contact_options(const ContactOptions& options);

// A contact: frames first..last, both included (first <= last).
struct ContactInterval {
  int first = 0;
  int last = 0;
  bool operator==(const ContactInterval&) const = default;
};

// One point of a foot: a joint's position, or its End Site's when `end_site`.
struct FootPoint {
  int joint = -1;  // -1: the foot has no such point
  bool end_site = false;
  double ground = 0.0;  // the point's height (Y, file units) when planted
  bool valid() const { return joint >= 0; }
};

// The contacts of one foot.
struct FootContacts {
  BodyPart foot = BodyPart::LeftFoot;
  FootPoint heel;  // always valid in a detected FootContacts
  FootPoint toe;   // may be invalid
  // Per frame: 1 while the foot is planted. frame_count entries.
  std::vector<std::uint8_t> planted;
  // The runs of planted frames, increasing, disjoint and not adjacent.
  std::vector<ContactInterval> intervals;
};

// The contacts of one performance.
struct GroundContacts {
  double floor = 0.0;                // floor height (Y, file units)
  double height = 0.0;               // motion_height() of the performance (file units)
  double fps = 0.0;                  // frame rate of the motion they were found in
  std::array<FootContacts, 2> feet;  // [0] left, [1] right
};

// The world position of `point` in every frame of `motion` (frame_count entries).
// Precondition: point.valid().
std::vector<Vec3> foot_point_track(const Motion& motion, const FootPoint& point);

// The heel and toe of `foot` (LeftFoot or RightFoot) in `motion`'s skeleton, grounds not set.
// Errors: the map has no such foot.
Result<std::array<FootPoint, 2>> foot_points(const Skeleton& skeleton, const BodyMap& map,
                                             BodyPart foot);

// The runs of 1s in `flags` as intervals.
std::vector<ContactInterval> contact_intervals(const std::vector<std::uint8_t>& flags);

// Fills gaps of fewer than `min_gap` frames between runs of 1s, then clears runs of fewer than
// `min_length` frames (in place).
void clean_contact_flags(std::vector<std::uint8_t>& flags, int min_gap, int min_length);

// Hysteresis on one point: `height` above its ground level and `speed` per frame, thresholds in
// the same units. 1 where planted (see above).
std::vector<std::uint8_t> planted_flags(const std::vector<double>& height,
                                        const std::vector<double>& speed, double enter_height,
                                        double exit_height, double enter_speed, double exit_speed);

// The robust floor of `motion`: options.floor_percentile of the lowest of the given points per
// frame (see above). Precondition: the points are valid, the motion has frames.
double estimate_floor(const Motion& motion, const std::vector<FootPoint>& points,
                      double percentile);

// Detects the contacts of both feet (see above). Errors: invalid options, a motion without
// frames, a map without both feet.
Result<GroundContacts> detect_ground_contacts(const Motion& motion, const BodyMap& map,
                                              const ContactOptions& options = {});

}  // namespace kosei

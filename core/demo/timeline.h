// When one body part of a demo performer rests at each key pose and when it moves between them.
// Each part has its own small offset per key (feet lead, hands follow), so parts stop at slightly
// different times, as real dancers do.
#pragma once

#include <vector>

#include "core/demo/choreography.h"

namespace kosei {

// Where a part is at one instant: moving from key `from` to key `from + 1`, `tau` of the way
// through that movement in normalised time (0 while resting at `from`, 1 resting at the last key).
struct DemoPhase {
  int from = 0;
  double tau = 0.0;
};

struct DemoTimeline {
  // Per key: when the part arrives at the pose and when it leaves it (seconds, own clock).
  // arrive[0] == 0 and depart.back() == the performance's duration.
  std::vector<double> arrive, depart;

  int key_count() const { return static_cast<int>(arrive.size()); }
  // The phase at time t (clamped to the performance).
  DemoPhase phase(double t) const;
  // The part's stop time at key k: 0 for the first, the duration for the last, otherwise the
  // middle of its rest at the key (the arrival itself when it does not rest).
  double stop_time(int k) const;
};

// The timeline of a part given the keys (at least two, times increasing, the first at 0 and the
// last at the duration) and the part's offset from each key's time (seconds, one per key). A key
// with hold h is rested from time + offset - h/2 to time + offset + h/2 (from 0 to h at the first
// key, from the end minus h to the end at the last).
DemoTimeline make_demo_timeline(const std::vector<DemoKeyPose>& keys,
                                const std::vector<double>& offsets);

}  // namespace kosei

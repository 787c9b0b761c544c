// Long performances for the scale benchmarks, built in memory from the shared 10 s salsa takes:
// each take repeated end to end, every repetition resampled at a slightly different speed so that
// the two performers drift against each other and the pair is not trivially periodic.
#pragma once

#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/model/motion.h"

namespace kosei::bench {

// The shared data folder (../shared/data next to the repository).
std::string shared_data(const std::string& relative);

// `take` repeated until `frames` frames at its own rate: repetition r is played at speed
// 1 / (1 + 0.03 sin(0.9 r + phase)) (resampled, so 3% slower or faster), its root translation
// shifted horizontally (x, z: BVH is y-up) to continue where the previous repetition ended, and
// the result cut to exactly `frames` frames. Preconditions: take valid with >= 2 frames,
// frames >= 2.
Motion long_performance(const Motion& take, int frames, double phase);

// `take` played at a constant speed so that it lasts `frames` frames at its own rate (resampled:
// 1,690 frames from the 1,197-frame salsa take is 1200/1690 of its tempo). Preconditions: take
// valid with >= 2 frames, frames >= 2.
Motion tempo_scaled(const Motion& take, int frames);

// The salsa pair (60_10 lead, 61_10 follower) each played at the tempo that gives `frames`
// frames (tempo_scaled()), named like the source files. Errors: a file that cannot be read.
Result<std::vector<NamedMotion>> slow_salsa_pair(int frames);

// The salsa pair (60_10 lead, 61_10 follower) lengthened to `frames` frames each with different
// phases, named like the source files. Errors: a file that cannot be read.
Result<std::vector<NamedMotion>> long_salsa_pair(int frames);

// The process's peak resident set (VmHWM) in MiB, and a reset of that peak to the current
// resident set (Linux clear_refs; returns false when not permitted, then the peak is the
// process's since start).
double peak_rss_mib();
bool reset_peak_rss();

}  // namespace kosei::bench

// The built-in demo pair: two synthetic performers dancing one choreography, generated
// deterministically (kosei cannot ship third-party motion capture). Key poses are joined by
// minimum-jerk movements, so each movement has the bell-shaped speed profile the paper relies on.
// The two performers differ as the paper describes: body proportions, stop times, stop poses and
// style inside segments, plus mocap-like noise and a different start position and facing.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/demo/choreography.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// Ground truth kept by the generator for tests of the analysis.
struct DemoTruth {
  // Stop frames (segment boundaries) of each body part, indexed by static_cast<int>(BodyPart);
  // increasing frame indices into the performer's own motion, including the first and last
  // frame. Waist/chest/head carry the whole-body key times.
  std::array<std::vector<int>, kBodyPartCount> stop_frames;
  // The key-pose times (seconds) shared by all parts for this performer.
  std::vector<double> key_times;
};

struct DemoPerformer {
  std::string name;  // "performer-a", "performer-b"
  Motion motion;
  DemoTruth truth;
};

struct DemoOptions {
  std::uint64_t seed = 20261214;
  double fps = 120.0;
  double noise_mm = 2.0;  // standard deviation of marker-like noise in millimetres (0 = none)
  // Performer A's key poses (B is derived from them); empty = the built-in demo_choreography().
  // Otherwise a choreography parse_demo_choreography() accepts (choreography_file.h).
  std::vector<DemoKeyPose> choreography;
};

// Generates both performers. Same options, same output, bit for bit. The skeleton has CMU-like
// names (Hips, LowerBack, Spine, ..., LeftHand, RightFoot, ...), is in metres with Y up.
std::array<DemoPerformer, 2> generate_demo_pair(const DemoOptions& options = {});

}  // namespace kosei

#include "core/demo/demo.h"

#include <cmath>

#include "core/base/demo_random.h"
#include "core/demo/choreography.h"
#include "core/demo/noise.h"
#include "core/demo/performer.h"
#include "core/demo/synthesis.h"

namespace kosei {
namespace {

constexpr std::uint64_t kNoiseStream = 100;  // + performer index; see performer.cpp

DemoPerformer make_performer(const DemoPerformerSpec& spec, const DemoOptions& options, double fps,
                             std::uint64_t noise_seed) {
  DemoPerformer p;
  p.name = spec.name;
  p.motion = generate_demo_motion(spec, fps);
  p.truth = demo_truth(spec, fps, p.motion.frame_count);
  add_demo_noise(p.motion, options.noise_mm, noise_seed);
  return p;
}

}  // namespace

// A non-positive or non-finite fps falls back to the default 120; negative noise means none.
std::array<DemoPerformer, 2> generate_demo_pair(const DemoOptions& options) {
  const double fps =
      std::isfinite(options.fps) && options.fps > 0.0 ? options.fps : DemoOptions{}.fps;
  const std::vector<DemoKeyPose> choreography =
      options.choreography.empty() ? demo_choreography() : options.choreography;
  const DemoPerformerSpec specs[2] = {demo_performer_a(choreography, options.seed, fps),
                                      demo_performer_b(choreography, options.seed, fps)};
  std::array<DemoPerformer, 2> out;
  for (int i = 0; i < 2; ++i)
    out[i] =
        make_performer(specs[i], options, fps, demo_stream_seed(options.seed, kNoiseStream + i));
  return out;
}

}  // namespace kosei

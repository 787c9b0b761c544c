// Foot clean-up timings (foot_cleanup.h, blend_cleanup.h) on the salsa pair (performer 1
// mirrored, about 1,200 frames at 120 Hz) and the demo pair: detecting the performers' contacts
// (once per analysis), the blend's contacts plus the full clean-up (after every ratio change), and
// the clean-up of a 1 s frame range (what a viewer showing a few frames around the playhead needs).
#include <benchmark/benchmark.h>

#include "bench/long_performance.h"
#include "core/contacts/blend_cleanup.h"
#include "core/demo/demo.h"
#include "core/formats/bvh.h"

namespace kosei::bench {
namespace {

// The analysis of a pair, its blend at an equal mix, and the performers' contacts.
struct Blend {
  Analysis analysis;
  std::vector<GroundContacts> contacts;
};

const Blend& pair_blend(bool salsa) {
  static const auto make = [](bool s) {
    std::vector<NamedMotion> in;
    AnalysisOptions o;
    if (s) {
      for (const char* f : {"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"})
        in.push_back({f, load_bvh(shared_data(f)).value()});
      o.mirrored = {1};
    } else {
      auto pair = generate_demo_pair();
      in = {{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}};
    }
    Blend b{analyse(std::move(in), o).value(), {}};
    b.contacts = performer_contacts(b.analysis).value();
    return b;
  };
  static const Blend salsa_blend = make(true);
  static const Blend demo_blend = make(false);
  return salsa ? salsa_blend : demo_blend;
}

// Argument: 1 = salsa, 0 = demo.
void BM_PerformerContacts(benchmark::State& state) {
  const Blend& b = pair_blend(state.range(0) == 1);
  for (auto _ : state) benchmark::DoNotOptimize(performer_contacts(b.analysis));
}
BENCHMARK(BM_PerformerContacts)->ArgName("salsa")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// The blend's contacts and the full clean-up. Argument as above.
void BM_CleanBlend(benchmark::State& state) {
  const Blend& b = pair_blend(state.range(0) == 1);
  const Synthesiser s =
      Synthesiser::create(b.analysis,
                          uniform_ratios(ratio_shape(b.analysis).value(), 0.5, 0.5, 0.5))
          .value();
  int changed = 0;
  for (auto _ : state) {
    auto c = clean_blend(b.analysis, s, b.contacts);
    changed = c->stats.frames_changed;
  }
  state.counters["frames"] = s.motion().frame_count;
  state.counters["changed"] = changed;
}
BENCHMARK(BM_CleanBlend)->ArgName("salsa")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// Only the clean-up of one second in the middle (contacts of the blend computed once).
void BM_CleanRange(benchmark::State& state) {
  const Blend& b = pair_blend(state.range(0) == 1);
  const Synthesiser s =
      Synthesiser::create(b.analysis,
                          uniform_ratios(ratio_shape(b.analysis).value(), 0.5, 0.5, 0.5))
          .value();
  const GroundContacts contacts = blend_contacts(b.analysis, s, b.contacts).value();
  const BodyMap& map = b.analysis.performers[b.analysis.reference].map;
  CleanupOptions o;
  o.first_frame = s.motion().frame_count / 2;
  o.last_frame = o.first_frame + static_cast<int>(s.motion().fps()) - 1;
  for (auto _ : state) {
    Motion m = s.motion();
    benchmark::DoNotOptimize(clean_foot_contacts(m, map, contacts, o));
  }
}
BENCHMARK(BM_CleanRange)->ArgName("salsa")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kosei::bench

// Foot clean-up of blends (foot_cleanup.h, blend_cleanup.h) on the demo pair, the salsa pair
// (follower mirrored) and two Bandai walks (bones along local X), at ratios 0.25, 0.5 and 0.75.
#include "core/contacts/foot_cleanup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "core/contacts/blend_cleanup.h"
#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

// An analysis and its performers' contacts, made once per process.
struct Case {
  Analysis analysis;
  std::vector<GroundContacts> contacts;
};

const Case& analysed(const std::string& name) {
  static std::map<std::string, Case> cases;
  if (auto it = cases.find(name); it != cases.end()) return it->second;
  std::vector<NamedMotion> in;
  AnalysisOptions o;
  if (name == "demo") {
    const auto& pair = testing::cached_demo_pair();
    in = {{pair[0].name, pair[0].motion}, {pair[1].name, pair[1].motion}};
  } else {
    const std::vector<std::string> files =
        name == "salsa"
            ? std::vector<std::string>{"cmu-salsa/60_10_scaled.bvh", "cmu-salsa/61_10_scaled.bvh"}
            : std::vector<std::string>{"bandai-styles/dataset-2_walk_normal_001.bvh",
                                       "bandai-styles/dataset-2_walk_feminine_001.bvh"};
    for (const std::string& f : files) in.push_back({f, load_bvh(testing::shared_data(f)).value()});
    if (name == "salsa") o.mirrored = {1};
  }
  Case c{analyse(std::move(in), o).value(), {}};
  c.contacts = performer_contacts(c.analysis).value();
  return cases.emplace(name, std::move(c)).first->second;
}

// Skips (or fails in CI) when a case's data is missing.
#define REQUIRE_CASE(name)                                                                     \
  do {                                                                                         \
    if (std::string(name) == "salsa")                                                          \
      KOSEI_REQUIRE_FILE(testing::shared_data("cmu-salsa/60_10_scaled.bvh"));                  \
    if (std::string(name) == "bandai")                                                         \
      KOSEI_REQUIRE_FILE(testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh")); \
  } while (0)

Synthesiser blend_at(const Case& c, double r) {
  return Synthesiser::create(c.analysis, uniform_ratios(ratio_shape(c.analysis).value(), r, r, r))
      .value();
}

// The knee's bend (angle between the thigh and shin directions) of leg `side` per frame.
std::vector<double> knee_bend(const Motion& m, const BodyMap& map, int side) {
  const auto& chain =
      map.chains[static_cast<size_t>(side == 0 ? BodyPart::LeftFoot : BodyPart::RightFoot)];
  const int hip = chain[chain.size() - 3], knee = chain[chain.size() - 2], ankle = chain.back();
  std::vector<double> out;
  for (int f = 0; f < m.frame_count; ++f) {
    const auto p = world_positions(m, f);
    const Vec3 u = p[knee] - p[hip], v = p[ankle] - p[knee];
    out.push_back(std::atan2(u.cross(v).norm(), u.dot(v)));
  }
  return out;
}

double max_step(const std::vector<double>& v) {
  double m = 0.0;
  for (size_t i = 1; i < v.size(); ++i) m = std::max(m, std::abs(v[i] - v[i - 1]));
  return m;
}

// True when frame f is within `window` frames of some contact of either foot.
bool near_contact(const GroundContacts& c, int f, int window) {
  for (const FootContacts& foot : c.feet)
    for (const ContactInterval& i : foot.intervals)
      if (f >= i.first - window && f <= i.last + window) return true;
  return false;
}

// Frame f of a and b are the same, bit for bit.
bool same_frame(const Motion& a, const Motion& b, int f) {
  if (!(a.root_positions[f] == b.root_positions[f])) return false;
  for (int j = 0; j < a.joint_count(); ++j)
    if (a.rotation(f, j).coeffs() != b.rotation(f, j).coeffs()) return false;
  return true;
}

void check_case(const std::string& name) {
  const Case& c = analysed(name);
  const BodyMap& map = c.analysis.performers[c.analysis.reference].map;
  for (double r : {0.25, 0.5, 0.75}) {
    SCOPED_TRACE(name + " at " + std::to_string(r));
    const Synthesiser s = blend_at(c, r);
    auto cleaned = clean_blend(c.analysis, s, c.contacts);
    ASSERT_TRUE(cleaned.ok()) << cleaned.error().what();
    const BlendContactReport rep = blend_contact_report(c.analysis, s, c.contacts, *cleaned);
    ASSERT_FALSE(cleaned->contacts.feet[0].intervals.empty());
    ASSERT_FALSE(cleaned->contacts.feet[1].intervals.empty());
    // Sliding: the cleaned blend slides no more than either input, and less than the raw blend.
    for (const ContactMetrics& in : rep.inputs)
      EXPECT_LE(rep.cleaned.sliding_cm_per_s, in.sliding_cm_per_s);
    EXPECT_LT(rep.cleaned.sliding_cm_per_s, rep.raw.sliding_cm_per_s);
    // The pin cancels the contact point's travel; what remains comes from the metric's smoothing
    // across heel-to-toe changes of the contact point.
    EXPECT_LT(rep.cleaned.sliding_cm_per_s, 0.25 * rep.raw.sliding_cm_per_s);
    std::printf("%s r=%.2f sliding cm/s: inputs %.3f %.3f raw %.3f cleaned %.3f\n", name.c_str(), r,
                rep.inputs[0].sliding_cm_per_s, rep.inputs[1].sliding_cm_per_s,
                rep.raw.sliding_cm_per_s, rep.cleaned.sliding_cm_per_s);
    // Every pinned ankle reaches its target (the root comes down where a leg cannot).
    EXPECT_LT(cleaned->stats.max_target_error * rep.cleaned.cm_per_unit, 1e-9);
    // Outside contacts and their windows, nothing changes.
    const Motion& raw = s.motion();
    const int window = static_cast<int>(std::lround(CleanupOptions{}.window_s * raw.fps()));
    int untouched = 0;
    for (int f = 0; f < raw.frame_count; ++f) {
      if (near_contact(cleaned->contacts, f, window)) continue;
      ++untouched;
      EXPECT_TRUE(same_frame(raw, cleaned->motion, f)) << "frame " << f;
    }
    EXPECT_EQ(cleaned->stats.frames_changed + untouched, raw.frame_count);
    // No knee pops: every frame-to-frame change of the cleaned knee bend is at most the raw
    // blend's largest change plus 10 degrees (at 120 Hz; 4x that at 30 Hz: pinning a foot that
    // still moves at 3 m/s in the blend bends the knee fast, but continuously), except where the
    // raw blend itself jumps: its ankle moving faster than 4 standing heights per second (the
    // salsa blend has such a glitch near frame 310, its shin moving 7-15 cm in one frame; a pinned
    // foot then has to absorb it at the knee).
    const double allowed = deg_to_rad(10.0) * 120.0 / raw.fps();
    const double glitch = 4.0 * cleaned->contacts.height * raw.frame_time;
    for (int side = 0; side < 2; ++side) {
      const std::vector<double> before = knee_bend(raw, map, side);
      const std::vector<double> after = knee_bend(cleaned->motion, map, side);
      const FootPoint ankle = cleaned->contacts.feet[side].heel;
      const std::vector<Vec3> track = foot_point_track(raw, ankle);
      for (int f = 1; f < raw.frame_count; ++f) {
        if ((track[f] - track[f - 1]).norm() > glitch) continue;
        EXPECT_LE(std::abs(after[f] - after[f - 1]), max_step(before) + allowed)
            << "side " << side << " frame " << f;
      }
    }
  }
}

TEST(FootCleanup, DemoPair) {
  check_case("demo");
}

TEST(FootCleanup, SalsaPairMirrored) {
  REQUIRE_CASE("salsa");
  check_case("salsa");
}

TEST(FootCleanup, BandaiWalks) {
  REQUIRE_CASE("bandai");
  check_case("bandai");
}

TEST(FootCleanup, FrameRangeGivesTheSameFrames) {
  const Case& c = analysed("demo");
  const Synthesiser s = blend_at(c, 0.5);
  auto contacts = blend_contacts(c.analysis, s, c.contacts);
  ASSERT_TRUE(contacts.ok());
  const BodyMap& map = c.analysis.performers[c.analysis.reference].map;
  Motion full = s.motion();
  ASSERT_TRUE(clean_foot_contacts(full, map, *contacts).ok());
  CleanupOptions o;
  o.first_frame = s.motion().frame_count / 3;
  o.last_frame = o.first_frame + 100;
  Motion part = s.motion();
  ASSERT_TRUE(clean_foot_contacts(part, map, *contacts, o).ok());
  for (int f = 0; f < part.frame_count; ++f) {
    const bool inside = f >= o.first_frame && f <= o.last_frame;
    EXPECT_TRUE(same_frame(part, inside ? full : s.motion(), f)) << "frame " << f;
  }
}

// The strength fades the whole clean-up: 0 changes nothing, 1 is the clean-up without it, and in
// between every changed frame moves part of the way, continuously in the strength.
TEST(FootCleanup, StrengthFadesTheCleanUpContinuously) {
  const Case& c = analysed("demo");
  const Synthesiser s = blend_at(c, 0.5);
  auto contacts = blend_contacts(c.analysis, s, c.contacts);
  ASSERT_TRUE(contacts.ok());
  const BodyMap& map = c.analysis.performers[c.analysis.reference].map;
  const Motion& raw = s.motion();
  auto cleaned_at = [&](double strength) {
    Motion m = raw;
    CleanupOptions o;
    o.strength = strength;
    EXPECT_TRUE(clean_foot_contacts(m, map, *contacts, o).ok());
    return m;
  };
  auto largest_move = [&](const Motion& a, const Motion& b) {
    double d = 0.0;
    for (int f = 0; f < a.frame_count; ++f) {
      const auto pa = world_positions(a, f), pb = world_positions(b, f);
      for (size_t j = 0; j < pa.size(); ++j) d = std::max(d, (pa[j] - pb[j]).norm());
    }
    return d;
  };
  const Motion none = cleaned_at(0.0), whole = cleaned_at(1.0), half = cleaned_at(0.5);
  Motion plain = raw;
  ASSERT_TRUE(clean_foot_contacts(plain, map, *contacts).ok());
  for (int f = 0; f < raw.frame_count; ++f) {
    EXPECT_TRUE(same_frame(none, raw, f)) << "frame " << f;
    EXPECT_TRUE(same_frame(whole, plain, f)) << "frame " << f;
    // The root comes down half as far; unchanged frames stay unchanged.
    EXPECT_NEAR(half.root_positions[f].y() - raw.root_positions[f].y(),
                0.5 * (whole.root_positions[f].y() - raw.root_positions[f].y()), 1e-12);
    if (same_frame(whole, raw, f)) {
      EXPECT_TRUE(same_frame(half, raw, f)) << "frame " << f;
    }
  }
  const double full = largest_move(raw, whole);
  ASSERT_GT(full, 0.0);
  EXPECT_GT(largest_move(raw, half), 0.4 * full);
  EXPECT_LT(largest_move(raw, half), 0.6 * full);
  // Continuous at 0 (no jump where the first correction appears) and at 1.
  EXPECT_LT(largest_move(raw, cleaned_at(1e-6)), 2e-6 * full);
  EXPECT_LT(largest_move(whole, cleaned_at(1.0 - 1e-6)), 2e-6 * full);
  // Out of range.
  Motion m = raw;
  CleanupOptions bad;
  bad.strength = 1.5;
  EXPECT_FALSE(clean_foot_contacts(m, map, *contacts, bad).ok());
}

TEST(FootCleanup, RootComesDownWhenTheLegCannotReach) {
  // The demo's performer A with its contacts' ground levels 25 cm below where the feet are: the
  // legs cannot reach that far down, so the root is lowered, and only near the contacts.
  const Case& c = analysed("demo");
  const PerformerAnalysis& a = c.analysis.performers[0];
  GroundContacts sunk = c.contacts[0];
  for (FootContacts& f : sunk.feet) {
    f.heel.ground -= 0.25;
    if (f.toe.valid()) f.toe.ground -= 0.25;
  }
  Motion m = a.motion;
  auto stats = clean_foot_contacts(m, a.map, sunk);
  ASSERT_TRUE(stats.ok()) << stats.error().what();
  EXPECT_GT(stats->root_lowered_frames, 0);
  EXPECT_GT(stats->max_root_drop, 0.1);
  EXPECT_LT(stats->max_target_error, 1e-9);
  const int window = static_cast<int>(std::lround(CleanupOptions{}.window_s * m.fps()));
  for (int f = 0; f < m.frame_count; ++f)
    if (!near_contact(sunk, f, window)) {
      EXPECT_TRUE(same_frame(m, a.motion, f)) << f;
    }
  // The feet stay pinned on the sunk ground.
  EXPECT_LT(measure_contacts(m, sunk).sliding_cm_per_s,
            0.25 * measure_contacts(a.motion, sunk).sliding_cm_per_s);
}

TEST(FootCleanup, RejectsBadInput) {
  const Case& c = analysed("demo");
  const PerformerAnalysis& a = c.analysis.performers[0];
  Motion m = a.motion;
  CleanupOptions o;
  o.last_frame = m.frame_count;
  EXPECT_FALSE(clean_foot_contacts(m, a.map, c.contacts[0], o).ok());
  GroundContacts shorter = c.contacts[0];
  shorter.feet[0].planted.pop_back();
  EXPECT_FALSE(clean_foot_contacts(m, a.map, shorter).ok());
}

}  // namespace
}  // namespace kosei

#include "core/contacts/ground_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/model/motion_height.h"

namespace kosei {
namespace {

// A figure whose left foot steps forward four times (stance 0.5 s, swing 0.35 s, lifting 12 cm)
// and whose right foot stays planted, `scale` file units per metre, at `fps`, with Gaussian noise
// of `noise_mm` on the stepping foot. The true contacts are the stance phases.
struct SteppingFigure {
  Motion motion;
  std::vector<ContactInterval> truth;  // left foot, frames
};

constexpr double kStance = 0.5, kSwing = 0.35;
constexpr int kSteps = 4;

// The stepping foot's position (metres) at time t.
Vec3 stepping_foot(double t) {
  const double cycle = kStance + kSwing;
  const int step = std::min(kSteps, static_cast<int>(std::floor(t / cycle)));
  const double in_cycle = t - step * cycle;
  double x = 0.6 * step, y = 0.0;
  if (step < kSteps && in_cycle > kStance) {
    const double u = (in_cycle - kStance) / kSwing;
    x += 0.6 * u * u * (3.0 - 2.0 * u);
    y = 0.12 * std::sin(kPi * u);
  }
  return Vec3(x, 0.08 + y, 0.0);
}

SteppingFigure stepping_figure(double fps, double scale, double noise_mm, double lift = 0.0) {
  Skeleton s;
  s.add_joint("Hips", -1, Vec3(0, 1, 0) * scale, {});
  s.add_joint("Head", 0, Vec3(0, 0.7, 0) * scale, {});
  const int left = s.add_joint("LeftFoot", 0, Vec3(0.1, -0.92, 0) * scale, {});
  s.add_joint("LeftToeBase", left, Vec3(0, -0.05, 0.12) * scale, {});
  const int right = s.add_joint("RightFoot", 0, Vec3(-0.1, -0.92, 0) * scale, {});
  s.add_joint("RightToeBase", right, Vec3(0, -0.05, 0.12) * scale, {});
  SteppingFigure out;
  Motion& m = out.motion;
  m.skeleton = s;
  m.frame_time = 1.0 / fps;
  const double duration = kSteps * (kStance + kSwing) + kStance;
  m.resize(static_cast<int>(std::lround(duration * fps)) + 1, true);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noise_mm * 1e-3);
  for (int f = 0; f < m.frame_count; ++f) {
    m.root_positions[f] = Vec3(0, 1 + lift, 0) * scale;
    const Vec3 foot = stepping_foot(f * m.frame_time) + Vec3(noise(rng), noise(rng), noise(rng));
    m.translations[static_cast<size_t>(f) * m.joint_count() + left] =
        (Vec3(0.1, 0, 0) + foot - Vec3(0, 1, 0)) * scale;
  }
  for (int step = 0; step <= kSteps; ++step) {
    const double t0 = step * (kStance + kSwing);
    const int first = static_cast<int>(std::ceil(t0 * fps - 1e-9));
    const int last = step < kSteps ? static_cast<int>(std::floor((t0 + kStance) * fps + 1e-9))
                                   : m.frame_count - 1;
    out.truth.push_back({first, last});
  }
  return out;
}

GroundContacts detect(const Motion& m) {
  auto c = detect_ground_contacts(m, find_body_map(m.skeleton));
  EXPECT_TRUE(c.ok()) << c.error().what();
  return c.ok() ? *c : GroundContacts{};
}

// Every detected interval within `tolerance` frames of its true one, same count.
void expect_intervals_near(const std::vector<ContactInterval>& got,
                           const std::vector<ContactInterval>& truth, int tolerance) {
  ASSERT_EQ(got.size(), truth.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].first, truth[i].first, tolerance) << "contact " << i;
    EXPECT_NEAR(got[i].last, truth[i].last, tolerance) << "contact " << i;
  }
}

TEST(GroundContact, SteppingFootIsRecovered) {
  const SteppingFigure fig = stepping_figure(120.0, 1.0, 0.0);
  const GroundContacts c = detect(fig.motion);
  // The lowest points are the toes, 3 cm above the origin, in every frame of the planted foot.
  EXPECT_NEAR(c.floor, 0.03, 1e-12);
  EXPECT_NEAR(c.feet[0].heel.ground, 0.08, 1e-12);
  EXPECT_TRUE(c.feet[0].toe.valid());
  EXPECT_FALSE(c.feet[0].toe.end_site);
  // Contact edges within 2 frames (17 ms) of the true landing and lift-off: the foot is still
  // below 3% of the standing height and slower than 0.15 heights/s there.
  expect_intervals_near(c.feet[0].intervals, fig.truth, 2);
  // The standing foot is planted throughout.
  ASSERT_EQ(c.feet[1].intervals.size(), 1u);
  EXPECT_EQ(c.feet[1].intervals[0], (ContactInterval{0, fig.motion.frame_count - 1}));
  EXPECT_EQ(contact_intervals(c.feet[0].planted), c.feet[0].intervals);
}

TEST(GroundContact, NoiseDoesNotMakeContactsFlicker) {
  const SteppingFigure clean = stepping_figure(120.0, 1.0, 0.0);
  const SteppingFigure noisy = stepping_figure(120.0, 1.0, 3.0);
  // 3 mm of noise per axis and frame: the same five contacts, each edge within 25 ms.
  expect_intervals_near(detect(noisy.motion).feet[0].intervals,
                        detect(clean.motion).feet[0].intervals, 3);
}

TEST(GroundContact, CentimetresGiveTheSameContacts) {
  const GroundContacts m = detect(stepping_figure(120.0, 1.0, 2.0).motion);
  const GroundContacts cm = detect(stepping_figure(120.0, 100.0, 2.0).motion);
  EXPECT_NEAR(cm.floor, 100.0 * m.floor, 1e-9);
  EXPECT_NEAR(cm.height, 100.0 * m.height, 1e-9);
  for (int side = 0; side < 2; ++side) EXPECT_EQ(cm.feet[side].planted, m.feet[side].planted);
}

TEST(GroundContact, ThirtyHertzGivesTheSameContactsInTime) {
  const GroundContacts hi = detect(stepping_figure(120.0, 1.0, 0.0).motion);
  const GroundContacts lo = detect(stepping_figure(30.0, 1.0, 0.0).motion);
  const auto& a = hi.feet[0].intervals;
  const auto& b = lo.feet[0].intervals;
  ASSERT_EQ(a.size(), b.size());
  // Within two frames at 30 Hz.
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].first / 120.0, b[i].first / 30.0, 2.0 / 30.0) << i;
    EXPECT_NEAR(a[i].last / 120.0, b[i].last / 30.0, 2.0 / 30.0) << i;
  }
}

TEST(GroundContact, FloorFollowsAnOffset) {
  const GroundContacts base = detect(stepping_figure(120.0, 1.0, 2.0).motion);
  const GroundContacts raised = detect(stepping_figure(120.0, 1.0, 2.0, 0.25).motion);
  EXPECT_NEAR(raised.floor, base.floor + 0.25, 1e-12);
  EXPECT_NEAR(raised.feet[0].heel.ground, base.feet[0].heel.ground + 0.25, 1e-12);
  for (int side = 0; side < 2; ++side)
    EXPECT_EQ(raised.feet[side].planted, base.feet[side].planted);
}

TEST(GroundContact, FloorIgnoresAFewGlitchedFrames) {
  SteppingFigure fig = stepping_figure(120.0, 1.0, 0.0);
  Motion& m = fig.motion;
  // Three frames with the whole figure a metre below the floor.
  for (int f : {10, 200, 300}) m.root_positions[f].y() -= 1.0;
  EXPECT_NEAR(detect(m).floor, 0.03, 1e-12);
}

TEST(GroundContact, HysteresisHoldsBetweenThresholds) {
  // Enter below 1, exit above 2: the dip to 0.5 enters, 1.5 holds, 2.5 leaves, 1.5 stays out.
  const std::vector<double> h = {3, 0.5, 1.5, 1.5, 2.5, 1.5, 0.5};
  const std::vector<double> v(h.size(), 0.0);
  EXPECT_EQ(planted_flags(h, v, 1.0, 2.0, 1.0, 2.0),
            (std::vector<std::uint8_t>{0, 1, 1, 1, 0, 0, 1}));
  const std::vector<double> fast = {0, 0, 1.5, 2.5, 0, 0, 0};
  EXPECT_EQ(planted_flags(std::vector<double>(7, 0.0), fast, 1.0, 2.0, 1.0, 2.0),
            (std::vector<std::uint8_t>{1, 1, 1, 0, 1, 1, 1}));
}

TEST(GroundContact, CleaningFillsGapsAndDropsShortRuns) {
  std::vector<std::uint8_t> f = {1, 1, 1, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 1, 1};
  clean_contact_flags(f, 2, 3);
  // The one-frame gap is filled; the lone frame at 9 is dropped.
  EXPECT_EQ(f, (std::vector<std::uint8_t>{1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(contact_intervals(f), (std::vector<ContactInterval>{{0, 5}, {14, 17}}));
}

TEST(GroundContact, FootWithoutToeUsesItsEndSite) {
  Skeleton s;
  s.add_joint("Hips", -1, Vec3(0, 1, 0), {});
  const int foot = s.add_joint("LeftFoot", 0, Vec3(0.1, -0.9, 0), {});
  s.end_sites[foot] = Vec3(0, -0.05, 0.1);
  s.add_joint("RightFoot", 0, Vec3(-0.1, -0.9, 0), {});
  auto p = foot_points(s, find_body_map(s), BodyPart::LeftFoot);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ((*p)[1].joint, foot);
  EXPECT_TRUE((*p)[1].end_site);
  auto q = foot_points(s, find_body_map(s), BodyPart::RightFoot);
  ASSERT_TRUE(q.ok());
  EXPECT_FALSE((*q)[1].valid());
}

TEST(GroundContact, RejectsBadOptions) {
  ContactOptions o;
  o.exit_height = 0.5 * o.enter_height;
  EXPECT_FALSE(problem_of(validate_contact_options(o)).empty());
  const SteppingFigure fig = stepping_figure(30.0, 1.0, 0.0);
  EXPECT_FALSE(detect_ground_contacts(fig.motion, find_body_map(fig.motion.skeleton), o).ok());
  EXPECT_TRUE(problem_of(validate_contact_options({})).empty());
}

}  // namespace
}  // namespace kosei

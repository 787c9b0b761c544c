#include "app/scene/actor_contacts.h"

#include <algorithm>
#include <cmath>

#include "app/editor/actors.h"
#include "app/scene/layout.h"
#include "core/analysis/analysis.h"

namespace kosei {

namespace {

// The index of `actor` among the performers, or -1 (the blend actor).
int performer_index(const AppState& state, const Performer& actor) {
  const auto k = &actor - state.performers.data();
  return k >= 0 && k < static_cast<long>(state.performers.size()) ? static_cast<int>(k) : -1;
}

int nearest_frame(double x, int frame_count) {
  const auto f = static_cast<long long>(std::llround(x));
  return static_cast<int>(std::clamp<long long>(f, 0, frame_count - 1));
}

std::vector<ContactSpan> spans(const std::vector<ContactInterval>& intervals, double frame_time) {
  std::vector<ContactSpan> out;
  for (const ContactInterval& c : intervals)
    out.push_back({c.first * frame_time, c.last * frame_time});
  return out;
}

// The world position of `point` posed by `world`; false when it is not a joint of `skeleton`.
bool point_position(const Skeleton& skeleton, std::span<const Transform> world,
                    const FootPoint& point, Vec3& out) {
  if (!point.valid() || point.joint >= static_cast<int>(world.size()) ||
      point.joint >= skeleton.joint_count())
    return false;
  const Transform& t = world[static_cast<size_t>(point.joint)];
  const auto& site = skeleton.end_sites[static_cast<size_t>(point.joint)];
  out = point.end_site && site ? Vec3(t.translation + t.rotation * *site) : t.translation;
  return true;
}

}  // namespace

const GroundContacts* actor_contacts(const AppState& state, const Performer& actor) {
  if (!state.blend.ready()) return nullptr;
  if (&actor == &state.blend_actor) return state.blend.contacts();
  const int k = performer_index(state, actor);
  const std::vector<GroundContacts>& all = state.blend.performer_contacts();
  if (k < 0 || all.size() != state.performers.size()) return nullptr;
  return &all[static_cast<size_t>(k)];
}

int contact_frame_now(const AppState& state, const Performer& actor) {
  const GroundContacts* contacts = actor_contacts(state, actor);
  if (contacts == nullptr || contacts->feet[0].planted.empty()) return -1;
  const int n = static_cast<int>(contacts->feet[0].planted.size());
  if (&actor == &state.blend_actor) return std::min(shown_frame(state, actor), n - 1);
  const double t = state.playback.time;
  if (playing_aligned(state)) {
    const double blend_frame = t / state.blend.motion().frame_time;
    return nearest_frame(state.blend.performer_frame(performer_index(state, actor), blend_frame),
                         n);
  }
  return nearest_frame(t * state.blend.analysis()->fps, n);
}

std::vector<std::uint8_t> aligned_planted(const BlendEditor& blend, int k, int side) {
  const std::vector<std::uint8_t>& own =
      blend.performer_contacts()[static_cast<size_t>(k)].feet[static_cast<size_t>(side)].planted;
  const int n = blend.motion().frame_count;
  std::vector<std::uint8_t> out(static_cast<size_t>(n), 0);
  if (own.empty()) return out;
  const int own_frames = static_cast<int>(own.size());
  for (int t = 0; t < n; ++t)
    out[static_cast<size_t>(t)] =
        own[static_cast<size_t>(nearest_frame(blend.performer_frame(k, t), own_frames))];
  return out;
}

std::array<std::vector<ContactSpan>, 2> contact_spans(const AppState& state,
                                                      const Performer& actor) {
  std::array<std::vector<ContactSpan>, 2> out;
  const GroundContacts* contacts = actor_contacts(state, actor);
  if (contacts == nullptr) return out;
  const double blend_frame_time = state.blend.motion().frame_time;
  const int k = performer_index(state, actor);
  for (int side = 0; side < 2; ++side) {
    const FootContacts& foot = contacts->feet[static_cast<size_t>(side)];
    if (k < 0)
      out[static_cast<size_t>(side)] = spans(foot.intervals, blend_frame_time);
    else if (playing_aligned(state))
      out[static_cast<size_t>(side)] =
          spans(contact_intervals(aligned_planted(state.blend, k, side)), blend_frame_time);
    else
      out[static_cast<size_t>(side)] = spans(foot.intervals, 1.0 / state.blend.analysis()->fps);
  }
  return out;
}

bool foot_marker_point(const Performer& actor, const GroundContacts& contacts, int side,
                       std::span<const Transform> world, float lift, glm::vec3& out) {
  const FootContacts& foot = contacts.feet[static_cast<size_t>(side)];
  const Skeleton& skeleton = actor.motion.skeleton;
  Vec3 heel, toe;
  if (!point_position(skeleton, world, foot.heel, heel)) return false;
  const Vec3 under =
      point_position(skeleton, world, foot.toe, toe) ? Vec3(0.5 * (heel + toe)) : heel;
  out = to_display(actor, under);
  out.y = lift;
  return true;
}

}  // namespace kosei

#include "app/editor/playback.h"

#include <algorithm>
#include <cmath>

#include "app/editor/actors.h"

namespace kosei {

namespace {

// As long as the longest motion, stepping by the smallest frame time.
PlaybackTimeline timeline_of(const std::vector<const Performer*>& shown) {
  PlaybackTimeline timeline;
  if (shown.empty()) return timeline;
  timeline.frame_time = shown.front()->motion.frame_time;
  for (const Performer* p : shown) {
    timeline.duration = std::max(timeline.duration, p->motion.duration());
    timeline.frame_time = std::min(timeline.frame_time, p->motion.frame_time);
  }
  timeline.frame_count =
      1 + static_cast<int>(std::llround(timeline.duration / timeline.frame_time));
  return timeline;
}

}  // namespace

PlaybackTimeline make_timeline(const std::vector<Performer>& performers) {
  std::vector<const Performer*> shown;
  for (const Performer& p : performers) shown.push_back(&p);
  return timeline_of(shown);
}

PlaybackTimeline make_timeline(const AppState& state) {
  if (playing_aligned(state)) return timeline_of({&state.blend_actor});
  return timeline_of(actors(state));
}

namespace {

// Brings `t` back onto the timeline; the loop period includes the last frame's own duration, so
// the last frame is shown as long as every other.
double wrap_time(const Playback& playback, const PlaybackTimeline& timeline, double t) {
  if (timeline.duration <= 0.0) return 0.0;
  const double period = timeline.duration + timeline.frame_time;
  if (playback.loop) {
    t = std::fmod(t, period);
    if (t < 0.0) t += period;
    return std::min(t, timeline.duration);
  }
  return std::clamp(t, 0.0, timeline.duration);
}

}  // namespace

void advance_playback(Playback& playback, const PlaybackTimeline& timeline, double seconds) {
  if (!playback.playing) return;
  const double t = playback.time + seconds * playback.speed;
  if (!playback.loop && t >= timeline.duration) {
    playback.time = timeline.duration;
    playback.playing = false;
    return;
  }
  playback.time = wrap_time(playback, timeline, t);
}

void step_playback(Playback& playback, const PlaybackTimeline& timeline, int frames) {
  playback.playing = false;
  const int current = timeline_frame(timeline, playback.time);
  int target = current + frames;
  if (playback.loop)
    target = ((target % timeline.frame_count) + timeline.frame_count) % timeline.frame_count;
  else
    target = std::clamp(target, 0, timeline.frame_count - 1);
  playback.time = std::min(target * timeline.frame_time, timeline.duration);
}

int frame_at(const Motion& motion, double t) {
  if (motion.frame_count <= 0) return 0;
  const auto f = static_cast<long long>(std::llround(t / motion.frame_time));
  return static_cast<int>(std::clamp<long long>(f, 0, motion.frame_count - 1));
}

int timeline_frame(const PlaybackTimeline& timeline, double t) {
  const auto f = static_cast<long long>(std::llround(t / timeline.frame_time));
  return static_cast<int>(std::clamp<long long>(f, 0, timeline.frame_count - 1));
}

}  // namespace kosei

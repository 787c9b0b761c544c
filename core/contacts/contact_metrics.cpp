#include "core/contacts/contact_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/base/length_unit.h"

namespace kosei {

namespace {

// The tracks of a foot's valid points and their ground levels.
struct FootTracks {
  std::vector<std::vector<Vec3>> tracks;
  std::vector<double> grounds;
};

FootTracks foot_tracks(const Motion& motion, const FootContacts& foot) {
  FootTracks out;
  for (const FootPoint* p : {&foot.heel, &foot.toe}) {
    if (!p->valid()) continue;
    out.tracks.push_back(foot_point_track(motion, *p));
    out.grounds.push_back(p->ground);
  }
  return out;
}

// The horizontal position of track[f] averaged over `half` frames either side within [lo, hi].
Vec3 smoothed(const std::vector<Vec3>& track, int f, int half, int lo, int hi) {
  const int a = std::max(lo, f - half), b = std::min(hi, f + half);
  Vec3 sum = Vec3::Zero();
  for (int g = a; g <= b; ++g) sum += track[g];
  Vec3 mean = sum / (b - a + 1);
  mean.y() = 0.0;
  return mean;
}

// Horizontal distance.
double horizontal(const Vec3& d) {
  return std::hypot(d.x(), d.z());
}

}  // namespace

ContactMetrics measure_contacts(const Motion& motion, const GroundContacts& contacts) {
  ContactMetrics m;
  m.cm_per_unit = guessed_cm_per_unit(contacts.height);
  std::vector<double> depth(static_cast<size_t>(motion.frame_count), 0.0);
  double travel = 0.0, time = 0.0;
  const int half = static_cast<int>(std::lround(0.5 * kSlidingSmoothing_s * motion.fps()));
  for (size_t side = 0; side < 2; ++side) {
    const FootContacts& foot = contacts.feet[side];
    const FootTracks t = foot_tracks(motion, foot);
    FootSliding& s = m.feet[side];
    for (const ContactInterval& c : foot.intervals) {
      for (int f = c.first; f < c.last; ++f) {
        double step = std::numeric_limits<double>::infinity();
        for (const std::vector<Vec3>& track : t.tracks)
          step = std::min(step, horizontal(smoothed(track, f + 1, half, c.first, c.last) -
                                           smoothed(track, f, half, c.first, c.last)));
        s.travel_cm += step * m.cm_per_unit;
      }
      s.contact_s += (c.last - c.first) * motion.frame_time;
    }
    s.cm_per_s = s.contact_s > 0.0 ? s.travel_cm / s.contact_s : 0.0;
    travel += s.travel_cm;
    time += s.contact_s;
    for (size_t i = 0; i < t.tracks.size(); ++i)
      for (int f = 0; f < motion.frame_count; ++f)
        depth[f] = std::max(depth[f], (t.grounds[i] - t.tracks[i][f].y()) * m.cm_per_unit);
  }
  m.sliding_cm_per_s = time > 0.0 ? travel / time : 0.0;
  int below = 0;
  for (double d : depth) {
    m.penetration_max_cm = std::max(m.penetration_max_cm, d);
    m.penetration_mean_cm += d / std::max(1, motion.frame_count);
    if (d > 1e-9) ++below;
  }
  m.penetration_share =
      motion.frame_count > 0 ? static_cast<double>(below) / motion.frame_count : 0.0;
  return m;
}

}  // namespace kosei

#include "core/contacts/ground_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/quantile.h"
#include "core/model/motion_height.h"

namespace kosei {

namespace {

// World positions of `points` in every frame: [frame][point].
std::vector<std::vector<Vec3>> point_tracks(const Motion& motion,
                                            const std::vector<FootPoint>& points) {
  std::vector<std::vector<Vec3>> out(points.size(),
                                     std::vector<Vec3>(static_cast<size_t>(motion.frame_count)));
  std::vector<Transform> xf;
  for (int f = 0; f < motion.frame_count; ++f) {
    world_transforms(motion, f, xf);
    for (size_t i = 0; i < points.size(); ++i) {
      const FootPoint& p = points[i];
      const Transform& t = xf[p.joint];
      const auto& site = motion.skeleton.end_sites[p.joint];
      out[i][f] = p.end_site && site ? Vec3(t.translation + t.rotation * *site) : t.translation;
    }
  }
  return out;
}

// Speed per frame of a track: the smaller of the displacements over `half` frames before and
// after the frame (fewer at the ends), per second. One-sided, so a foot is still on the frame it
// lands and on the last frame before it lifts.
std::vector<double> track_speed(const std::vector<Vec3>& track, int half, double frame_time) {
  const int n = static_cast<int>(track.size());
  std::vector<double> speed(track.size(), 0.0);
  for (int f = 0; f < n; ++f) {
    double v = std::numeric_limits<double>::infinity();
    for (int g : {std::max(0, f - half), std::min(n - 1, f + half)})
      if (g != f) v = std::min(v, (track[g] - track[f]).norm() / (std::abs(g - f) * frame_time));
    speed[f] = std::isfinite(v) ? v : 0.0;
  }
  return speed;
}

// Frames in `seconds` at `fps`, at least `least`.
int frames_in(double seconds, double fps, int least) {
  return std::max(least, static_cast<int>(std::lround(seconds * fps)));
}

}  // namespace

namespace {

// The first problem validate_contact_options() reports, empty when there is none.
std::string contact_options_problem(const ContactOptions& o) {
  const double values[] = {o.floor_percentile, o.enter_height,   o.exit_height, o.enter_speed,
                           o.exit_speed,       o.speed_window_s, o.min_gap_s,   o.min_duration_s};
  for (double v : values)
    if (!std::isfinite(v) || v < 0.0) return "contact options must be finite and non-negative";
  if (o.floor_percentile > 1.0) return "the floor percentile must be within [0, 1]";
  if (o.exit_height < o.enter_height) return "the exit height must not be below the enter height";
  if (o.exit_speed < o.enter_speed) return "the exit speed must not be below the enter speed";
  return {};
}

}  // namespace

Status validate_contact_options(const ContactOptions& o) {
  return status_from_problem(contact_options_problem(o));
}

std::vector<Vec3> foot_point_track(const Motion& motion, const FootPoint& point) {
  return point_tracks(motion, {point})[0];
}

Result<std::array<FootPoint, 2>> foot_points(const Skeleton& skeleton, const BodyMap& map,
                                             BodyPart foot) {
  const int heel = map.joint(foot);
  if (heel < 0 || heel >= skeleton.joint_count())
    return Error{"", 0, std::string("the body map has no ") + body_part_name(foot)};
  std::array<FootPoint, 2> out;
  out[0].joint = heel;
  const auto children = skeleton.children();
  if (!children[heel].empty()) {
    out[1].joint = children[heel].front();
  } else if (skeleton.end_sites[heel]) {
    out[1].joint = heel;
    out[1].end_site = true;
  }
  return out;
}

std::vector<ContactInterval> contact_intervals(const std::vector<std::uint8_t>& flags) {
  std::vector<ContactInterval> out;
  const int n = static_cast<int>(flags.size());
  for (int f = 0; f < n; ++f) {
    if (!flags[f]) continue;
    const int first = f;
    while (f + 1 < n && flags[f + 1]) ++f;
    out.push_back({first, f});
  }
  return out;
}

void clean_contact_flags(std::vector<std::uint8_t>& flags, int min_gap, int min_length) {
  const std::vector<ContactInterval> runs = contact_intervals(flags);
  for (size_t i = 0; i + 1 < runs.size(); ++i)
    if (runs[i + 1].first - runs[i].last - 1 < min_gap)
      std::fill(flags.begin() + runs[i].last + 1, flags.begin() + runs[i + 1].first, 1);
  for (const ContactInterval& r : contact_intervals(flags))
    if (r.last - r.first + 1 < min_length)
      std::fill(flags.begin() + r.first, flags.begin() + r.last + 1, 0);
}

std::vector<std::uint8_t> planted_flags(const std::vector<double>& height,
                                        const std::vector<double>& speed, double enter_height,
                                        double exit_height, double enter_speed, double exit_speed) {
  std::vector<std::uint8_t> out(height.size(), 0);
  bool planted = false;
  for (size_t f = 0; f < height.size(); ++f) {
    if (!planted && height[f] < enter_height && speed[f] < enter_speed) planted = true;
    if (planted && (height[f] > exit_height || speed[f] > exit_speed)) planted = false;
    out[f] = planted ? 1 : 0;
  }
  return out;
}

double estimate_floor(const Motion& motion, const std::vector<FootPoint>& points,
                      double percentile) {
  const auto tracks = point_tracks(motion, points);
  std::vector<double> lowest(static_cast<size_t>(motion.frame_count),
                             std::numeric_limits<double>::infinity());
  for (const auto& track : tracks)
    for (size_t f = 0; f < track.size(); ++f) lowest[f] = std::min(lowest[f], track[f].y());
  return quantile(std::move(lowest), percentile);
}

Result<GroundContacts> detect_ground_contacts(const Motion& motion, const BodyMap& map,
                                              const ContactOptions& options) {
  if (Status p = validate_contact_options(options); !p) return p.error();
  if (motion.frame_count < 1) return Error{"", 0, "contact detection needs a motion with frames"};
  GroundContacts out;
  out.height = motion_height(motion, map);
  out.fps = motion.fps();
  std::vector<FootPoint> points;
  for (int side = 0; side < 2; ++side) {
    const BodyPart part = side == 0 ? BodyPart::LeftFoot : BodyPart::RightFoot;
    auto fp = foot_points(motion.skeleton, map, part);
    if (!fp) return fp.error();
    out.feet[side].foot = part;
    out.feet[side].heel = (*fp)[0];
    out.feet[side].toe = (*fp)[1];
    for (const FootPoint& p : *fp)
      if (p.valid()) points.push_back(p);
  }
  const auto tracks = point_tracks(motion, points);
  std::vector<double> lowest(static_cast<size_t>(motion.frame_count),
                             std::numeric_limits<double>::infinity());
  for (const auto& track : tracks)
    for (size_t f = 0; f < track.size(); ++f) lowest[f] = std::min(lowest[f], track[f].y());
  out.floor = quantile(lowest, options.floor_percentile);

  const double h = out.height > 0.0 ? out.height : 1.0;
  const int half = frames_in(0.5 * options.speed_window_s, out.fps, 1);
  size_t track_index = 0;
  for (FootContacts& foot : out.feet) {
    foot.planted.assign(static_cast<size_t>(motion.frame_count), 0);
    for (FootPoint* p : {&foot.heel, &foot.toe}) {
      if (!p->valid()) continue;
      const std::vector<Vec3>& track = tracks[track_index++];
      std::vector<double> heights(track.size());
      for (size_t f = 0; f < track.size(); ++f) heights[f] = track[f].y();
      p->ground = quantile(heights, options.floor_percentile);
      for (double& y : heights) y -= p->ground;
      const auto flags = planted_flags(heights, track_speed(track, half, motion.frame_time),
                                       options.enter_height * h, options.exit_height * h,
                                       options.enter_speed * h, options.exit_speed * h);
      for (size_t f = 0; f < flags.size(); ++f) foot.planted[f] |= flags[f];
    }
    clean_contact_flags(foot.planted, frames_in(options.min_gap_s, out.fps, 0),
                        frames_in(options.min_duration_s, out.fps, 1));
    foot.intervals = contact_intervals(foot.planted);
  }
  return out;
}

}  // namespace kosei

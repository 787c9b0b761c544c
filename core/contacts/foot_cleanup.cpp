#include "core/contacts/foot_cleanup.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/two_bone_ik.h"

namespace kosei {

namespace {

// 3t^2 - 2t^3 on [0, 1].
double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// The joints a leg's clean-up moves.
struct Leg {
  int thigh = -1, shin = -1, ankle = -1;
};

// One foot's wanted ankle correction per frame: weight in [0, 1] and full correction.
struct FootCorrection {
  std::vector<double> weight;
  std::vector<Vec3> offset;
};

// The motion's forward kinematics, computed on demand per frame (the un-cleaned motion).
class PoseCache {
 public:
  explicit PoseCache(const Motion& m) : motion_(m), poses_(static_cast<size_t>(m.frame_count)) {}
  const std::vector<Transform>& at(int f) {
    auto& p = poses_[static_cast<size_t>(f)];
    if (p.empty()) world_transforms(motion_, f, p);
    return p;
  }
  Vec3 point(int f, const FootPoint& p) {
    const Transform& t = at(f)[static_cast<size_t>(p.joint)];
    const auto& site = motion_.skeleton.end_sites[static_cast<size_t>(p.joint)];
    return p.end_site && site ? Vec3(t.translation + t.rotation * *site) : t.translation;
  }

 private:
  const Motion& motion_;
  std::vector<std::vector<Transform>> poses_;
};

// The foot's valid points.
std::vector<FootPoint> valid_points(const FootContacts& foot) {
  std::vector<FootPoint> out;
  for (const FootPoint* p : {&foot.heel, &foot.toe})
    if (p->valid()) out.push_back(*p);
  return out;
}

// The full corrections of one contact (see the header): per frame of the interval.
std::vector<Vec3> contact_offsets(PoseCache& cache, const FootContacts& foot,
                                  const ContactInterval& c) {
  const std::vector<FootPoint> points = valid_points(foot);
  const size_t n = static_cast<size_t>(c.last - c.first + 1);
  std::vector<Vec3> out(n, Vec3::Zero());
  std::vector<Vec3> at(points.size());
  Vec3 drift = Vec3::Zero(), sum = Vec3::Zero();
  for (size_t i = 0; i < n; ++i) {
    const int f = c.first + static_cast<int>(i);
    for (size_t p = 0; p < points.size(); ++p) at[p] = cache.point(f, points[p]);
    size_t lowest = 0;
    for (size_t p = 1; p < points.size(); ++p)
      if (at[p].y() - points[p].ground < at[lowest].y() - points[lowest].ground) lowest = p;
    out[i] = Vec3(drift.x(), points[lowest].ground - at[lowest].y(), drift.z());
    sum += drift;
    if (f == c.last) break;
    // The pivot of this step: the point that moves least horizontally.
    Vec3 step = Vec3::Constant(std::numeric_limits<double>::infinity());
    for (size_t p = 0; p < points.size(); ++p) {
      Vec3 d = cache.point(f + 1, points[p]) - at[p];
      d.y() = 0.0;
      if (d.norm() < step.norm()) step = d;
    }
    drift -= step;
  }
  const Vec3 mean = sum / static_cast<double>(n);
  for (Vec3& o : out) {
    o.x() -= mean.x();
    o.z() -= mean.z();
  }
  return out;
}

// Fade-in/out weight `d` frames (1..window) outside a contact.
double fade(int d, int window) {
  return d <= window ? smoothstep(1.0 - static_cast<double>(d) / (window + 1)) : 0.0;
}

// The correction of one foot on the frames [lo, hi] (weights 0 elsewhere).
FootCorrection foot_correction(PoseCache& cache, const FootContacts& foot, int frame_count,
                               int window, int lo, int hi) {
  FootCorrection out{std::vector<double>(static_cast<size_t>(frame_count), 0.0),
                     std::vector<Vec3>(static_cast<size_t>(frame_count), Vec3::Zero())};
  const auto& iv = foot.intervals;
  std::vector<std::vector<Vec3>> offsets(iv.size());
  auto offsets_of = [&](size_t i) -> const std::vector<Vec3>& {
    if (offsets[i].empty()) offsets[i] = contact_offsets(cache, foot, iv[i]);
    return offsets[i];
  };
  // Outside interval i: the correction of its frame next to f (its first or its last).
  auto held = [&](size_t i, bool end) -> Vec3 {
    return end ? offsets_of(i).back() : offsets_of(i).front();
  };
  size_t next = 0;  // the first interval ending at or after f
  for (int f = std::max(lo, 0); f <= std::min(hi, frame_count - 1); ++f) {
    while (next < iv.size() && iv[next].last < f) ++next;
    const bool inside = next < iv.size() && iv[next].first <= f;
    if (inside) {
      out.weight[f] = 1.0;
      out.offset[f] = offsets_of(next)[static_cast<size_t>(f - iv[next].first)];
      continue;
    }
    const bool has_prev = next > 0, has_next = next < iv.size();
    const int dp = has_prev ? f - iv[next - 1].last : window + 1;
    const int dn = has_next ? iv[next].first - f : window + 1;
    const double wp = fade(dp, window), wn = fade(dn, window);
    if (wp == 0.0 && wn == 0.0) continue;
    const bool short_gap = has_prev && has_next && dp + dn <= 2 * window + 1;
    const Vec3 cp = wp > 0.0 || short_gap ? held(next - 1, true) : Vec3::Zero();
    const Vec3 cn = wn > 0.0 || short_gap ? held(next, false) : Vec3::Zero();
    if (short_gap) {
      // A short gap: glide from one contact's correction to the next's.
      const double s = smoothstep(static_cast<double>(dp) / (dp + dn));
      out.weight[f] = std::max(wp, wn);
      out.offset[f] = (1.0 - s) * cp + s * cn;
    } else {
      out.weight[f] = wp > 0.0 ? wp : wn;
      out.offset[f] = wp > 0.0 ? cp : cn;
    }
  }
  return out;
}

// How far the hip must come down so that `target` is within `reach` of it (0 when it is).
double needed_drop(const Vec3& hip, const Vec3& target, double reach) {
  const Vec3 r = target - hip;
  if (r.norm() <= reach) return 0.0;
  const double h2 = r.x() * r.x() + r.z() * r.z();
  const double dy = h2 < reach * reach ? -std::sqrt(reach * reach - h2) : 0.0;
  return std::max(0.0, dy - r.y());
}

// Running maximum then running mean, radii r1 and r2, of `v` (values beyond the ends are 0).
std::vector<double> spread(const std::vector<double>& v, int r1, int r2) {
  const int n = static_cast<int>(v.size());
  std::vector<double> dilated(v.size(), 0.0), out(v.size(), 0.0);
  for (int f = 0; f < n; ++f)
    for (int g = std::max(0, f - r1); g <= std::min(n - 1, f + r1); ++g)
      dilated[f] = std::max(dilated[f], v[g]);
  for (int f = 0; f < n; ++f) {
    double s = 0.0;
    for (int g = std::max(0, f - r2); g <= std::min(n - 1, f + r2); ++g) s += dilated[g];
    out[f] = s / (2 * r2 + 1);
  }
  return out;
}

// The hinge hint for a straight leg: the knee bends towards the foot's forward direction.
Vec3 hinge_hint(const Vec3& hip, const Vec3& knee, const Vec3& ankle, const Vec3& toe) {
  Vec3 forward = toe - ankle;
  forward.y() = 0.0;
  if (forward.norm() < 1e-12) forward = Vec3::UnitZ();
  const Vec3 h = forward.cross(knee - hip);
  return h.norm() > 1e-12 ? h : Vec3::UnitX();
}

// The channels of frame f the clean-up can change: the root position and the rotations of both
// legs' thigh, shin and ankle.
struct CleanedChannels {
  Vec3 root = Vec3::Zero();
  std::array<Quat, 6> rotations;
};

std::array<int, 6> leg_joints(const std::array<Leg, 2>& legs) {
  return {legs[0].thigh, legs[0].shin, legs[0].ankle, legs[1].thigh, legs[1].shin, legs[1].ankle};
}

CleanedChannels cleaned_channels(const Motion& m, int f, const std::array<Leg, 2>& legs) {
  CleanedChannels c;
  c.root = m.root_positions[static_cast<size_t>(f)];
  const std::array<int, 6> joints = leg_joints(legs);
  for (size_t i = 0; i < joints.size(); ++i) c.rotations[i] = m.rotation(f, joints[i]);
  return c;
}

// Moves frame f of `m` (cleaned in full) back towards its raw channels `raw`: the share
// `strength` of the way from raw to cleaned (slerp of the rotations, lerp of the root), so the
// result is continuous in the strength.
void apply_strength(Motion& m, int f, const std::array<Leg, 2>& legs, const CleanedChannels& raw,
                    double strength) {
  Vec3& root = m.root_positions[static_cast<size_t>(f)];
  root = raw.root + strength * (root - raw.root);
  const std::array<int, 6> joints = leg_joints(legs);
  for (size_t i = 0; i < joints.size(); ++i)
    m.rotation(f, joints[i]) =
        quat_slerp_shortest(raw.rotations[i], m.rotation(f, joints[i]), strength);
}

// Applies a solved leg to frame f of `m`: `xf` the frame's world transforms before, `foot_world`
// the ankle's wanted world rotation.
void apply_leg(Motion& m, int f, const Leg& leg, const std::vector<Transform>& xf,
               const TwoBoneSolution& s, const Quat& foot_world) {
  const auto& parents = m.skeleton.parents;
  const Quat thigh_parent = xf[static_cast<size_t>(parents[leg.thigh])].rotation;
  const Quat shin_parent = xf[static_cast<size_t>(parents[leg.shin])].rotation;
  const Quat ankle_parent = xf[static_cast<size_t>(parents[leg.ankle])].rotation;
  m.rotation(f, leg.thigh) =
      (thigh_parent.conjugate() * s.swing * xf[static_cast<size_t>(leg.thigh)].rotation)
          .normalized();
  m.rotation(f, leg.shin) =
      (shin_parent.conjugate() * s.bend * xf[static_cast<size_t>(leg.shin)].rotation).normalized();
  m.rotation(f, leg.ankle) =
      ((s.swing * s.bend * ankle_parent).conjugate() * foot_world).normalized();
}

}  // namespace

namespace {

// The first problem validate_cleanup_options() reports, empty when there is none.
std::string cleanup_options_problem(const CleanupOptions& o, int frame_count) {
  if (!std::isfinite(o.window_s) || o.window_s < 0.0) return "the window must be >= 0 seconds";
  if (!(o.max_reach > 0.0 && o.max_reach <= 1.0)) return "max_reach must be within (0, 1]";
  if (!(o.strength >= 0.0 && o.strength <= 1.0)) return "the strength must be within [0, 1]";
  const int last = o.last_frame < 0 ? frame_count - 1 : o.last_frame;
  if (o.first_frame < 0 || last >= frame_count || o.first_frame > last + 1)
    return "the frame range is outside the motion";
  return {};
}

}  // namespace

Status validate_cleanup_options(const CleanupOptions& o, int frame_count) {
  return status_from_problem(cleanup_options_problem(o, frame_count));
}

Result<CleanupStats> clean_foot_contacts(Motion& motion, const BodyMap& map,
                                         const GroundContacts& contacts,
                                         const CleanupOptions& options) {
  const int n = motion.frame_count;
  if (Status p = validate_cleanup_options(options, n); !p) return p.error();
  std::array<Leg, 2> legs;
  for (int side = 0; side < 2; ++side) {
    const FootContacts& foot = contacts.feet[side];
    if (static_cast<int>(foot.planted.size()) != n)
      return Error{"", 0, "the contacts do not match the motion's frames"};
    const auto& chain = map.chains[static_cast<size_t>(foot.foot)];
    if (chain.size() < 3 || chain.back() != foot.heel.joint)
      return Error{
          "", 0,
          std::string("the ") + body_part_name(foot.foot) + " chain has no thigh, shin and foot"};
    legs[side] = {chain[chain.size() - 3], chain[chain.size() - 2], chain.back()};
  }
  if (options.strength == 0.0) return CleanupStats{};
  const int first = options.first_frame;
  const int last = options.last_frame < 0 ? n - 1 : options.last_frame;
  const int window = static_cast<int>(std::lround(options.window_s * motion.fps()));
  const int r1 = window / 2, r2 = window - r1;

  PoseCache raw(motion);
  std::array<FootCorrection, 2> corr;
  for (int side = 0; side < 2; ++side)
    corr[side] =
        foot_correction(raw, contacts.feet[side], n, window, first - window, last + window);

  // Root drop where a leg cannot reach, spread over half a window each way.
  std::vector<double> needed(static_cast<size_t>(n), 0.0), wmax(static_cast<size_t>(n), 0.0);
  for (int f = std::max(0, first - window); f <= std::min(n - 1, last + window); ++f) {
    for (int side = 0; side < 2; ++side) {
      const double w = corr[side].weight[f];
      if (w == 0.0) continue;
      wmax[f] = std::max(wmax[f], w);
      const auto& xf = raw.at(f);
      const Leg& leg = legs[side];
      const Vec3 hip = xf[leg.thigh].translation, knee = xf[leg.shin].translation;
      const Vec3 ankle = xf[leg.ankle].translation;
      const double reach = options.max_reach * ((knee - hip).norm() + (ankle - knee).norm());
      needed[f] = std::max(needed[f], needed_drop(hip, ankle + w * corr[side].offset[f], reach));
    }
  }
  const std::vector<double> spread_drop = spread(needed, r1, r2);

  CleanupStats stats;
  std::vector<Transform> xf, check;
  for (int f = first; f <= last; ++f) {
    if (wmax[f] == 0.0) continue;
    const std::vector<Transform> before = raw.at(f);
    const CleanedChannels unchanged = cleaned_channels(motion, f, legs);
    const double drop = std::max(needed[f], spread_drop[f] * wmax[f]);
    if (drop > 0.0) {
      motion.root_positions[f].y() -= drop;
      ++stats.root_lowered_frames;
      stats.max_root_drop = std::max(stats.max_root_drop, options.strength * drop);
    }
    world_transforms(motion, f, xf);
    std::array<Vec3, 2> targets;
    for (int side = 0; side < 2; ++side) {
      const double w = corr[side].weight[f];
      const Leg& leg = legs[side];
      targets[side] = before[leg.ankle].translation + w * corr[side].offset[f];
      if (w == 0.0 && drop == 0.0) continue;
      TwoBoneInput in;
      in.root = xf[leg.thigh].translation;
      in.middle = xf[leg.shin].translation;
      in.end = xf[leg.ankle].translation;
      in.target = targets[side];
      in.max_reach = options.max_reach;
      const FootContacts& foot = contacts.feet[side];
      const Vec3 toe = foot.toe.valid() ? raw.point(f, foot.toe) : before[leg.ankle].translation;
      in.hinge_hint = hinge_hint(in.root, in.middle, before[leg.ankle].translation, toe);
      apply_leg(motion, f, leg, xf, solve_two_bone(in), before[leg.ankle].rotation);
    }
    ++stats.frames_changed;
    world_transforms(motion, f, check);
    for (int side = 0; side < 2; ++side)
      if (corr[side].weight[f] > 0.0 || drop > 0.0)
        stats.max_target_error = std::max(
            stats.max_target_error, (check[legs[side].ankle].translation - targets[side]).norm());
    if (options.strength != 1.0) apply_strength(motion, f, legs, unchanged, options.strength);
  }
  return stats;
}

}  // namespace kosei

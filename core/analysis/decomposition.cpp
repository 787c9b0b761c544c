#include "core/analysis/decomposition.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/base/huge_pages.h"
#include "core/prepare/link_normalisation.h"

namespace kosei {
namespace {

// Wraps an angle into [-pi, pi).
double wrap_angle(double a) {
  return a - 2.0 * kPi * std::floor((a + kPi) / (2.0 * kPi));
}

Quat yaw(double heading) {
  return quat_axis_angle(Axis::Y, heading);
}

// True when `j` is `ancestor` or lies below it.
bool is_below(const Skeleton& s, int ancestor, int j) {
  for (int k = j; k >= 0; k = s.parents[k])
    if (k == ancestor) return true;
  return false;
}

// The first joint of the chain to `part` that is on the way to no other mapped part, or -1.
int limb_start(const Skeleton& s, const BodyMap& map, BodyPart part) {
  for (int j : map.chains[static_cast<int>(part)]) {
    bool shared = false;
    for (int p = 0; p < kBodyPartCount; ++p) {
      const int other = map.joints[p];
      if (p != static_cast<int>(part) && other >= 0 && is_below(s, j, other)) shared = true;
    }
    if (!shared) return j;
  }
  return -1;
}

std::string validate_list(const std::vector<int>& list, int frame_count) {
  if (list.empty()) return "is empty";
  if (list.front() != 0) return "does not start at frame 0";
  if (list.back() != frame_count - 1)
    return "does not end at the last frame (" + std::to_string(frame_count - 1) + ")";
  for (size_t b = 1; b < list.size(); ++b)
    if (list[b] <= list[b - 1]) return "is not strictly increasing at entry " + std::to_string(b);
  return {};
}

// The segment of `keys` (index of its first key) that frame t belongs to, searching forward
// from `k` (pass 0 for a fresh search).
size_t segment_of(const std::vector<BoundaryKey>& keys, double t, size_t k) {
  while (k + 2 < keys.size() && t >= keys[k + 1].frame) ++k;
  return k;
}

// s within segment k, clamped to [0, 1] (constant outside the keys).
double parameter_in(const std::vector<BoundaryKey>& keys, size_t k, double t) {
  if (keys.size() < 2) return 0.0;
  return std::clamp(segment_parameter(t, keys[k].frame, keys[k + 1].frame), 0.0, 1.0);
}

Quat basic_rotation_in(const Decomposition& d, int joint, size_t k, double t) {
  const std::vector<BoundaryKey>& keys = d.keys[joint];
  if (keys.size() < 2) return keys.front().rotation;
  return basic_key_rotation(keys[k], keys[k + 1], parameter_in(keys, k, t),
                            d.heading_joint[joint] != 0);
}

Vec3 basic_translation_in(const Decomposition& d, int joint, size_t k, double t) {
  const std::vector<BoundaryKey>& keys = d.keys[joint];
  if (keys.size() < 2) return keys.front().translation;
  return basic_translation(keys[k].translation, keys[k + 1].translation, parameter_in(keys, k, t));
}

// The unwrapped heading of a joint's rotation at every frame, continuous from frame 0.
std::vector<double> heading_track(const Motion& m, int joint) {
  std::vector<double> h(m.frame_count);
  double near = 0.0;
  for (int f = 0; f < m.frame_count; ++f)
    near = h[f] = split_heading(m.rotation(f, joint), near).heading;
  return h;
}

std::vector<BoundaryKey> joint_keys(const Motion& m, int joint, const std::vector<int>& list,
                                    bool heading) {
  const std::vector<double> h = heading ? heading_track(m, joint) : std::vector<double>{};
  std::vector<BoundaryKey> keys(list.size());
  for (size_t b = 0; b < list.size(); ++b) {
    const int f = list[b];
    BoundaryKey& k = keys[b];
    k.frame = f;
    k.rotation = m.rotation(f, joint);
    k.heading = heading ? h[f] : 0.0;
    k.tilt = heading ? Quat((yaw(h[f]).conjugate() * k.rotation).normalized()) : k.rotation;
    k.translation = m.local_translation(f, joint);
  }
  return keys;
}

Quat positive_w(const Quat& q) {
  return q.w() < 0.0 ? Quat(-q.coeffs()) : q;
}

// Fills the style (rotation and translation) of every joint at frame f; cursors[j] is joint j's.
// The styles of frame f; with `angle`, also the reconstruction error's terms of the frame.
void frame_style(const Motion& m, Decomposition& d, std::vector<BasicCursor>& cursors, int f,
                 LargestAngle* angle, double& root_error) {
  const int joints = d.joint_count;
  const bool translated = !d.translation_style.empty();
  for (int j = 0; j < joints; ++j) {
    BasicCursor& c = cursors[j];
    c.seek(f);
    const size_t i = static_cast<size_t>(f) * joints + j;
    const Quat basic = c.rotation();
    d.style[i] = positive_w(basic.conjugate() * m.rotations[i]);
    if (angle) angle->add(m.rotations[i], (basic * d.style[i]).normalized());
    if (j == 0) {
      const Vec3 t = c.translation();
      d.root_style[f] = m.root_positions[f] - t;
      if (angle)
        root_error = std::max(root_error, (m.root_positions[f] - (t + d.root_style[f])).norm());
    } else if (translated) {
      d.translation_style[i] = m.translations[i] - c.translation();
    }
  }
}

// basic_heading_rotation(a, b, s) with the arc of the tilts, slerp_arc(a.tilt, b.tilt), given.
Quat heading_rotation_on(double a_heading, double b_heading, const SlerpArc& tilts, double s) {
  const double h = a_heading + s * (b_heading - a_heading);
  return (yaw(h) * slerp_on(tilts, s)).normalized();
}

}  // namespace

Quat basic_rotation(const Quat& q0, const Quat& q1, double s) {
  return quat_slerp_shortest(q0, q1, s);
}

HeadingTilt split_heading(const Quat& q, double near_heading) {
  // Twist about Y: the normalised (w, 0, y, 0) part of q, an angle 2 atan2(y, w).
  const double r = std::hypot(q.w(), q.y());
  const double raw = r < 1e-12 ? near_heading : 2.0 * std::atan2(q.y(), q.w());
  HeadingTilt out;
  out.heading = near_heading + wrap_angle(raw - near_heading);
  out.tilt = (yaw(out.heading).conjugate() * q).normalized();
  return out;
}

Quat join_heading(const HeadingTilt& split) {
  return (yaw(split.heading) * split.tilt).normalized();
}

Quat basic_heading_rotation(const HeadingTilt& a, const HeadingTilt& b, double s) {
  return heading_rotation_on(a.heading, b.heading, slerp_arc(a.tilt, b.tilt), s);
}

Vec3 basic_translation(const Vec3& p0, const Vec3& p1, double s) {
  return (1.0 - s) * p0 + s * p1;
}

std::vector<int> uniform_boundaries(int frame_count, int spacing) {
  std::vector<int> out;
  for (int f = 0; f < frame_count - 1; f += spacing) out.push_back(f);
  out.push_back(frame_count - 1);
  return out;
}

JointBoundaries shared_boundaries(std::vector<int> list, int joint_count) {
  JointBoundaries b;
  b.lists.push_back(std::move(list));
  b.list_of_joint.assign(joint_count, 0);
  return b;
}

JointBoundaries part_boundaries(const Skeleton& s, const BodyMap& map,
                                const std::array<std::vector<int>, kBodyPartCount>& part_frames) {
  JointBoundaries b =
      shared_boundaries(part_frames[static_cast<int>(BodyPart::Waist)], s.joint_count());
  for (BodyPart part :
       {BodyPart::LeftHand, BodyPart::RightHand, BodyPart::LeftFoot, BodyPart::RightFoot}) {
    const std::vector<int>& list = part_frames[static_cast<int>(part)];
    const int start = limb_start(s, map, part);
    if (list.empty() || start < 0) continue;
    const int index = static_cast<int>(b.lists.size());
    b.lists.push_back(list);
    // Depth-first order: the subtree of `start` is start and the joints whose parent is in it.
    std::vector<char> in_limb(s.joint_count(), 0);
    in_limb[start] = 1;
    for (int j = start; j < s.joint_count(); ++j) {
      if (j > start) in_limb[j] = in_limb[s.parents[j]];
      if (in_limb[j]) b.list_of_joint[j] = index;
    }
  }
  return b;
}

namespace {

// The first problem validate_boundaries() reports, empty when there is none.
std::string boundaries_problem(const JointBoundaries& b, int frame_count, int joint_count) {
  if (static_cast<int>(b.list_of_joint.size()) != joint_count)
    return "the boundaries name a list for " + std::to_string(b.list_of_joint.size()) +
           " joints, the motion has " + std::to_string(joint_count);
  std::vector<char> used(b.lists.size(), 0);
  for (int j = 0; j < joint_count; ++j) {
    const int l = b.list_of_joint[j];
    if (l < 0 || l >= static_cast<int>(b.lists.size()))
      return "joint " + std::to_string(j) + " uses boundary list " + std::to_string(l) +
             ", which does not exist";
    used[l] = 1;
  }
  for (size_t l = 0; l < b.lists.size(); ++l)
    if (used[l])
      if (std::string p = validate_list(b.lists[l], frame_count); !p.empty())
        return "boundary list " + std::to_string(l) + " " + p;
  return {};
}

}  // namespace

Status validate_boundaries(const JointBoundaries& b, int frame_count, int joint_count) {
  return status_from_problem(boundaries_problem(b, frame_count, joint_count));
}

Quat basic_key_rotation(const BoundaryKey& a, const BoundaryKey& b, double s, bool heading_joint) {
  if (!heading_joint) return basic_rotation(a.rotation, b.rotation, s);
  return basic_heading_rotation({a.heading, a.tilt}, {b.heading, b.tilt}, s);
}

std::vector<std::uint8_t> heading_joints(const Skeleton& skeleton, const BodyMap& map) {
  std::vector<std::uint8_t> out(skeleton.joint_count(), 0);
  for (int j : root_to_waist(skeleton, map)) out[j] = 1;
  return out;
}

Result<Decomposition> decompose(const Motion& motion, const BodyMap& map,
                                const JointBoundaries& boundaries, ReconstructionError* check) {
  if (motion.frame_count < 1) return Error{"", 0, "the motion has no frames to decompose"};
  const int joints = motion.joint_count(), frames = motion.frame_count;
  if (std::string p = problem_of(validate_boundaries(boundaries, frames, joints)); !p.empty())
    return Error{"", 0, p};
  Decomposition d;
  d.frame_count = frames;
  d.joint_count = joints;
  d.heading_joint = heading_joints(motion.skeleton, map);
  d.keys.resize(joints);
  d.style.resize(static_cast<size_t>(frames) * joints);  // not written yet (Quat() is empty)
  advise_huge_pages(std::as_writable_bytes(std::span<Quat>(d.style)));
  populate_pages(std::as_writable_bytes(std::span<Quat>(d.style)));
  d.root_style.resize(frames);
  if (!motion.translations.empty())
    d.translation_style.assign(static_cast<size_t>(frames) * joints, Vec3::Zero());
  for (int j = 0; j < joints; ++j)
    d.keys[j] = joint_keys(motion, j, boundaries.lists[boundaries.list_of_joint[j]],
                           d.heading_joint[j] != 0);
  // Frame by frame (the arrays are frame-major): each style is the same computation as joint by
  // joint, so the order does not change a bit.
  std::vector<BasicCursor> cursors = basic_cursors(d);
  LargestAngle angle;
  double root_error = 0.0;
  for (int f = 0; f < frames; ++f)
    frame_style(motion, d, cursors, f, check ? &angle : nullptr, root_error);
  if (check) *check = {angle.value(), root_error};
  return d;
}

namespace {

// The first problem validate_decomposition() reports, empty when there is none.
std::string decomposition_problem(const Decomposition& d) {
  if (d.frame_count < 0 || d.joint_count < 0) return "negative frame or joint count";
  const size_t n = static_cast<size_t>(d.frame_count) * d.joint_count;
  if (d.style.size() != n) return "style count does not match frames x joints";
  if (d.root_style.size() != static_cast<size_t>(d.frame_count))
    return "root style count does not match the frame count";
  if (!d.translation_style.empty() && d.translation_style.size() != n)
    return "translation style count does not match frames x joints";
  if (d.keys.size() != static_cast<size_t>(d.joint_count)) return "key lists do not match joints";
  if (d.heading_joint.size() != static_cast<size_t>(d.joint_count))
    return "heading flags do not match joints";
  for (int j = 0; j < d.joint_count; ++j) {
    if (d.keys[j].empty()) return "joint " + std::to_string(j) + " has no boundary keys";
    for (size_t k = 1; k < d.keys[j].size(); ++k)
      if (!(d.keys[j][k].frame >= d.keys[j][k - 1].frame))
        return "the boundary keys of joint " + std::to_string(j) + " are not in frame order";
  }
  return {};
}

}  // namespace

Status validate_decomposition(const Decomposition& d) {
  return status_from_problem(decomposition_problem(d));
}

Quat basic_rotation_at(const Decomposition& d, int joint, double t) {
  return basic_rotation_in(d, joint, segment_of(d.keys[joint], t, 0), t);
}

Vec3 basic_translation_at(const Decomposition& d, int joint, double t) {
  return basic_translation_in(d, joint, segment_of(d.keys[joint], t, 0), t);
}

BasicCursor::BasicCursor(const Decomposition& d, int joint)
    : keys_(&d.keys[joint]), heading_(d.heading_joint[joint] != 0) {
  if (keys_->size() >= 2) enter(0);
}

void BasicCursor::enter(size_t segment) {
  const BoundaryKey& a = (*keys_)[segment];
  const BoundaryKey& b = (*keys_)[segment + 1];
  segment_ = segment;
  arc_ = heading_ ? slerp_arc(a.tilt, b.tilt) : slerp_arc(a.rotation, b.rotation);
}

void BasicCursor::seek(double t) {
  const std::vector<BoundaryKey>& keys = *keys_;
  if (keys.size() < 2) return;
  if (const size_t k = segment_of(keys, t, segment_); k != segment_) enter(k);
  s_ = parameter_in(keys, segment_, t);
}

// basic_key_rotation() with the arc of the segment's rotations (tilts) already made.
Quat BasicCursor::rotation() const {
  const std::vector<BoundaryKey>& keys = *keys_;
  if (keys.size() < 2) return keys.front().rotation;
  if (!heading_) return slerp_on(arc_, s_);
  return heading_rotation_on(keys[segment_].heading, keys[segment_ + 1].heading, arc_, s_);
}

std::vector<BasicCursor> basic_cursors(const Decomposition& d) {
  std::vector<BasicCursor> out;
  out.reserve(static_cast<size_t>(d.joint_count));
  for (int j = 0; j < d.joint_count; ++j) out.emplace_back(d, j);
  return out;
}

Vec3 BasicCursor::translation() const {
  const std::vector<BoundaryKey>& keys = *keys_;
  if (keys.size() < 2) return keys.front().translation;
  return basic_translation(keys[segment_].translation, keys[segment_ + 1].translation, s_);
}

Motion recompose(const Motion& source, const Decomposition& d, double style_gain) {
  Motion out;
  out.skeleton = source.skeleton;
  out.frame_time = source.frame_time;
  out.resize(d.frame_count, !d.translation_style.empty());
  const int joints = d.joint_count;
  const bool exact = style_gain == 1.0;
  std::vector<BasicCursor> cursors = basic_cursors(d);
  for (int f = 0; f < d.frame_count; ++f)
    for (int j = 0; j < joints; ++j) {
      BasicCursor& c = cursors[j];
      c.seek(f);
      const size_t i = static_cast<size_t>(f) * joints + j;
      const Quat style =
          exact ? d.style[i] : quat_slerp_shortest(Quat::Identity(), d.style[i], style_gain);
      out.rotations[i] = (c.rotation() * style).normalized();
      if (j == 0)
        out.root_positions[f] = c.translation() + style_gain * d.root_style[f];
      else if (!out.translations.empty())
        out.translations[i] = c.translation() + style_gain * d.translation_style[i];
    }
  return out;
}

Motion basic_motion(const Motion& source, const Decomposition& d) {
  return recompose(source, d, 0.0);
}

}  // namespace kosei

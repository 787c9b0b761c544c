#include "app/editor/incremental_cleanup.h"

#include <algorithm>
#include <cmath>

#include "core/synthesis/ratio_edit.h"

namespace kosei {

namespace {

bool same_entry(const std::vector<double>& a, const std::vector<double>& b, int entry, int k) {
  const auto x = entry_weights(a, entry, k), y = entry_weights(b, entry, k);
  return std::equal(x.begin(), x.end(), y.begin(), y.end());
}

FrameRange clamped(FrameRange r, int frame_count) {
  if (r.empty()) return r;
  r.first = std::max(r.first, 0);
  r.last = std::min(r.last, frame_count - 1);
  return r;
}

bool overlaps(const ContactInterval& c, const FrameRange& r) {
  return !r.empty() && c.first <= r.last && c.last >= r.first;
}

bool same_point(const FootPoint& a, const FootPoint& b) {
  return a.joint == b.joint && a.end_site == b.end_site && a.ground == b.ground;
}

}  // namespace

void FrameRange::add(int lo, int hi) {
  if (empty()) {
    first = lo;
    last = hi;
    return;
  }
  first = std::min(first, lo);
  last = std::max(last, hi);
}

int cleanup_window_frames(const CleanupOptions& options, double fps) {
  return static_cast<int>(std::lround(options.window_s * fps));
}

FrameRange changed_blend_frames(const std::vector<std::vector<double>>& before_frames,
                                const BlendRatios& before, const Synthesiser& now) {
  const BlendRatios& after = now.ratios();
  const int n = now.motion().frame_count;
  if (before.style_gain != after.style_gain) return {0, n - 1};
  const int k = after.performers;
  FrameRange out;
  for (size_t l = 0; l < now.setup().lists.size(); ++l) {
    const std::vector<double>& e0 = before_frames[l];
    const std::vector<double>& e1 = now.boundary_frames(static_cast<int>(l));
    const ListRatios& r0 = list_ratios(before, static_cast<int>(l));
    const ListRatios& r1 = list_ratios(after, static_cast<int>(l));
    for (size_t s = 0; s + 1 < e1.size(); ++s) {
      const int b = static_cast<int>(s);
      const bool same = e0[s] == e1[s] && e0[s + 1] == e1[s + 1] &&
                        same_entry(r0.stop_pose, r1.stop_pose, b, k) &&
                        same_entry(r0.stop_pose, r1.stop_pose, b + 1, k) &&
                        same_entry(r0.style, r1.style, b, k);
      if (same) continue;
      out.add(static_cast<int>(std::floor(std::min(e0[s], e1[s]))),
              static_cast<int>(std::ceil(std::max(e0[s + 1], e1[s + 1]))));
    }
  }
  return clamped(out, n);
}

FrameRange changed_contact_frames(const GroundContacts& a, const GroundContacts& b) {
  FrameRange out;
  for (size_t side = 0; side < 2; ++side) {
    const auto& x = a.feet[side].planted;
    const auto& y = b.feet[side].planted;
    for (size_t f = 0; f < std::min(x.size(), y.size()); ++f)
      if (x[f] != y[f]) out.add(static_cast<int>(f), static_cast<int>(f));
  }
  return out;
}

bool same_contact_levels(const GroundContacts& a, const GroundContacts& b) {
  if (a.floor != b.floor) return false;
  for (size_t side = 0; side < 2; ++side)
    if (!same_point(a.feet[side].heel, b.feet[side].heel) ||
        !same_point(a.feet[side].toe, b.feet[side].toe))
      return false;
  return true;
}

FrameRange affected_cleaned_frames(FrameRange dirty, const GroundContacts& before,
                                   const GroundContacts& after, int window, int frame_count) {
  if (dirty.empty()) return dirty;
  FrameRange out = dirty;
  for (const GroundContacts* contacts : {&before, &after})
    for (const FootContacts& foot : contacts->feet)
      for (const ContactInterval& c : foot.intervals)
        if (overlaps(c, dirty)) out.add(c.first - 2 * window - 1, c.last + 2 * window + 1);
  out.first -= window + 1;
  out.last += window + 1;
  return clamped(out, frame_count);
}

FrameRange cleanup_reads(FrameRange range, const GroundContacts& contacts, int window,
                         int frame_count) {
  if (range.empty()) return range;
  FrameRange out{range.first - 3 * window - 2, range.last + 3 * window + 2};
  const FrameRange reach = out;
  for (const FootContacts& foot : contacts.feet)
    for (const ContactInterval& c : foot.intervals)
      if (overlaps(c, reach)) out.add(c.first, c.last);
  return clamped(out, frame_count);
}

void copy_frames(const Motion& from, Motion& to, FrameRange range) {
  if (range.empty()) return;
  const auto j = static_cast<size_t>(from.joint_count());
  const auto lo = static_cast<size_t>(range.first), hi = static_cast<size_t>(range.last) + 1;
  std::copy(from.root_positions.begin() + static_cast<std::ptrdiff_t>(lo),
            from.root_positions.begin() + static_cast<std::ptrdiff_t>(hi),
            to.root_positions.begin() + static_cast<std::ptrdiff_t>(lo));
  std::copy(from.rotations.begin() + static_cast<std::ptrdiff_t>(lo * j),
            from.rotations.begin() + static_cast<std::ptrdiff_t>(hi * j),
            to.rotations.begin() + static_cast<std::ptrdiff_t>(lo * j));
  if (from.translations.empty()) return;
  std::copy(from.translations.begin() + static_cast<std::ptrdiff_t>(lo * j),
            from.translations.begin() + static_cast<std::ptrdiff_t>(hi * j),
            to.translations.begin() + static_cast<std::ptrdiff_t>(lo * j));
}

}  // namespace kosei

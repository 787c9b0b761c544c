#include "core/analysis/style_magnitude.h"

#include <cmath>

namespace kosei {

namespace {

// The angle of the style rotation q (radians, [0, pi]); atan2 keeps small angles exact.
double style_angle(const Quat& q) {
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

// RMS angle over frames [first, end) and every joint.
double rms_angle(const Decomposition& d, int first, int end) {
  double sum = 0.0;
  const size_t joints = static_cast<size_t>(d.joint_count);
  for (int f = first; f < end; ++f)
    for (size_t j = 0; j < joints; ++j) {
      const double a = style_angle(d.style[static_cast<size_t>(f) * joints + j]);
      sum += a * a;
    }
  const double count = static_cast<double>(end - first) * static_cast<double>(joints);
  return count > 0.0 ? std::sqrt(sum / count) : 0.0;
}

bool valid_stops(const Decomposition& d, const std::vector<int>& stops) {
  if (stops.size() < 2 || stops.front() < 0 || stops.back() >= d.frame_count) return false;
  if (d.style.size() != static_cast<size_t>(d.frame_count) * static_cast<size_t>(d.joint_count))
    return false;
  for (size_t i = 1; i < stops.size(); ++i)
    if (stops[i] < stops[i - 1]) return false;
  return true;
}

}  // namespace

std::vector<double> segment_style_rms(const Decomposition& d,
                                      const std::vector<int>& segment_frames) {
  if (!valid_stops(d, segment_frames)) return {};
  std::vector<double> out;
  for (size_t s = 0; s + 1 < segment_frames.size(); ++s) {
    const int first = segment_frames[s];
    const int end = segment_frames[s + 1];
    const bool last = s + 2 == segment_frames.size();
    out.push_back(rms_angle(d, first, end + (last && end > first ? 1 : 0)));
  }
  return out;
}

}  // namespace kosei

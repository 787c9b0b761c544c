#include "core/motion.h"

#include <cmath>

namespace kosei {

void Motion::resize(int frames, bool with_translations) {
  const int j_count = joint_count();
  frame_count = frames;
  root_positions.assign(frames, skeleton.offsets.empty() ? Vec3::Zero() : skeleton.offsets[0]);
  rotations.assign(static_cast<size_t>(frames) * j_count, Quat::Identity());
  translations.clear();
  if (with_translations) {
    translations.resize(static_cast<size_t>(frames) * j_count);
    for (int f = 0; f < frames; ++f)
      for (int j = 0; j < j_count; ++j)
        translations[static_cast<size_t>(f) * j_count + j] = skeleton.offsets[j];
  }
}

std::string validate_motion(const Motion& m) {
  if (std::string s = validate_skeleton(m.skeleton); !s.empty()) return s;
  if (!(m.frame_time > 0.0) || !std::isfinite(m.frame_time)) return "frame time must be positive";
  if (m.frame_count < 0) return "negative frame count";
  const size_t n = static_cast<size_t>(m.frame_count) * m.joint_count();
  if (m.root_positions.size() != static_cast<size_t>(m.frame_count))
    return "root position count does not match the frame count";
  if (m.rotations.size() != n) return "rotation count does not match frames x joints";
  if (!m.translations.empty() && m.translations.size() != n)
    return "translation count does not match frames x joints";
  for (const Vec3& p : m.root_positions)
    if (!p.allFinite()) return "non-finite root position";
  for (const Quat& q : m.rotations) {
    // The common case without the square root: |q|^2 within 1.9e-6 of 1 puts |q| within
    // 0.95e-6 of 1 (and every coefficient is finite), so the full test below would pass too.
    const double n2 = q.coeffs().squaredNorm();
    if (std::abs(n2 - 1.0) <= 1.9e-6) continue;
    if (!q.coeffs().allFinite() || std::abs(std::sqrt(n2) - 1.0) > 1e-6) return "non-unit rotation";
  }
  for (const Vec3& t : m.translations)
    if (!t.allFinite()) return "non-finite joint translation";
  return {};
}

void world_transforms(const Motion& m, int frame, std::vector<Transform>& out) {
  const int j_count = m.joint_count();
  out.resize(j_count);
  const auto pose = m.pose(frame);
  for (int j = 0; j < j_count; ++j) {
    const Vec3 local = m.local_translation(frame, j);
    const int p = m.skeleton.parents[j];
    if (p < 0) {
      out[j].rotation = pose[j];
      out[j].translation = local;
    } else {
      out[j].rotation = out[p].rotation * pose[j];
      out[j].translation = out[p].translation + out[p].rotation * local;
    }
  }
}

std::vector<Vec3> world_positions(const Motion& m, int frame) {
  std::vector<Transform> xf;
  world_transforms(m, frame, xf);
  std::vector<Vec3> out(xf.size());
  for (size_t j = 0; j < xf.size(); ++j) out[j] = xf[j].translation;
  return out;
}

std::vector<Vec3> end_site_positions(const Motion& m, int frame) {
  std::vector<Transform> xf;
  world_transforms(m, frame, xf);
  std::vector<Vec3> out(xf.size());
  for (size_t j = 0; j < xf.size(); ++j) {
    const auto& site = m.skeleton.end_sites[j];
    out[j] = site ? Vec3(xf[j].translation + xf[j].rotation * *site) : xf[j].translation;
  }
  return out;
}

}  // namespace kosei

#include "core/model/motion.h"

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

namespace {

// The first problem validate_motion() reports, empty when there is none.
std::string motion_problem(const Motion& m) {
  if (std::string s = problem_of(validate_skeleton(m.skeleton)); !s.empty()) return s;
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

}  // namespace

Status validate_motion(const Motion& m) {
  return status_from_problem(motion_problem(m));
}

namespace {

// Joint j's world transform from its parent's (already in out) and its local rotation `local`.
void chain_step(const Motion& m, int frame, int j, const Quat& local, std::vector<Transform>& out) {
  const Vec3 offset = m.local_translation(frame, j);
  const int p = m.skeleton.parents[j];
  if (p < 0) {
    out[j].rotation = local;
    out[j].translation = offset;
  } else {
    out[j].rotation = out[p].rotation * local;
    out[j].translation = out[p].translation + out[p].rotation * offset;
  }
}

}  // namespace

void world_transforms(const Motion& m, int frame, std::vector<Transform>& out) {
  const int j_count = m.joint_count();
  out.resize(j_count);
  const auto pose = m.pose(frame);
  for (int j = 0; j < j_count; ++j) chain_step(m, frame, j, pose[j], out);
}

std::vector<int> with_ancestors(const Skeleton& s, std::span<const int> joints) {
  std::vector<char> needed(static_cast<size_t>(s.joint_count()), 0);
  for (int j : joints)
    for (int k = j; k >= 0 && !needed[k]; k = s.parents[k]) needed[k] = 1;
  std::vector<int> out;
  for (int j = 0; j < s.joint_count(); ++j)
    if (needed[j]) out.push_back(j);
  return out;
}

void world_transforms_of(const Motion& m, int frame, std::span<const int> joints,
                         std::vector<Transform>& out) {
  if (out.size() < static_cast<size_t>(m.joint_count())) out.resize(m.joint_count());
  const auto pose = m.pose(frame);
  for (int j : joints) chain_step(m, frame, j, pose[j], out);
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

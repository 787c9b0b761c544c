#include "core/contacts/blend_contacts.h"

#include <algorithm>
#include <cmath>

namespace kosei {

namespace {

const ListRatios& ratios_of_list(const BlendRatios& r, int list) {
  return list == 0 ? r.body : r.limbs[static_cast<size_t>(list - 1)];
}

// Performer weights averaged over the body's boundaries of the stop poses.
std::vector<double> mean_pose_weights(const BlendRatios& r) {
  const int k_count = r.performers;
  std::vector<double> w(static_cast<size_t>(k_count), 0.0);
  const int entries = static_cast<int>(r.body.stop_pose.size()) / k_count;
  for (int e = 0; e < entries; ++e)
    for (int k = 0; k < k_count; ++k) w[k] += r.body.stop_pose[e * k_count + k] / entries;
  return w;
}

// Sum of w_k x_k.
double weighted(const std::vector<double>& w, const std::vector<double>& x) {
  double s = 0.0;
  for (size_t k = 0; k < w.size(); ++k) s += w[k] * x[k];
  return s;
}

}  // namespace

Result<std::vector<GroundContacts>> performer_contacts(const Analysis& analysis,
                                                       const ContactOptions& options) {
  std::vector<GroundContacts> out;
  for (const PerformerAnalysis& p : analysis.performers) {
    auto c = detect_ground_contacts(p.motion, p.map, options);
    if (!c) return Error{p.name, 0, c.error().message};
    out.push_back(std::move(*c));
  }
  return out;
}

std::vector<std::uint8_t> transfer_contact_flags(std::span<const std::vector<std::uint8_t>> flags,
                                                 std::span<const int> frames,
                                                 std::span<const double> boundaries,
                                                 std::span<const double> weights, int performers,
                                                 int frame_count) {
  std::vector<std::uint8_t> out(static_cast<size_t>(std::max(frame_count, 0)), 0);
  const int k_count = performers;
  const size_t last_boundary = boundaries.size() - 1;
  size_t s = 0;  // the segment of frame t: boundaries[s] <= t <= boundaries[s + 1]
  for (int t = 0; t < frame_count; ++t) {
    while (s + 1 < last_boundary && (boundaries[s + 1] < t || boundaries[s + 1] <= boundaries[s]))
      ++s;
    const double e0 = boundaries[s], e1 = boundaries[s + 1];
    const double u = e1 > e0 ? std::clamp((t - e0) / (e1 - e0), 0.0, 1.0) : 0.0;
    double share = 0.0, total = 0.0, heaviest = -1.0;
    bool heaviest_planted = false;
    for (int k = 0; k < k_count; ++k) {
      const size_t a = s * static_cast<size_t>(k_count) + static_cast<size_t>(k);
      const size_t b = a + static_cast<size_t>(k_count);
      const double w = std::clamp((1.0 - u) * weights[a] + u * weights[b], 0.0, 1.0);
      const double x = (1.0 - u) * frames[a] + u * frames[b];
      const auto& f = flags[static_cast<size_t>(k)];
      const long i = std::clamp(std::lround(x), 0L, static_cast<long>(f.size()) - 1);
      const bool planted = f[static_cast<size_t>(i)] != 0;
      total += w;
      if (planted) share += w;
      if (w > heaviest) {
        heaviest = w;
        heaviest_planted = planted;
      }
    }
    const bool tie = 2.0 * share == total;
    out[t] = total > 0.0 && (2.0 * share > total || (tie && heaviest_planted)) ? 1 : 0;
  }
  return out;
}

Result<GroundContacts> blend_contacts(const Analysis& analysis, const Synthesiser& synthesiser,
                                      std::span<const GroundContacts> performers,
                                      const ContactOptions& options) {
  if (Status p = validate_contact_options(options); !p) return p.error();
  const SynthesisSetup& setup = synthesiser.setup();
  const int k_count = setup.performers;
  if (static_cast<int>(performers.size()) != k_count)
    return Error{"", 0, "blend contacts need the contacts of every performer"};
  for (int k = 0; k < k_count; ++k)
    for (const FootContacts& f : performers[k].feet)
      if (static_cast<int>(f.planted.size()) != analysis.performers[k].motion.frame_count)
        return Error{analysis.performers[k].name, 0, "its contacts do not match its motion"};

  const Motion& motion = synthesiser.motion();
  const BlendRatios& ratios = synthesiser.ratios();
  const PerformerAnalysis& ref = analysis.performers[static_cast<size_t>(setup.reference)];
  GroundContacts out;
  out.fps = motion.fps();
  const std::vector<double> w = mean_pose_weights(ratios);
  std::vector<double> values(static_cast<size_t>(k_count));
  // The performers' standing heights, not motion_height() of the blend: that would run forward
  // kinematics over the blend on every slider move, and the heights (on the reference skeleton
  // after link normalisation) follow the stop poses like the floor.
  for (int k = 0; k < k_count; ++k) values[k] = performers[k].height;
  out.height = weighted(w, values);
  for (int k = 0; k < k_count; ++k) values[k] = performers[k].floor;
  out.floor = weighted(w, values);

  for (int side = 0; side < 2; ++side) {
    FootContacts& foot = out.feet[side];
    foot.foot = side == 0 ? BodyPart::LeftFoot : BodyPart::RightFoot;
    auto fp = foot_points(motion.skeleton, ref.map, foot.foot);
    if (!fp) return fp.error();
    foot.heel = (*fp)[0];
    foot.toe = (*fp)[1];
    for (FootPoint* p : {&foot.heel, &foot.toe}) {
      if (!p->valid()) continue;
      for (int k = 0; k < k_count; ++k) {
        const FootContacts& pk = performers[k].feet[side];
        const FootPoint& q = p == &foot.heel || !pk.toe.valid() ? pk.heel : pk.toe;
        values[k] = q.ground;
      }
      p->ground = weighted(w, values);
    }
    const int list = setup.list_of_joint[static_cast<size_t>(foot.heel.joint)];
    std::vector<std::vector<std::uint8_t>> flags;
    for (int k = 0; k < k_count; ++k) flags.push_back(performers[k].feet[side].planted);
    foot.planted =
        transfer_contact_flags(flags, setup.lists[list].frames, synthesiser.boundary_frames(list),
                               ratios_of_list(ratios, list).stop_time, k_count, motion.frame_count);
    clean_contact_flags(
        foot.planted, std::max(0, static_cast<int>(std::lround(options.min_gap_s * out.fps))),
        std::max(1, static_cast<int>(std::lround(options.min_duration_s * out.fps))));
    foot.intervals = contact_intervals(foot.planted);
  }
  return out;
}

}  // namespace kosei

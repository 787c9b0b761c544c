#include "core/contacts/blend_cleanup.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kosei {

namespace {

// 3x^2 - 2x^3 on [0, 1].
double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// The largest |w - onehot(k)| over the entries [first, last) of one aspect.
double aspect_distance(const std::vector<double>& aspect, int performers, int k, int first,
                       int last) {
  double d = 0.0;
  for (int e = first; e < last; ++e)
    for (int i = 0; i < performers; ++i) {
      const double w = aspect[static_cast<size_t>(e) * performers + i];
      d = std::max(d, std::abs(w - (i == k ? 1.0 : 0.0)));
    }
  return d;
}

// The distance of one list's weights from performer k; `limb` lists skip their last stop time.
double list_distance(const ListRatios& l, int performers, int k, bool limb) {
  const int boundaries = static_cast<int>(l.stop_pose.size()) / performers;
  const int segments = static_cast<int>(l.style.size()) / performers;
  return std::max({aspect_distance(l.stop_time, performers, k, 1, boundaries - (limb ? 1 : 0)),
                   aspect_distance(l.stop_pose, performers, k, 0, boundaries),
                   aspect_distance(l.style, performers, k, 0, segments)});
}

}  // namespace

double blend_distance_from_performer(const BlendRatios& r) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < r.performers; ++k) {
    double d = std::abs(r.style_gain - 1.0);
    d = std::max(d, list_distance(r.body, r.performers, k, false));
    for (const ListRatios& l : r.limbs) d = std::max(d, list_distance(l, r.performers, k, true));
    best = std::min(best, d);
  }
  return std::isfinite(best) ? best : 0.0;
}

double blend_cleanup_strength(const BlendRatios& r) {
  return smoothstep(blend_distance_from_performer(r) / kCleanupFadeDistance);
}

Result<CleanedBlend> clean_blend(const Analysis& analysis, const Synthesiser& synthesiser,
                                 std::span<const GroundContacts> performers,
                                 const ContactOptions& contact_options,
                                 const CleanupOptions& cleanup_options) {
  auto contacts = blend_contacts(analysis, synthesiser, performers, contact_options);
  if (!contacts) return contacts.error();
  CleanedBlend out{std::move(*contacts), synthesiser.motion(), {}};
  CleanupOptions options = cleanup_options;
  options.strength *= blend_cleanup_strength(synthesiser.ratios());
  const BodyMap& map = analysis.performers[static_cast<size_t>(analysis.reference)].map;
  auto stats = clean_foot_contacts(out.motion, map, out.contacts, options);
  if (!stats) return stats.error();
  out.stats = *stats;
  return out;
}

BlendContactReport blend_contact_report(const Analysis& analysis, const Synthesiser& synthesiser,
                                        std::span<const GroundContacts> performers,
                                        const CleanedBlend& cleaned) {
  BlendContactReport r;
  for (size_t k = 0; k < performers.size(); ++k)
    r.inputs.push_back(measure_contacts(analysis.performers[k].motion, performers[k]));
  r.raw = measure_contacts(synthesiser.motion(), cleaned.contacts);
  r.cleaned = measure_contacts(cleaned.motion, cleaned.contacts);
  return r;
}

}  // namespace kosei

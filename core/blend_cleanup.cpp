#include "core/blend_cleanup.h"

#include <algorithm>

namespace kosei {

namespace {

// True when every weight of one aspect is 1 for performer k and 0 for the others.
bool all_on(const std::vector<double>& aspect, int performers, int k) {
  for (size_t i = 0; i < aspect.size(); ++i)
    if (aspect[i] != (static_cast<int>(i) % performers == k ? 1.0 : 0.0)) return false;
  return true;
}

}  // namespace

bool blend_is_one_performer(const BlendRatios& r) {
  if (r.performers < 1 || r.style_gain != 1.0 || r.body.stop_time.empty()) return false;
  const int k = static_cast<int>(
      std::max_element(r.body.stop_time.begin(), r.body.stop_time.begin() + r.performers) -
      r.body.stop_time.begin());
  std::vector<const ListRatios*> lists = {&r.body};
  for (const ListRatios& l : r.limbs) lists.push_back(&l);
  for (const ListRatios* l : lists)
    if (!all_on(l->stop_time, r.performers, k) || !all_on(l->stop_pose, r.performers, k) ||
        !all_on(l->style, r.performers, k))
      return false;
  return true;
}

Result<CleanedBlend> clean_blend(const Analysis& analysis, const Synthesiser& synthesiser,
                                 std::span<const GroundContacts> performers,
                                 const ContactOptions& contact_options,
                                 const CleanupOptions& cleanup_options) {
  auto contacts = blend_contacts(analysis, synthesiser, performers, contact_options);
  if (!contacts) return contacts.error();
  CleanedBlend out{std::move(*contacts), synthesiser.motion(), {}};
  if (blend_is_one_performer(synthesiser.ratios())) return out;
  const BodyMap& map = analysis.performers[static_cast<size_t>(analysis.reference)].map;
  auto stats = clean_foot_contacts(out.motion, map, out.contacts, cleanup_options);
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

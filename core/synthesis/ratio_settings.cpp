#include "core/synthesis/ratio_settings.h"

#include <cmath>

namespace kosei {
namespace {

Error problem(std::string message) {
  return Error{"", 0, std::move(message)};
}

// "the body" or "the left hand's list".
std::string list_text(int list) {
  return list == 0 ? "the body" : "the " + list_label(list) + "'s list";
}

// "stop time of boundary 3 of the body", "style of segment 2 of the left hand's list".
std::string entry_text(const RatioOverride& o) {
  return std::string(aspect_label(o.aspect)) +
         (o.aspect == Aspect::Style ? " of segment " : " of boundary ") + std::to_string(o.entry) +
         " of " + list_text(o.list);
}

// Empty when the override's list and entry exist in `ratios`, else the problem.
std::string check_entry(const BlendRatios& ratios, const RatioOverride& o) {
  const int lists = list_count(ratios);
  if (o.list < 0 || o.list >= lists)
    return std::string(aspect_label(o.aspect)) + ": list " + std::to_string(o.list) +
           " does not exist; the analysis has " +
           (lists == 1 ? "only the body's list (0; limbs need per-part mode)"
                       : std::to_string(lists) + " lists (0 to " + std::to_string(lists - 1) + ")");
  const int count = entry_count(ratios, o.list, o.aspect);
  const char* unit = o.aspect == Aspect::Style ? "segment" : "boundary";
  if (o.entry < 0 || o.entry >= count)
    return std::string(aspect_label(o.aspect)) + ": " + unit + " " + std::to_string(o.entry) +
           " of " + list_text(o.list) + " does not exist, it has " + std::to_string(count) + " " +
           (o.aspect == Aspect::Style ? "segments" : "boundaries") + " (0 to " +
           std::to_string(count - 1) + ")";
  return {};
}

}  // namespace

Result<std::vector<double>> given_weights(const GivenWeights& given, int performers,
                                          const std::string& what) {
  for (size_t i = 0; i < given.size(); ++i)
    if (!std::isfinite(given[i]))
      return problem(what + ": weight " + std::to_string(i) + " is not a finite number");
  if (given.size() == 1) return performer_weights(performers, given[0]);
  if (static_cast<int>(given.size()) == performers) return std::vector<double>(given);
  return problem(what + " needs one ratio (performer 0's weight) or " + std::to_string(performers) +
                 " weights (one per performer), got " + std::to_string(given.size()));
}

Result<BlendRatios> apply_ratio_settings(BlendRatios r, const RatioSettings& settings) {
  const int k = r.performers;
  for (Aspect a : kAspects) {
    const auto& given = settings.master[static_cast<int>(a)];
    if (!given) continue;
    auto w = given_weights(*given, k, aspect_label(a));
    if (!w) return w.error();
    set_every_entry(r,
                    a == Aspect::StopTime   ? &ListRatios::stop_time
                    : a == Aspect::StopPose ? &ListRatios::stop_pose
                                            : &ListRatios::style,
                    *w);
  }
  if (settings.style_gain) {
    if (!std::isfinite(*settings.style_gain)) return problem("style gain is not a finite number");
    r.style_gain = *settings.style_gain;
  }
  for (const RatioOverride& o : settings.overrides) {
    if (std::string p = check_entry(r, o); !p.empty()) return problem(p);
    auto w = given_weights(o.weights, k, entry_text(o));
    if (!w) return w.error();
    std::vector<double>& v = aspect_values(list_ratios(r, o.list), o.aspect);
    for (int i = 0; i < k; ++i) v[static_cast<size_t>(o.entry * k + i)] = (*w)[i];
  }
  return r;
}

}  // namespace kosei

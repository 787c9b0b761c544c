#include "core/session/blend_json.h"

namespace kosei {

nlohmann::ordered_json contact_metrics_json(const ContactMetrics& m) {
  nlohmann::ordered_json j;
  j["sliding_cm_per_s"] = m.sliding_cm_per_s;
  j["left_sliding_cm_per_s"] = m.feet[0].cm_per_s;
  j["right_sliding_cm_per_s"] = m.feet[1].cm_per_s;
  j["contact_s"] = m.feet[0].contact_s + m.feet[1].contact_s;
  j["penetration_max_cm"] = m.penetration_max_cm;
  j["penetration_mean_cm"] = m.penetration_mean_cm;
  j["penetration_share"] = m.penetration_share;
  return j;
}

nlohmann::ordered_json blend_contacts_json(const Analysis& analysis, const BlendOutput& blend) {
  const BlendContactReport& report = blend.report;
  nlohmann::ordered_json j;
  j["cleanup"] = blend.cleanup;
  j["cleanup_strength"] = blend.cleanup_strength;
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (size_t k = 0; k < report.inputs.size(); ++k) {
    nlohmann::ordered_json in = contact_metrics_json(report.inputs[k]);
    in["name"] = analysis.performers[k].name;
    inputs.push_back(std::move(in));
  }
  j["inputs"] = std::move(inputs);
  j["raw_blend"] = contact_metrics_json(report.raw);
  j["cleaned_blend"] = contact_metrics_json(report.cleaned);
  j["left_contacts"] = blend.contact_counts[0];
  j["right_contacts"] = blend.contact_counts[1];
  j["cleanup_ms"] = blend.cleanup_ms;
  return j;
}

}  // namespace kosei

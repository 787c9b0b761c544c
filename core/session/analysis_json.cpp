#include "core/session/analysis_json.h"

namespace kosei {

namespace {

nlohmann::ordered_json gaussians_json(const GaussianMixture& m) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const GaussianComponent& c : m.components)
    out.push_back({{"weight", c.amplitude},
                   {"mixing_weight", c.weight},
                   {"center", c.centre},
                   {"sigma", c.sigma}});
  return out;
}

nlohmann::ordered_json segmentation_json(const TimelineSegmentation& s) {
  nlohmann::ordered_json j;
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (BodyPart p : s.effectors) parts.push_back(body_part_name(p));
  j["effectors"] = parts;
  j["speed_curve"] = s.speed_curve;
  j["gaussians"] = gaussians_json(s.mixture);
  j["background_level"] = s.mixture.background_level;
  nlohmann::ordered_json boundaries = nlohmann::ordered_json::array();
  for (size_t b = 0; b < s.boundaries.position.size(); ++b) {
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (const std::vector<int>& stops : s.stop_frames)
      frames.push_back(b < stops.size() ? stops[b] : -1);
    boundaries.push_back({{"position", s.boundaries.position[b]},
                          {"confidence", b < s.confidence.size() ? s.confidence[b] : 1.0},
                          {"frames", frames}});
  }
  j["segment_boundaries"] = boundaries;
  j["em_iterations"] = s.mixture.iterations;
  j["em_converged"] = s.mixture.converged;
  return j;
}

nlohmann::ordered_json performer_json(const PerformerAnalysis& p, const std::vector<int>& baseline,
                                      const std::vector<double>& confidences, bool per_part) {
  nlohmann::ordered_json j;
  j["file"] = p.name;
  j["frames"] = p.motion.frame_count;
  j["fps"] = p.motion.fps();
  j["source_frames"] = p.source_frames;
  j["source_fps"] = p.source_fps;
  j["mirrored"] = p.mirrored;
  j["segment_frames"] = p.segment_frames;
  j["stop_confidence"] = confidences;
  if (per_part) {
    nlohmann::ordered_json parts;
    for (BodyPart part : kLimbParts)
      parts[body_part_name(part)] = p.part_segment_frames[static_cast<int>(part)];
    j["part_segment_frames"] = parts;
  }
  j["baseline_segment_frames"] = baseline;
  j["velocity_scale"] = p.velocities.scale;
  j["clamped_frames"] = p.velocities.clamped_frames;
  j["repaired_frames"] = p.velocities.repaired_frames;
  nlohmann::ordered_json repaired = nlohmann::ordered_json::array();
  for (const FrameInterval& r : p.velocities.repaired) repaired.push_back({r.first, r.last});
  j["repaired_intervals"] = repaired;
  j["max_reconstruction_error_rad"] = p.max_reconstruction_error_rad;
  return j;
}

nlohmann::ordered_json alignment_json(const DtwResult& r) {
  nlohmann::ordered_json path = nlohmann::ordered_json::array();
  for (const DtwStep& s : r.path) path.push_back({s.i, s.j});
  return {{"cost", r.cost},
          {"band", r.band},
          {"touched_band_edge", r.touched_band_edge},
          {"path", path}};
}

}  // namespace

nlohmann::ordered_json analysis_json(const Analysis& a, const AnalysisJsonOptions& o) {
  nlohmann::ordered_json j;
  const bool per_part = !a.limbs.empty();
  j["reference"] = a.reference;
  j["fps"] = a.fps;
  nlohmann::ordered_json aligned = nlohmann::ordered_json::array();
  if (!a.performers.empty())
    for (BodyPart p : a.performers[0].velocities.parts) aligned.push_back(body_part_name(p));
  j["alignment_effectors"] = aligned;
  j["performers"] = nlohmann::ordered_json::array();
  for (size_t k = 0; k < a.performers.size(); ++k)
    j["performers"].push_back(performer_json(a.performers[k], a.baseline.performer_frames[k],
                                             a.body.stop_confidences(static_cast<int>(k)),
                                             per_part));
  j["alignments"] = nlohmann::ordered_json::array();
  for (size_t k = 0; k < a.alignments.size(); ++k) {
    if (static_cast<int>(k) == a.reference)
      j["alignments"].push_back(nullptr);
    else
      j["alignments"].push_back(alignment_json(a.alignments[k]));
  }
  j["timeline_length"] = a.timeline.length();
  nlohmann::ordered_json body = segmentation_json(a.body);
  for (auto& [key, value] : body.items()) j[key] = value;
  j["segment_count"] = a.body.boundaries.segment_count();
  if (per_part) {
    nlohmann::ordered_json limbs;
    for (const TimelineSegmentation& s : a.limbs)
      limbs[body_part_name(s.effectors.front())] = segmentation_json(s);
    j["limbs"] = limbs;
  }
  j["baseline_segment_boundaries"] = a.baseline.boundaries.position;
  j["baseline_segment_count"] = a.baseline.boundaries.segment_count();
  j["max_reconstruction_error_rad"] = a.max_reconstruction_error_rad;
  j["warnings"] = a.warnings;
  if (o.timings) {
    nlohmann::ordered_json t;
    for (const StageTiming& s : a.timings) t[s.stage] = s.ms;
    j["timings_ms"] = t;
  }
  return j;
}

}  // namespace kosei

// The analysis as JSON (what `kosei-cli analyse` writes).
#pragma once

#include <nlohmann/json.hpp>

#include "core/analysis/analysis.h"

namespace kosei {

struct AnalysisJsonOptions {
  bool timings = false;  // add timings_ms (one entry per stage and "total")
};

// Keys: reference, fps, performers[k] {file, frames, fps, source_frames, source_fps, mirrored,
// segment_frames, part_segment_frames (per-part mode), baseline_segment_frames, velocity_scale,
// clamped_frames, repaired_frames and repaired_intervals (the capture-glitch frames repaired,
// [[first, last], ...] both included, in `frames`' frames), max_reconstruction_error_rad},
// alignments[k] ({path: [[reference frame, frame of k], ...], cost, band, touched_band_edge};
// null for the reference), timeline_length, speed_curve, gaussians [{weight (the amplitude w of
// w exp(-(t-c)^2 / 2 sigma^2), curve units), mixing_weight, center, sigma}] in timeline (path
// index) units, segment_boundaries (timeline units), limbs (per-part mode),
// baseline_segment_boundaries (timeline units) and baseline_segment_count,
// max_reconstruction_error_rad, warnings, timings_ms (optional).
nlohmann::ordered_json analysis_json(const Analysis& analysis, const AnalysisJsonOptions& o = {});

}  // namespace kosei

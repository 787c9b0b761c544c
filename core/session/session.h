// Session files: the inputs, the analysis options and every blend ratio, so that a user (the app
// or `kosei-cli blend --session`) comes back to the same blend. Loading a saved session and
// re-analysing gives the same analysis (analyse() is deterministic), and synthesising its ratios
// gives the same blend, bit for bit.
//
// Format (JSON, version 1):
//   {
//     "kosei_session": 1,
//     "inputs": [{"path": "a.bvh", "mirrored": false}, {"path": "b.bvh", "mirrored": true}],
//     "analysis": {
//       "reference": 0, "reference_skeleton": null, "effectors": ["left_hand"],
//       "per_part": false, "alpha": 0.5, "beta": 44.44, "band": -1, "segments": "auto",
//       "smoothing_s": 0.0167
//     },
//     "blend": {                                 (optional: absent before anything was blended)
//       "style_gain": 1,
//       "body": {"stop_time": [[1, 0], ...], "stop_pose": [[1, 0], ...], "style": [[1, 0], ...]},
//       "limbs": {"left_hand": {...}, "right_hand": {...}, "left_foot": {...},
//                 "right_foot": {...}}         (per-part mode only)
//     },
//     "contact_cleanup": true                   (optional: true when absent)
//   }
// Ratios are one array of K weights (K = number of inputs) per boundary or segment, as in
// blend_ratios.h. "segments" is "auto" or a number of Gaussians; "band" is -1 (automatic), 0
// (full DTW) or a half-width in frames; "reference_skeleton" is null or a motion file path.
// Analysis options that neither the command line nor the app expose are kosei's defaults and
// are not stored. Paths of files in the session file's folder or below it are written relative to
// that folder (so a folder with its session and motions can be moved), others as absolute paths;
// relative paths are read back relative to the session's folder. Numbers are written so that
// they read back exactly.
//
// Errors name the file and line ("S.json:7: ..."): JSON syntax errors, unknown versions (the
// reader refuses anything but version 1), missing or mistyped entries, unknown keys, and ratios
// that do not fit the inputs.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/base/result.h"
#include "core/synthesis/blend_ratios.h"

namespace kosei {

inline constexpr int kSessionVersion = 1;

struct Session {
  std::vector<std::string> inputs;  // motion files, in performer order
  // The analysis options. `mirrored` lists the mirrored inputs; `reference_skeleton` is not
  // stored (see reference_skeleton_path and session_analysis_options()).
  AnalysisOptions options;
  std::string reference_skeleton_path;  // empty: the reference performer's own skeleton
  std::optional<BlendRatios> ratios;    // performers == inputs.size() when present
  bool contact_cleanup = true;          // the blend's feet are cleaned (foot_cleanup.h)
};

// True when a and b agree in every option a session stores (everything but reference_skeleton;
// mirrored compared as a set).
bool same_settings(const AnalysisOptions& a, const AnalysisOptions& b);

// The session as JSON text for a file at `session_path` (paths below its folder made relative).
std::string session_text(const Session& session, const std::string& session_path);

// Reads session JSON `text` of the file `session_path` (named in errors; relative paths in the
// text are resolved against its folder and returned lexically normal).
Result<Session> parse_session(std::string_view text, const std::string& session_path);

// Writes session_text() to `path` atomically.
Status save_session(const Session& session, const std::string& path);

// Reads the session file at `path`.
Result<Session> load_session(const std::string& path);

// session.options with reference_skeleton loaded from reference_skeleton_path (when set).
// Errors: the skeleton file's own errors.
Result<AnalysisOptions> session_analysis_options(const Session& session);

}  // namespace kosei

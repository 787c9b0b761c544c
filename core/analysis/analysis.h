// The paper's analysis (section 4.2, NOTES "Analysis" 1-5) from K >= 2 performances of one dance
// to a common segmentation, every performer's own stop times, and each performer's basic motion
// and style. One job: explicit inputs and options in, an Analysis out; the app, the CLI and the
// tests all call analyse().
//
// Stages, in order:
//  1. prepare: mirror the performers asked for, resample to the reference's frame rate, normalise
//     link lengths to the reference skeleton, align every start placement on the floor onto the
//     reference's;
//  2. velocities: body-centred end-effector velocities, normalised per performer;
//  3. align: DTW of every performer against the reference;
//  4. timeline: the warping paths merged into one common timeline (for K = 2 exactly the path);
//  5. segment: the summed speed along the timeline, a Gaussian mixture fitted by EM (on a
//     timeline longer than MixtureOptions::window_length, 2048 steps by default, in overlapping
//     windows fitted independently and merged, see fit_gaussian_mixture()), boundaries
//     where neighbouring Gaussians meet, mapped back to every performer's frames (per body part
//     too, in per-part mode); the speed-minima baseline on the same curve for comparison;
//  6. decompose: basic motion and style of every performer at its own stop times.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/boundary_confidence.h"
#include "core/analysis/decomposition.h"
#include "core/analysis/dtw.h"
#include "core/analysis/effector_velocity.h"
#include "core/analysis/gaussian_mixture.h"
#include "core/analysis/segmentation.h"
#include "core/base/result.h"
#include "core/model/body_map.h"
#include "core/model/motion.h"

namespace kosei {

// One input performance and the name it is reported under (normally its file path).
struct NamedMotion {
  std::string name;
  Motion motion;
};

// The limbs segmented separately in per-part mode, in this order.
inline constexpr std::array<BodyPart, 4> kLimbParts = {BodyPart::LeftHand, BodyPart::RightHand,
                                                       BodyPart::LeftFoot, BodyPart::RightFoot};

// The effectors a limb name (body_part_name() of a kLimbParts entry) or "all" (the four limbs)
// names, as kosei-cli's --effector and --align-on and the Python module take them; nullopt for
// any other name.
std::optional<std::vector<BodyPart>> limb_effectors(const std::string& name);

// The mixture options analyse() uses by default, in samples at 120 Hz (scaled to the analysis
// frame rate): the narrowest Gaussian has sigma 3 samples (25 ms, a bell 60 ms wide at half
// height: the wave strokes of the Bandai takes last about 200 ms, a capture spike less), the
// peaks are found on the curve smoothed by 2 samples (17 ms, the velocities' own smoothing).
inline MixtureOptions default_analysis_mixture() {
  MixtureOptions m;
  m.sigma_min = 3.0;
  m.init_smoothing = 2.0;
  return m;
}

// The thresholds of the speed-minima baseline, in seconds (converted to timeline steps at the
// analysis frame rate).
struct BaselineOptions {
  double smoothing_s = 1.0 / 120.0;  // Gaussian smoothing of the summed curve before the minima
  double min_separation_s = 0.1;     // a minimum this close to the previous boundary is ignored
};

// Called by analyse() after each stage with the fraction of the work done (0..1, increasing;
// 1 when finished), on analyse()'s thread. For progress bars; it must not throw.
using AnalysisProgress = std::function<void(double done)>;

// The automatic AnalysisOptions::threads uses every core from this many frames x joints in one
// performer (about 100 s of a 43-joint capture at 120 Hz).
inline constexpr long long kParallelJointFrames = 500000;

struct AnalysisOptions {
  int reference = 0;          // index of the reference performer
  std::vector<int> mirrored;  // performers mirrored left/right before anything else
  // Normalise link lengths to this skeleton (joints matched by name) instead of the reference
  // performer's own.
  std::optional<Skeleton> reference_skeleton;
  // End effectors whose body-frame velocities align the performances by DTW (NOTES "Analysis" 2
  // and 3: both hands and both feet). All four by default (issue 12): on the salsa pair, whose
  // dancers' left hands do different things, the DTW of the left hands alone moved by 20 to 29
  // frames RMS when one dancer was time-warped or the pair resampled to 30 Hz, by 1 to 8 frames
  // on all four (kosei-cli stability variants, alignment_rms_frames).
  std::vector<BodyPart> alignment_effectors = {kLimbParts.begin(), kLimbParts.end()};
  // End effectors whose summed speed is segmented (the paper: the left hand).
  std::vector<BodyPart> effectors = {BodyPart::LeftHand};
  // Per-part mode: segment each limb from its own end effector (the torso and root use the
  // segmentation of all four together).
  bool per_part = false;
  VelocityOptions velocity;
  DtwOptions dtw;
  // sigma_min, sigma_max and init_smoothing are given for 120 Hz and scaled to the analysis
  // frame rate (default_analysis_mixture()).
  MixtureOptions mixture = default_analysis_mixture();
  MixtureSegmentOptions segmentation;
  ConfidenceOptions confidence;  // of every boundary (boundary_confidence.h)
  BaselineOptions baseline;
  double placement_window_s = 0.5;  // start placement window for floor alignment
  AnalysisProgress progress;        // optional; not part of the analysis's result
  // Worker threads for the independent work of a stage (per performer: prepare, velocities, the
  // DTW against the reference, decomposition; per boundary list: segmentation, and the
  // windows of a long timeline's mixture with the threads left over by the lists), the calling
  // thread included. 0 = automatic: std::thread::hardware_concurrency() when some performer has
  // at least kParallelJointFrames joint-frames, else 1 (on shorter input, starting threads costs
  // more than it saves, most of all on a busy machine). The result is bit for bit the same for
  // every value; it is not part of the analysis's settings (sessions ignore it).
  int threads = 0;
};

// One performer after analysis.
struct PerformerAnalysis {
  std::string name;
  int source_frames = 0;    // as loaded
  double source_fps = 0.0;  // as loaded
  bool mirrored = false;
  Motion motion;  // prepared: mirrored, resampled, normalised, placed on the floor
  BodyMap map;
  // Of the alignment effectors (AnalysisOptions); velocities.repaired holds the capture-glitch
  // frames repaired (frames of `motion`), each performer with any named in Analysis::warnings.
  EffectorVelocities velocities;
  // Stop frames of the whole body (the main segmentation), strictly increasing, 0 first and
  // motion.frame_count - 1 last.
  std::vector<int> segment_frames;
  // Per-part mode: stop frames of each limb (kLimbParts); waist, chest and head hold the whole
  // body's. Outside per-part mode every entry equals segment_frames.
  std::array<std::vector<int>, kBodyPartCount> part_segment_frames;
  Decomposition decomposition;
  double max_reconstruction_error_rad = 0.0;   // basic (+) style against the prepared motion
  double max_root_reconstruction_error = 0.0;  // file units
};

// The warping paths of all performers merged into one timeline: step t holds one frame of every
// performer, frames[t * K + k]. Every performer's frames are non-decreasing along the timeline,
// start at 0 and end at its last frame.
struct Timeline {
  int performers = 0;
  std::vector<int> frames;
  int length() const { return performers > 0 ? static_cast<int>(frames.size()) / performers : 0; }
  int frame(int step, int performer) const { return frames[step * performers + performer]; }
};

// A segmentation of the timeline from one speed curve.
struct TimelineSegmentation {
  std::vector<BodyPart> effectors;                   // whose speeds were summed
  std::vector<std::vector<double>> performer_speed;  // [k]: their normalised speed, k's frames
  std::vector<double> speed_curve;                   // summed normalised speed per timeline step
  GaussianMixture mixture;
  SegmentBoundaries boundaries;    // in timeline steps
  std::vector<double> confidence;  // [b]: of boundaries entry b (boundary_confidences())
  // [k][b]: performer k's stop frame at boundary b (every boundary, 0 first and the last frame
  // last, non-decreasing: a boundary that lands on the previous one's frame repeats it), mapped
  // through the timeline (timeline_stop_frames()).
  std::vector<std::vector<int>> stop_frames;
  // [k]: stop_frames[k] without repeats, strictly increasing.
  std::vector<std::vector<int>> performer_frames;

  // The confidences of performer k's interior stop frames (performer_frames[k] without its first
  // and last), each the confidence of the first boundary that gave that frame; 1 where the
  // segmentation has no confidences.
  std::vector<double> stop_confidences(int k) const;

  // performer_speed[k], or no samples when there is none (a hand-built segmentation).
  std::span<const double> speed_of(int k) const {
    if (k < 0 || k >= static_cast<int>(performer_speed.size())) return {};
    return performer_speed[static_cast<size_t>(k)];
  }
};

// The earlier method (paper section 2.1, speed minima) on the same summed, aligned curve as the
// mixture: a fair baseline to compare the mixture's boundaries with.
struct BaselineSegmentation {
  SegmentBoundaries boundaries;                    // in timeline steps
  std::vector<std::vector<int>> performer_frames;  // [k]: as TimelineSegmentation's
};

struct StageTiming {
  std::string stage;
  double ms = 0.0;
};

struct Analysis {
  int reference = 0;
  double fps = 0.0;  // common analysis frame rate (the reference's)
  std::vector<PerformerAnalysis> performers;
  // [k]: the alignment of performer k against the reference (path steps are {reference frame,
  // frame of k}); default-constructed for the reference itself.
  std::vector<DtwResult> alignments;
  Timeline timeline;
  TimelineSegmentation body;                // the main segmentation
  std::vector<TimelineSegmentation> limbs;  // per-part mode: one per kLimbParts entry
  // The earlier method (speed minima) on the body's summed speed curve.
  BaselineSegmentation baseline;
  double max_reconstruction_error_rad = 0.0;  // over all performers
  std::vector<StageTiming> timings;           // in stage order, then "total"
  // E.g. a performer retargeted, its capture glitches repaired, a DTW path touching its band.
  std::vector<std::string> warnings;
};

// Runs the analysis. Errors: fewer than two performers, a reference or mirror index out of range,
// an invalid motion, a body map without waist, hands and feet (naming the performer), skeletons
// that cannot be normalised onto the reference, invalid options.
Result<Analysis> analyse(std::vector<NamedMotion> performers, const AnalysisOptions& options = {});

// Merges warping paths into a timeline (exposed for tests). paths[k] aligns the reference
// (path step .i) with performer k (.j); paths[reference] is ignored (may be empty). For one other
// performer the timeline is exactly its path.
Timeline merge_paths(const std::vector<std::vector<DtwStep>>& paths, int reference,
                     int reference_frames);

// The step of `timeline` where the reference (performer `reference`) first reaches frame
// `reference_frame` (the last step when it never does); 0 for an empty timeline. For the
// viewer's cursor on the timeline graphs.
int timeline_step_at(const Timeline& timeline, int reference, int reference_frame);

// Frames of every performer at each boundary of `boundaries` (timeline steps, possibly
// fractional, linear between the steps around it, rounded): [k][b] for every boundary, 0 first
// and the performer's last frame last, non-decreasing (a frame below the previous one's is
// raised to it).
std::vector<std::vector<int>> timeline_stop_frames(const Timeline& timeline,
                                                   const SegmentBoundaries& boundaries,
                                                   const std::vector<int>& frame_counts);

// One performer's stop frames (non-decreasing, as above) without repeats: strictly increasing,
// 0 first and `last` last (interior frames equal to 0 or `last` are dropped).
std::vector<int> unique_stop_frames(const std::vector<int>& stops, int last);

}  // namespace kosei

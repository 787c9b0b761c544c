// Measurements of the segmentation on real captures (issue 12): is a take's segmentation a
// property of the take, or of whichever partner, warp, noise, frame rate or tempo it met?
// The CLI's `kosei-cli stability` and the tests call these same functions.
//
// Every figure compares stop times of one performer, interior boundaries only (the first and last
// frame are boundaries by definition), in seconds of that performer's own time, with
// match_boundaries() (a one-to-one matching within a tolerance).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/analysis/time_warp.h"
#include "core/study/boundary_agreement.h"

namespace kosei {

// Which of an analysis's segmentations is studied.
enum class BoundaryMethod {
  Mixture,      // the paper's: where neighbouring Gaussians of the fitted mixture meet
  SpeedMinima,  // the baseline: speed minima of the same summed, aligned curve
};

const char* boundary_method_name(BoundaryMethod method);

// The interior stop times of performer k (seconds of its own time) and their confidences (1 for
// a method without confidences).
struct StopTimes {
  std::vector<double> seconds;
  std::vector<double> confidence;
};

StopTimes performer_stop_times(const Analysis& analysis, int performer, BoundaryMethod method);

// --- Across partners ---------------------------------------------------------------------------

// The agreement of one take's stop times across its partner sets.
struct TakeStability {
  std::string name;
  int analyses = 0;              // partner sets the take was analysed with
  double boundaries = 0.0;       // mean number of interior stop times per analysis
  double mean_f1 = 0.0;          // over every pair of analyses
  double confident_share = 0.0;  // of its stop times, those with confidence >= the threshold
  // Over every pair of analyses (a, b): precision = confident stop times of a that match a stop
  // time of b, recall = confident stop times of b that match one of a; F1 of the two.
  double confident_f1 = 0.0;
  // The same, both sides restricted to confident stop times.
  double confident_strict_f1 = 0.0;
  // Does the segmentation follow the movements (movement_coverage(), summed over the analyses)?
  int clear_peaks = 0;
  int own_segment = 0;
  double segments_per_second = 0.0;  // mean over the analyses
};

// The figures of one method over all takes: means over the takes that had at least two partner
// sets (the coverage figures over every take).
struct MethodStability {
  std::vector<TakeStability> takes;
  double mean_f1 = 0.0;
  double confident_share = 0.0;
  double confident_f1 = 0.0;
  double confident_strict_f1 = 0.0;
  double clear_peak_share = 0.0;  // own_segment / clear_peaks over all takes and analyses
  double segments_per_second = 0.0;
};

struct PartnerStudy {
  int group_size = 2;
  int analyses = 0;
  MethodStability mixture;
  MethodStability speed_minima;
};

struct PartnerStudyOptions {
  int group_size = 2;        // performers per analysis (>= 2)
  double tolerance_s = 0.1;  // +-100 ms
  double confident = 0.5;    // the confidence threshold
  int max_groups = 400;      // the first this many groups (lexicographic), to bound the cost
};

// Every take analysed in every group of `group_size` takes (all subsets up to max_groups, the
// lowest index the reference), each take's stop times compared across the groups it was in.
// Errors: those of analyse(), fewer takes than group_size.
Result<PartnerStudy> partner_study(const std::vector<NamedMotion>& takes,
                                   const AnalysisOptions& analysis,
                                   const PartnerStudyOptions& options = {});

// --- Under changes of one input -----------------------------------------------------------------

// A changed version of the inputs of one analysis, with the map from every performer's changed
// time back to its original time (seconds to seconds).
struct Variant {
  std::string name;
  std::vector<NamedMotion> inputs;
  std::vector<std::function<double(double)>> to_original;
};

// How one variant's stop times agree with the original analysis's, per performer and summed.
struct MethodAgreement {
  std::vector<BoundaryAgreement> performers;
  std::vector<StopTimes> stops;  // [k]: the variant's stop times, mapped back to original time
  BoundaryAgreement total;       // counts summed over the performers
};

struct VariantAgreement {
  std::string name;  // "original" for the unchanged inputs (agreeing with themselves)
  MethodAgreement mixture;
  MethodAgreement speed_minima;
  // [k]: how far the variant's alignment of performer k with the reference, mapped back to
  // original time, is from the original alignment: RMS over the reference's original frames of
  // the difference of k's mean matched time, in k's original frames (0 for the reference).
  std::vector<double> alignment_rms_frames;
};

// Analyses `original` and every variant with the same options and compares each performer's stop
// times (mapped back to original time) with the original's within `tolerance_s` (in original time;
// for a uniform slow-down by f this is a tolerance of f * tolerance_s in the slowed time). The
// first entry is the original itself.
Result<std::vector<VariantAgreement>> variant_study(const std::vector<NamedMotion>& original,
                                                    const std::vector<Variant>& variants,
                                                    const AnalysisOptions& analysis,
                                                    double tolerance_s);

// Variants of a pair (or more): performer `warped` replaced by smooth_time_warp() copies (one per
// seed, default warp options); mocap noise of each level in mm (on every performer, seeded per
// performer, unit guessed from the figure's height); every performer resampled to each rate;
// every performer slowed down by each factor; only performer 0 slowed down by each factor.
std::vector<Variant> warp_variants(const std::vector<NamedMotion>& inputs, int warped,
                                   const std::vector<std::uint64_t>& seeds,
                                   const SmoothWarpOptions& warp = {});
std::vector<Variant> noise_variants(const std::vector<NamedMotion>& inputs,
                                    const std::vector<double>& noise_mm, std::uint64_t seed);
std::vector<Variant> rate_variants(const std::vector<NamedMotion>& inputs,
                                   const std::vector<double>& fps);
std::vector<Variant> tempo_variants(const std::vector<NamedMotion>& inputs,
                                    const std::vector<double>& factors, bool every_performer);

// --- The warp itself
// ------------------------------------------------------------------------------

// RMS over the path's steps of the reference frame minus the frame the known warp maps the
// copy's frame to: alignment of `motion` (performer 0) with its warped copy (performer 1), with
// the analysis options but no mirroring.
Result<double> warp_recovery_rms_frames(const NamedMotion& motion, const TimeWarp& warp,
                                        const AnalysisOptions& analysis);

// --- Does the segmentation follow the movements? -----------------------------------------------

// A clear peak of a performer's own speed curve: a local maximum at least `min_height` (the
// curve's 95th percentile is 1) whose persistence is at least `min_prominence` of its height.
struct MovementCoverage {
  int clear_peaks = 0;
  int own_segment = 0;  // clear peaks alone (no other clear peak) in their segment
  double segments_per_second = 0.0;
  double share() const {
    return clear_peaks > 0 ? static_cast<double>(own_segment) / clear_peaks : 1.0;
  }
};

MovementCoverage movement_coverage(const Analysis& analysis, int performer, BoundaryMethod method,
                                   double min_height = 0.3, double min_prominence = 0.5);

}  // namespace kosei

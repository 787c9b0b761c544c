#include "core/analysis/analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/base/parallel.h"
#include "core/model/timebase.h"
#include "core/prepare/floor_alignment.h"
#include "core/prepare/link_normalisation.h"
#include "core/prepare/mirror.h"
#include "core/prepare/retarget.h"

namespace kosei {

namespace {

using Clock = std::chrono::steady_clock;

// Records the time of consecutive stages.
class StageClock {
 public:
  StageClock(std::vector<StageTiming>& out, const AnalysisProgress& progress)
      : out_(out), progress_(progress), start_(Clock::now()), last_(start_) {}
  // Ends `stage`; `done` is the fraction of the whole analysis finished with it (for progress).
  void lap(const std::string& stage, double done) {
    const auto now = Clock::now();
    out_.push_back({stage, std::chrono::duration<double, std::milli>(now - last_).count()});
    last_ = now;
    if (progress_) progress_(done);
  }
  void total() {
    out_.push_back(
        {"total", std::chrono::duration<double, std::milli>(Clock::now() - start_).count()});
  }

 private:
  std::vector<StageTiming>& out_;
  const AnalysisProgress& progress_;
  Clock::time_point start_, last_;
};

// The number of threads for AnalysisOptions::threads (0 = automatic) on `inputs`.
int worker_count(int threads, const std::vector<NamedMotion>& inputs) {
  if (threads > 0) return threads;
  long long largest = 0;
  for (const NamedMotion& p : inputs)
    largest = std::max(
        largest, static_cast<long long>(p.motion.frame_count) * p.motion.skeleton.joint_count());
  if (largest < kParallelJointFrames) return 1;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

Error performer_error(const NamedMotion& p, const std::string& message) {
  return Error{p.name, 0, message};
}

// Checks the options against the number of performers.
Status validate_options(int count, const AnalysisOptions& o) {
  if (count < 2) return Error{"", 0, "analysis needs at least two performances"};
  if (o.reference < 0 || o.reference >= count)
    return Error{"", 0, "reference performer " + std::to_string(o.reference) + " does not exist"};
  for (int k : o.mirrored)
    if (k < 0 || k >= count)
      return Error{"", 0,
                   "cannot mirror performer " + std::to_string(k) + ": there are " +
                       std::to_string(count) + " performers (counting from 0)"};
  if (o.effectors.empty() && !o.per_part) return Error{"", 0, "no end effector chosen"};
  if (o.alignment_effectors.empty()) return Error{"", 0, "no end effector to align on"};
  if (!(o.dtw.alpha >= 0.0 && o.dtw.alpha < 1.0))
    return Error{"", 0, "alpha must lie in [0, 1): at 1 the diagonal would cost nothing"};
  if (!(o.dtw.beta >= 0.0) || !std::isfinite(o.dtw.beta))
    return Error{"", 0, "beta must be a finite number >= 0"};
  if (o.mixture.components < 0) return Error{"", 0, "number of segments must be >= 0"};
  if (o.threads < 0) return Error{"", 0, "threads must be >= 0 (0 = automatic)"};
  return Ok{};
}

bool is_mirrored(const AnalysisOptions& o, int k) {
  return std::find(o.mirrored.begin(), o.mirrored.end(), k) != o.mirrored.end();
}

// Mirrors (if asked) and resamples one performer; fills name, source figures, map.
Result<PerformerAnalysis> load_performer(NamedMotion& input, bool mirror, double fps) {
  PerformerAnalysis p;
  p.name = input.name;
  p.source_frames = input.motion.frame_count;
  p.source_fps = input.motion.fps();
  p.mirrored = mirror;
  if (std::string bad = problem_of(validate_motion(input.motion)); !bad.empty())
    return performer_error(input, bad);
  if (input.motion.frame_count < 2) return performer_error(input, "needs at least two frames");
  BodyMap map = find_body_map(input.motion.skeleton);
  if (!map.complete())
    return performer_error(input,
                           "cannot find the waist, both hands and both feet in the skeleton");
  // The input is not needed any more: mirrored in its own arrays, or moved.
  Motion m = mirror ? mirror_motion(std::move(input.motion), map) : std::move(input.motion);
  input.motion = Motion{};
  if (std::abs(m.fps() - fps) > 1e-9 * fps) m = resample(m, fps);
  p.motion = std::move(m);
  p.map = std::move(map);
  return p;
}

// Stage 1: every performer mirrored, resampled, retargeted onto the reference skeleton when its
// joints do not match it by name, normalised and placed on the floor. Retargeted performers are
// reported in `warnings`.
Result<std::vector<PerformerAnalysis>> prepare(std::vector<NamedMotion>& inputs,
                                               const AnalysisOptions& o, int threads,
                                               std::vector<std::string>& warnings) {
  const double fps = inputs[o.reference].motion.fps();
  const int count = static_cast<int>(inputs.size());
  std::vector<PerformerAnalysis> out(inputs.size());
  Status loaded = for_each_index(count, threads, [&](int k) -> Status {
    auto p = load_performer(inputs[k], is_mirrored(o, k), fps);
    if (!p) return p.error();
    out[k] = std::move(p.value());
    return Ok{};
  });
  if (!loaded) return loaded.error();
  const Skeleton reference =
      o.reference_skeleton ? *o.reference_skeleton : out[o.reference].motion.skeleton;
  const BodyMap reference_map = find_body_map(reference);
  // "root 'hip', 43 joints": how a warning names a skeleton.
  const auto describe_skeleton = [](const Skeleton& s) {
    return "root '" + (s.names.empty() ? std::string() : s.names[0]) + "', " +
           std::to_string(s.joint_count()) + " joints";
  };
  std::vector<std::string> retargeted(inputs.size());
  Status normalised = for_each_index(count, threads, [&](int k) -> Status {
    PerformerAnalysis& p = out[k];
    if (!joints_match_by_name(p.motion.skeleton, reference)) {
      auto r = retarget(p.motion, p.map, reference, reference_map);
      if (!r) return Error{p.name, 0, r.error().what()};
      retargeted[k] = p.name + ": retargeted from its own skeleton (" +
                      describe_skeleton(p.motion.skeleton) + ") onto the reference skeleton (" +
                      describe_skeleton(reference) + "), whose joint names differ";
      p.motion = std::move(r.value());
      p.map = reference_map;
    }
    auto n = normalise_link_lengths(std::move(p.motion), p.map, reference, reference_map);
    if (!n) return Error{p.name, 0, n.error().what()};
    p.motion = std::move(n.value());
    return Ok{};
  });
  if (!normalised) return normalised.error();
  for (std::string& w : retargeted)
    if (!w.empty()) warnings.push_back(std::move(w));
  const FloorPlacement target =
      start_placement(out[o.reference].motion, out[o.reference].map, o.placement_window_s);
  for_each_index(count, threads, [&](int k) -> Status {
    out[k].motion =
        align_start_on(std::move(out[k].motion), out[k].map, target, o.placement_window_s);
    return Ok{};
  });
  return out;
}

// "left_hand", or "left_hand + right_hand" for several effectors summed.
std::string effectors_text(const std::vector<BodyPart>& parts) {
  std::string out;
  for (BodyPart p : parts) out.append(out.empty() ? "" : " + ").append(body_part_name(p));
  return out.empty() ? "speed" : out + " speed";
}

// The warning for performer p's repaired capture glitches: "NAME: repaired N capture-glitch
// frames (frames 0-4, 304-320)", listing at most six intervals.
std::string repair_warning(const PerformerAnalysis& p) {
  const std::vector<FrameInterval>& r = p.velocities.repaired;
  std::string list;
  for (size_t i = 0; i < std::min<size_t>(r.size(), 6); ++i)
    list += (i > 0 ? ", " : "") + std::to_string(r[i].first) +
            (r[i].last > r[i].first ? "-" + std::to_string(r[i].last) : "");
  if (r.size() > 6) list += ", ...";
  const int n = p.velocities.repaired_frames;
  return p.name + ": repaired " + std::to_string(n) + " capture-glitch frame" +
         (n == 1 ? "" : "s") + " (frames " + list + ")";
}

// The effectors whose summed speed the body's list segments: all four limbs in per-part mode.
std::vector<BodyPart> body_effectors(const AnalysisOptions& o) {
  if (o.per_part) return {kLimbParts.begin(), kLimbParts.end()};
  return o.effectors;
}

// The mixture options scaled from 120 Hz to the analysis rate.
MixtureOptions scaled_mixture(const MixtureOptions& m, double fps) {
  MixtureOptions out = m;
  const double scale = fps / 120.0;
  out.sigma_min = std::max(0.5, m.sigma_min * scale);
  out.sigma_max = m.sigma_max > 0.0 ? std::max(out.sigma_min, m.sigma_max * scale) : 0.0;
  out.init_smoothing = m.init_smoothing * scale;
  return out;
}

// Summed speed along the timeline: sum over performers of their speed at their frame.
std::vector<double> timeline_speed(const Timeline& t,
                                   const std::vector<std::vector<double>>& speeds) {
  std::vector<double> out(t.length(), 0.0);
  for (int s = 0; s < t.length(); ++s)
    for (int k = 0; k < t.performers; ++k) out[s] += speeds[k][t.frame(s, k)];
  return out;
}

// Every performer's stop frames at `boundaries`, with and without repeats.
void stop_frames_of(const Timeline& timeline, const SegmentBoundaries& boundaries,
                    const std::vector<int>& frame_counts, std::vector<std::vector<int>>& stops,
                    std::vector<std::vector<int>>& unique) {
  stops = timeline_stop_frames(timeline, boundaries, frame_counts);
  unique.resize(stops.size());
  for (size_t k = 0; k < stops.size(); ++k)
    unique[k] = unique_stop_frames(stops[k], frame_counts[k] - 1);
}

Result<TimelineSegmentation> segment_timeline(const Timeline& timeline,
                                              const std::vector<std::vector<double>>& speeds,
                                              std::vector<BodyPart> effectors,
                                              const std::vector<int>& frame_counts,
                                              const AnalysisOptions& o, double fps, int threads) {
  TimelineSegmentation seg;
  seg.effectors = std::move(effectors);
  seg.speed_curve = timeline_speed(timeline, speeds);
  const MixtureOptions mixture_options = scaled_mixture(o.mixture, fps);
  auto mixture = fit_gaussian_mixture(seg.speed_curve, mixture_options, threads);
  if (!mixture) return mixture.error();
  seg.mixture = std::move(mixture.value());
  seg.boundaries = segment_by_mixture(seg.mixture, o.segmentation);
  std::vector<std::vector<double>> contributions(speeds.size());
  for (size_t k = 0; k < speeds.size(); ++k)
    for (int s = 0; s < timeline.length(); ++s)
      contributions[k].push_back(speeds[k][timeline.frame(s, static_cast<int>(k))]);
  seg.confidence = boundary_confidences(contributions, seg.mixture, seg.boundaries, mixture_options,
                                        o.segmentation, o.confidence, fps);
  stop_frames_of(timeline, seg.boundaries, frame_counts, seg.stop_frames, seg.performer_frames);
  seg.performer_speed = speeds;
  return seg;
}

BaselineSegmentation baseline_segmentation(const Timeline& timeline,
                                           const std::vector<double>& speed_curve,
                                           const std::vector<int>& frame_counts,
                                           const BaselineOptions& o, double fps) {
  BaselineSegmentation b;
  SpeedMinimaOptions minima;
  minima.smoothing_sigma = o.smoothing_s * fps;
  minima.min_separation = static_cast<int>(std::lround(o.min_separation_s * fps));
  b.boundaries = segment_by_speed_minima(speed_curve, minima);
  std::vector<std::vector<int>> stops;
  stop_frames_of(timeline, b.boundaries, frame_counts, stops, b.performer_frames);
  return b;
}

// Speeds of one effector set for every performer: from the alignment velocities when they hold
// every effector of the set (the same numbers, without a second pass of forward kinematics).
std::vector<std::vector<double>> performer_speeds(const std::vector<PerformerAnalysis>& ps,
                                                  const std::vector<BodyPart>& effectors,
                                                  const VelocityOptions& v) {
  std::vector<std::vector<double>> out;
  for (const PerformerAnalysis& p : ps) {
    std::vector<int> subset;
    for (BodyPart part : effectors) {
      const auto it = std::find(p.velocities.parts.begin(), p.velocities.parts.end(), part);
      if (it == p.velocities.parts.end()) break;
      subset.push_back(static_cast<int>(it - p.velocities.parts.begin()));
    }
    out.push_back(subset.size() == effectors.size()
                      ? subset_speed(p.velocities, subset, v)
                      : normalised_effector_speed(p.motion, p.map, effectors, v));
  }
  return out;
}

Status decompose_performer(PerformerAnalysis& p) {
  const JointBoundaries boundaries =
      part_boundaries(p.motion.skeleton, p.map, p.part_segment_frames);
  ReconstructionError check;
  auto d = decompose(p.motion, p.map, boundaries, &check);
  if (!d) return Error{p.name, 0, d.error().what()};
  p.decomposition = std::move(d.value());
  p.max_reconstruction_error_rad = check.max_angle_rad;
  p.max_root_reconstruction_error = check.max_root;
  return Ok{};
}

}  // namespace

Timeline merge_paths(const std::vector<std::vector<DtwStep>>& paths, int reference,
                     int reference_frames) {
  const int k_count = static_cast<int>(paths.size());
  // runs[k][i]: the frames of performer k matched with reference frame i, in path order.
  std::vector<std::vector<std::vector<int>>> runs(k_count);
  for (int k = 0; k < k_count; ++k) {
    if (k == reference) continue;
    runs[k].resize(reference_frames);
    for (const DtwStep& s : paths[k]) runs[k][s.i].push_back(s.j);
  }
  Timeline t;
  t.performers = k_count;
  for (int i = 0; i < reference_frames; ++i) {
    size_t len = 1;
    for (int k = 0; k < k_count; ++k)
      if (k != reference) len = std::max(len, runs[k][i].size());
    for (size_t step = 0; step < len; ++step)
      for (int k = 0; k < k_count; ++k) {
        if (k == reference) {
          t.frames.push_back(i);
        } else {
          const auto& r = runs[k][i];
          t.frames.push_back(r.empty() ? 0 : r[std::min(step, r.size() - 1)]);
        }
      }
  }
  return t;
}

int timeline_step_at(const Timeline& timeline, int reference, int reference_frame) {
  const int length = timeline.length();
  if (length == 0) return 0;
  int lo = 0, hi = length - 1;  // frames of the reference are non-decreasing along the timeline
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (timeline.frame(mid, reference) < reference_frame)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

std::vector<std::vector<int>> timeline_stop_frames(const Timeline& timeline,
                                                   const SegmentBoundaries& boundaries,
                                                   const std::vector<int>& frame_counts) {
  std::vector<std::vector<int>> out(timeline.performers);
  const int last_step = timeline.length() - 1;
  const size_t count = std::max<size_t>(boundaries.position.size(), 2);
  for (int k = 0; k < timeline.performers; ++k) {
    const int last = frame_counts[k] - 1;
    std::vector<int>& f = out[k];
    f.assign(count, 0);
    f.back() = last;
    for (size_t b = 1; b + 1 < count; ++b) {
      const double p = std::clamp(boundaries.position[b], 0.0, static_cast<double>(last_step));
      const int s0 = static_cast<int>(std::floor(p));
      const int s1 = std::min(s0 + 1, last_step);
      const double w = p - s0;
      const double frame = (1.0 - w) * timeline.frame(s0, k) + w * timeline.frame(s1, k);
      f[b] = std::clamp(static_cast<int>(std::lround(frame)), f[b - 1], last);
    }
  }
  return out;
}

std::vector<double> TimelineSegmentation::stop_confidences(int k) const {
  std::vector<double> out;
  if (k < 0 || k >= static_cast<int>(stop_frames.size())) return out;
  const std::vector<int>& stops = stop_frames[static_cast<size_t>(k)];
  const int last = stops.empty() ? 0 : stops.back();
  int previous = 0;
  for (size_t b = 1; b + 1 < stops.size(); ++b) {
    if (stops[b] <= previous || stops[b] >= last) continue;
    previous = stops[b];
    out.push_back(b < confidence.size() ? confidence[b] : 1.0);
  }
  return out;
}

std::vector<int> unique_stop_frames(const std::vector<int>& stops, int last) {
  std::vector<int> f = {0};
  for (int frame : stops)
    if (frame > f.back() && frame < last) f.push_back(frame);
  if (last > 0) f.push_back(last);
  return f;
}

std::optional<std::vector<BodyPart>> limb_effectors(const std::string& name) {
  if (name == "all") return std::vector<BodyPart>(kLimbParts.begin(), kLimbParts.end());
  BodyPart part{};
  if (!parse_body_part(name, part) ||
      std::find(kLimbParts.begin(), kLimbParts.end(), part) == kLimbParts.end())
    return std::nullopt;
  return std::vector<BodyPart>{part};
}

Result<Analysis> analyse(std::vector<NamedMotion> inputs, const AnalysisOptions& o) {
  const int k_count = static_cast<int>(inputs.size());
  if (Status s = validate_options(k_count, o); !s) return s.error();
  Analysis a;
  a.reference = o.reference;
  StageClock clock(a.timings, o.progress);

  const int threads = worker_count(o.threads, inputs);
  auto prepared = prepare(inputs, o, threads, a.warnings);
  if (!prepared) return prepared.error();
  a.performers = std::move(prepared.value());
  a.fps = a.performers[o.reference].motion.fps();
  clock.lap("prepare", 0.15);

  const std::vector<BodyPart>& effectors = o.alignment_effectors;
  Status velocities = for_each_index(k_count, threads, [&](int k) -> Status {
    PerformerAnalysis& p = a.performers[k];
    for (const std::vector<BodyPart>& set : {effectors, body_effectors(o)})
      if (Status s = validate_effectors(p.motion, p.map, set, o.velocity); !s)
        return Error{p.name, 0, s.error().what()};
    p.velocities = effector_velocities(p.motion, p.map, effectors, o.velocity);
    return Ok{};
  });
  if (!velocities) return velocities.error();
  for (const PerformerAnalysis& p : a.performers)
    if (p.velocities.repaired_frames > 0) a.warnings.push_back(repair_warning(p));
  clock.lap("velocities", 0.2);

  a.alignments.resize(k_count);
  std::vector<std::vector<DtwStep>> paths(k_count);
  const auto& ref = a.performers[o.reference].velocities;
  const int dims = 3 * static_cast<int>(effectors.size());
  Status aligned = for_each_index(k_count, threads, [&](int k) -> Status {
    if (k == o.reference) return Ok{};
    auto r = dtw_align(feature_view(ref.features, dims),
                       feature_view(a.performers[k].velocities.features, dims), o.dtw);
    if (!r) return Error{a.performers[k].name, 0, r.error().what()};
    paths[k] = r->path;
    a.alignments[k] = std::move(r.value());
    return Ok{};
  });
  if (!aligned) return aligned.error();
  for (int k = 0; k < k_count; ++k)
    if (a.alignments[k].touched_band_edge)
      a.warnings.push_back(
          a.performers[k].name + ": the alignment path touches the edge of its DTW band (band " +
          std::to_string(a.alignments[k].band) + " frames); the alignment may not be optimal");
  clock.lap("dtw", 0.7);

  a.timeline = merge_paths(paths, o.reference, a.performers[o.reference].motion.frame_count);
  std::vector<int> frame_counts;
  for (const PerformerAnalysis& p : a.performers) frame_counts.push_back(p.motion.frame_count);
  // List 0: the whole body; then, in per-part mode, one per limb. Independent of each other.
  const int lists = o.per_part ? 1 + static_cast<int>(kLimbParts.size()) : 1;
  std::vector<TimelineSegmentation> segmentations(static_cast<size_t>(lists));
  // Threads left over from the lists fit the windows of a long curve.
  const int window_threads = std::max(1, threads / lists);
  Status segmented = for_each_index(lists, threads, [&](int list) -> Status {
    const std::vector<BodyPart> parts =
        list == 0 ? body_effectors(o) : std::vector<BodyPart>{kLimbParts[list - 1]};
    auto seg = segment_timeline(a.timeline, performer_speeds(a.performers, parts, o.velocity),
                                parts, frame_counts, o, a.fps, window_threads);
    if (!seg) return seg.error();
    segmentations[list] = std::move(seg.value());
    return Ok{};
  });
  if (!segmented) return segmented.error();
  a.body = std::move(segmentations[0]);
  for (int k = 0; k < k_count; ++k) {
    a.performers[k].segment_frames = a.body.performer_frames[k];
    a.performers[k].part_segment_frames.fill(a.body.performer_frames[k]);
  }
  for (int list = 1; list < lists; ++list) {
    const BodyPart part = kLimbParts[list - 1];
    for (int k = 0; k < k_count; ++k)
      a.performers[k].part_segment_frames[static_cast<int>(part)] =
          segmentations[list].performer_frames[k];
    a.limbs.push_back(std::move(segmentations[list]));
  }
  std::vector<const TimelineSegmentation*> fitted = {&a.body};
  for (const TimelineSegmentation& s : a.limbs) fitted.push_back(&s);
  for (const TimelineSegmentation* s : fitted)
    if (!s->mixture.converged)
      a.warnings.push_back("the Gaussian mixture of the " + effectors_text(s->effectors) +
                           " did not converge in " + std::to_string(s->mixture.iterations) +
                           " EM iterations; its boundaries may move with other settings");
  clock.lap("segmentation", 0.85);

  a.baseline =
      baseline_segmentation(a.timeline, a.body.speed_curve, frame_counts, o.baseline, a.fps);
  clock.lap("baseline", 0.87);

  Status decomposed =
      for_each_index(k_count, threads, [&](int k) { return decompose_performer(a.performers[k]); });
  if (!decomposed) return decomposed.error();
  for (const PerformerAnalysis& p : a.performers)
    a.max_reconstruction_error_rad =
        std::max(a.max_reconstruction_error_rad, p.max_reconstruction_error_rad);
  clock.lap("decomposition", 1.0);
  clock.total();
  return a;
}

}  // namespace kosei

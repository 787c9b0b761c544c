#include "core/study/segmentation_study.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/curve_peaks.h"
#include "core/base/demo_random.h"
#include "core/base/length_unit.h"
#include "core/demo/noise.h"
#include "core/model/body_map.h"
#include "core/model/motion_height.h"
#include "core/model/timebase.h"

namespace kosei {
namespace {

const std::vector<int>& method_frames(const Analysis& a, int k, BoundaryMethod m) {
  return m == BoundaryMethod::Mixture ? a.performers[k].segment_frames
                                      : a.baseline.performer_frames[k];
}

// Confidences of performer k's interior stop times (1 for the baseline, which has none).
std::vector<double> method_confidences(const Analysis& a, int k, BoundaryMethod m) {
  if (m == BoundaryMethod::Mixture) return a.body.stop_confidences(k);
  const std::vector<int>& frames = method_frames(a, k, m);
  return std::vector<double>(frames.size() >= 2 ? frames.size() - 2 : 0, 1.0);
}

// The mean over all pairs (a, b), a < b, of f(a, b); 0 without pairs.
template <typename F>
double mean_over_pairs(int n, const F& f) {
  double sum = 0.0;
  int pairs = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      sum += f(a, b);
      ++pairs;
    }
  return pairs > 0 ? sum / pairs : 0.0;
}

std::vector<double> confident_only(const StopTimes& s, double threshold) {
  std::vector<double> out;
  for (size_t i = 0; i < s.seconds.size(); ++i)
    if (s.confidence[i] >= threshold) out.push_back(s.seconds[i]);
  return out;
}

// One take's stop times in one analysis, and how they cover its movements.
struct TakeRun {
  StopTimes stops;
  MovementCoverage coverage;
};

TakeStability take_stability(const std::string& name, const std::vector<TakeRun>& take_runs,
                             const PartnerStudyOptions& o) {
  std::vector<StopTimes> runs;
  for (const TakeRun& r : take_runs) runs.push_back(r.stops);
  TakeStability t;
  t.name = name;
  t.analyses = static_cast<int>(runs.size());
  std::vector<std::vector<double>> confident;
  size_t total = 0, sure = 0;
  for (const StopTimes& s : runs) {
    confident.push_back(confident_only(s, o.confident));
    total += s.seconds.size();
    sure += confident.back().size();
  }
  t.boundaries = runs.empty() ? 0.0 : static_cast<double>(total) / static_cast<double>(runs.size());
  t.confident_share = total > 0 ? static_cast<double>(sure) / static_cast<double>(total) : 1.0;
  const int n = t.analyses;
  t.mean_f1 = mean_over_pairs(n, [&](int a, int b) {
    return match_boundaries(runs[a].seconds, runs[b].seconds, o.tolerance_s).f1();
  });
  t.confident_f1 = mean_over_pairs(n, [&](int a, int b) {
    const BoundaryAgreement p = match_boundaries(confident[a], runs[b].seconds, o.tolerance_s);
    const BoundaryAgreement r = match_boundaries(runs[a].seconds, confident[b], o.tolerance_s);
    const double precision = p.precision(), recall = r.recall();
    return precision + recall > 0.0 ? 2.0 * precision * recall / (precision + recall) : 0.0;
  });
  t.confident_strict_f1 = mean_over_pairs(n, [&](int a, int b) {
    return match_boundaries(confident[a], confident[b], o.tolerance_s).f1();
  });
  for (const TakeRun& r : take_runs) {
    t.clear_peaks += r.coverage.clear_peaks;
    t.own_segment += r.coverage.own_segment;
    t.segments_per_second += r.coverage.segments_per_second / n;
  }
  return t;
}

MethodStability method_stability(const std::vector<NamedMotion>& takes,
                                 const std::vector<std::vector<TakeRun>>& runs,
                                 const PartnerStudyOptions& o) {
  MethodStability m;
  int counted = 0, peaks = 0, own = 0;
  for (size_t k = 0; k < takes.size(); ++k) {
    m.takes.push_back(take_stability(takes[k].name, runs[k], o));
    const TakeStability& t = m.takes.back();
    peaks += t.clear_peaks;
    own += t.own_segment;
    m.segments_per_second += t.segments_per_second / static_cast<double>(takes.size());
    if (t.analyses < 2) continue;
    ++counted;
    m.mean_f1 += t.mean_f1;
    m.confident_share += t.confident_share;
    m.confident_f1 += t.confident_f1;
    m.confident_strict_f1 += t.confident_strict_f1;
  }
  if (counted > 0) {
    m.mean_f1 /= counted;
    m.confident_share /= counted;
    m.confident_f1 /= counted;
    m.confident_strict_f1 /= counted;
  }
  m.clear_peak_share = peaks > 0 ? static_cast<double>(own) / peaks : 1.0;
  return m;
}

MethodAgreement method_agreement(const Analysis& base, const Analysis& changed, const Variant& v,
                                 double tolerance_s, BoundaryMethod method) {
  MethodAgreement out;
  for (size_t k = 0; k < base.performers.size(); ++k) {
    const StopTimes want = performer_stop_times(base, static_cast<int>(k), method);
    StopTimes got = performer_stop_times(changed, static_cast<int>(k), method);
    for (double& t : got.seconds) t = v.to_original[k](t);
    const BoundaryAgreement m = match_boundaries(got.seconds, want.seconds, tolerance_s);
    out.performers.push_back(m);
    out.stops.push_back(std::move(got));
    out.total.matched += m.matched;
    out.total.found += m.found;
    out.total.reference += m.reference;
  }
  return out;
}

// Every subset of `size` indices of [0, n) in lexicographic order, at most `limit` of them.
std::vector<std::vector<int>> groups_of(int n, int size, int limit) {
  std::vector<std::vector<int>> out;
  std::vector<int> g(size);
  for (int i = 0; i < size; ++i) g[i] = i;
  while (static_cast<int>(out.size()) < limit) {
    out.push_back(g);
    int i = size - 1;
    while (i >= 0 && g[i] == n - size + i) --i;
    if (i < 0) break;
    ++g[i];
    for (int j = i + 1; j < size; ++j) g[j] = g[j - 1] + 1;
  }
  return out;
}

std::function<double(double)> identity_map() {
  return [](double t) { return t; };
}

Variant unchanged(const std::vector<NamedMotion>& inputs, const std::string& name) {
  Variant v;
  v.name = name;
  v.inputs = inputs;
  v.to_original.assign(inputs.size(), identity_map());
  return v;
}

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Performer k's mean matched time (seconds, through `to_k`) at every reference frame of the
// alignment `path`, whose reference frames are mapped to original seconds by `to_ref`; sampled at
// the original reference frames 0 .. frames-1 (linear between the path's reference times).
std::vector<double> matched_times(const std::vector<DtwStep>& path, double dt_ref, double dt_k,
                                  const std::function<double(double)>& to_ref,
                                  const std::function<double(double)>& to_k, int frames,
                                  double original_dt) {
  std::vector<double> ref_time, k_time;
  for (size_t s = 0; s < path.size();) {
    size_t e = s;
    double sum = 0.0;
    while (e < path.size() && path[e].i == path[s].i) sum += to_k(path[e++].j * dt_k);
    ref_time.push_back(to_ref(path[s].i * dt_ref));
    k_time.push_back(sum / static_cast<double>(e - s));
    s = e;
  }
  std::vector<double> out(static_cast<size_t>(frames));
  size_t hi = 1;
  for (int f = 0; f < frames; ++f) {
    const double t = f * original_dt;
    while (hi + 1 < ref_time.size() && ref_time[hi] < t) ++hi;
    if (ref_time.size() < 2) {
      out[f] = k_time.empty() ? 0.0 : k_time[0];
      continue;
    }
    const double u =
        std::clamp((t - ref_time[hi - 1]) / (ref_time[hi] - ref_time[hi - 1]), 0.0, 1.0);
    out[f] = k_time[hi - 1] + u * (k_time[hi] - k_time[hi - 1]);
  }
  return out;
}

std::vector<double> alignment_differences(const Analysis& base, const Analysis& changed,
                                          const Variant& v) {
  std::vector<double> out(base.performers.size(), 0.0);
  const int r = base.reference;
  const double dt = base.performers[r].motion.frame_time;
  const int frames = base.performers[r].motion.frame_count;
  const std::function<double(double)> same = identity_map();
  for (size_t k = 0; k < out.size(); ++k) {
    if (static_cast<int>(k) == r) continue;
    const double dt_k = base.performers[k].motion.frame_time;
    const std::vector<double> want =
        matched_times(base.alignments[k].path, dt, dt_k, same, same, frames, dt);
    const std::vector<double> got = matched_times(
        changed.alignments[k].path, changed.performers[r].motion.frame_time,
        changed.performers[k].motion.frame_time, v.to_original[r], v.to_original[k], frames, dt);
    double sum = 0.0;
    for (int f = 0; f < frames; ++f) sum += (got[f] - want[f]) * (got[f] - want[f]);
    out[k] = std::sqrt(sum / std::max(1, frames)) / dt_k;
  }
  return out;
}

}  // namespace

const char* boundary_method_name(BoundaryMethod method) {
  return method == BoundaryMethod::Mixture ? "mixture" : "speed_minima";
}

StopTimes performer_stop_times(const Analysis& a, int k, BoundaryMethod m) {
  StopTimes out;
  const std::vector<int>& frames = method_frames(a, k, m);
  const double dt = a.performers[k].motion.frame_time;
  for (size_t b = 1; b + 1 < frames.size(); ++b) out.seconds.push_back(frames[b] * dt);
  out.confidence = method_confidences(a, k, m);
  out.confidence.resize(out.seconds.size(), 1.0);
  return out;
}

Result<PartnerStudy> partner_study(const std::vector<NamedMotion>& takes,
                                   const AnalysisOptions& analysis, const PartnerStudyOptions& o) {
  const int n = static_cast<int>(takes.size());
  if (o.group_size < 2 || n < o.group_size)
    return Error{"", 0, "a partner study needs at least as many takes as performers per analysis"};
  std::vector<std::vector<TakeRun>> mixture(static_cast<size_t>(n)), minima(mixture);
  PartnerStudy study;
  study.group_size = o.group_size;
  for (const std::vector<int>& group : groups_of(n, o.group_size, o.max_groups)) {
    std::vector<NamedMotion> inputs;
    for (int k : group) inputs.push_back(takes[k]);
    AnalysisOptions options = analysis;
    options.reference = 0;
    auto result = analyse(std::move(inputs), options);
    if (!result) return result.error();
    ++study.analyses;
    for (size_t slot = 0; slot < group.size(); ++slot) {
      const int k = static_cast<int>(slot);
      for (auto [method, runs] : {std::pair{BoundaryMethod::Mixture, &mixture},
                                  std::pair{BoundaryMethod::SpeedMinima, &minima}})
        (*runs)[group[slot]].push_back(
            {performer_stop_times(*result, k, method), movement_coverage(*result, k, method)});
    }
  }
  study.mixture = method_stability(takes, mixture, o);
  study.speed_minima = method_stability(takes, minima, o);
  return study;
}

Result<std::vector<VariantAgreement>> variant_study(const std::vector<NamedMotion>& original,
                                                    const std::vector<Variant>& variants,
                                                    const AnalysisOptions& analysis,
                                                    double tolerance_s) {
  auto base = analyse(original, analysis);
  if (!base) return base.error();
  std::vector<VariantAgreement> out;
  const Variant same = unchanged(original, "original");
  out.push_back({same.name,
                 method_agreement(*base, *base, same, tolerance_s, BoundaryMethod::Mixture),
                 method_agreement(*base, *base, same, tolerance_s, BoundaryMethod::SpeedMinima),
                 alignment_differences(*base, *base, same)});
  for (const Variant& v : variants) {
    auto changed = analyse(v.inputs, analysis);
    if (!changed) return changed.error();
    out.push_back({v.name,
                   method_agreement(*base, *changed, v, tolerance_s, BoundaryMethod::Mixture),
                   method_agreement(*base, *changed, v, tolerance_s, BoundaryMethod::SpeedMinima),
                   alignment_differences(*base, *changed, v)});
  }
  return out;
}

std::vector<Variant> warp_variants(const std::vector<NamedMotion>& inputs, int warped,
                                   const std::vector<std::uint64_t>& seeds,
                                   const SmoothWarpOptions& options) {
  std::vector<Variant> out;
  const Motion& m = inputs[warped].motion;
  for (std::uint64_t seed : seeds) {
    Variant v = unchanged(inputs, "warp " + std::to_string(seed));
    const TimeWarp warp = smooth_time_warp(m.duration(), m.frame_time, seed, options);
    v.inputs[warped].motion = apply_time_warp(m, warp);
    v.inputs[warped].name += " (warped)";
    v.to_original[warped] = [warp](double s) { return warp.source_time(s); };
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Variant> noise_variants(const std::vector<NamedMotion>& inputs,
                                    const std::vector<double>& noise_mm, std::uint64_t seed) {
  std::vector<Variant> out;
  for (double mm : noise_mm) {
    Variant v = unchanged(inputs, "noise " + number_text(mm) + " mm");
    for (size_t k = 0; k < v.inputs.size(); ++k) {
      Motion& m = v.inputs[k].motion;
      const double height = motion_height(m, find_body_map(m.skeleton));
      // add_demo_noise() speaks millimetres of a motion in metres.
      const double metres_per_unit = guess_file_length_unit(height).metres_per_unit;
      add_demo_noise(m, mm / metres_per_unit,
                     demo_stream_seed(seed, static_cast<std::uint64_t>(k)));
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Variant> rate_variants(const std::vector<NamedMotion>& inputs,
                                   const std::vector<double>& fps) {
  std::vector<Variant> out;
  for (double rate : fps) {
    Variant v = unchanged(inputs, number_text(rate) + " Hz");
    for (NamedMotion& p : v.inputs) p.motion = resample(p.motion, rate);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Variant> tempo_variants(const std::vector<NamedMotion>& inputs,
                                    const std::vector<double>& factors, bool every_performer) {
  std::vector<Variant> out;
  for (double f : factors) {
    Variant v = unchanged(
        inputs, std::string(every_performer ? "all" : "one") + " slowed " + number_text(f) + "x");
    for (size_t k = 0; k < (every_performer ? v.inputs.size() : 1); ++k) {
      Motion& m = v.inputs[k].motion;
      m = apply_time_warp(m, slow_down_warp(m.duration(), m.frame_time, f));
      v.to_original[k] = [f](double s) { return s / f; };
    }
    out.push_back(std::move(v));
  }
  return out;
}

Result<double> warp_recovery_rms_frames(const NamedMotion& motion, const TimeWarp& warp,
                                        const AnalysisOptions& analysis) {
  std::vector<NamedMotion> pair = {motion, motion};
  pair[1].motion = apply_time_warp(motion.motion, warp);
  pair[1].name += " (warped)";
  AnalysisOptions o = analysis;
  o.reference = 0;
  o.mirrored.clear();  // a copy of itself: mirroring one of them would only break the match
  auto a = analyse(std::move(pair), o);
  if (!a) return a.error();
  const double dt = a->performers[0].motion.frame_time;
  double sum = 0.0;
  for (const DtwStep& s : a->alignments[1].path) {
    const double truth = warp.source_time(s.j * dt) / dt;
    sum += (s.i - truth) * (s.i - truth);
  }
  return std::sqrt(sum / static_cast<double>(a->alignments[1].path.size()));
}

MovementCoverage movement_coverage(const Analysis& a, int k, BoundaryMethod method,
                                   double min_height, double min_prominence) {
  MovementCoverage out;
  const std::span<const double> speed = a.body.speed_of(k);
  const std::vector<int>& frames = method_frames(a, k, method);
  std::vector<int> peak_segment;
  for (const CurvePeak& p : persistent_peaks(speed)) {
    if (p.height < min_height || p.persistence < min_prominence * p.height) continue;
    ++out.clear_peaks;
    peak_segment.push_back(
        static_cast<int>(std::upper_bound(frames.begin(), frames.end(), p.index) - frames.begin()));
  }
  for (int s : peak_segment)
    if (std::count(peak_segment.begin(), peak_segment.end(), s) == 1) ++out.own_segment;
  const double duration = a.performers[k].motion.duration();
  out.segments_per_second =
      duration > 0.0 ? static_cast<double>(frames.size() >= 2 ? frames.size() - 1 : 0) / duration
                     : 0.0;
  return out;
}

}  // namespace kosei

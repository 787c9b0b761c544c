#include "core/synthesis/synthesis.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <system_error>
#include <thread>

#include "core/synthesis/ratio_edit.h"

namespace kosei {

namespace {

// exp of a rotation vector: (cos(n/2), sin(n/2)/n v) for n = |v|. The styles of neighbouring
// frames differ by small angles, where the Taylor series (to h^10, h = n/2 < 1/8: the first
// omitted term is below 1e-20 of the result) is exact to rounding and much cheaper than sin and
// cos; larger angles use them.
Quat exp_vector(const Vec3& v) {
  const double n2 = v.squaredNorm();
  if (n2 < 0.0625) {
    const double h2 = 0.25 * n2;
    const double c =
        1.0 -
        h2 / 2.0 * (1.0 - h2 / 12.0 * (1.0 - h2 / 30.0 * (1.0 - h2 / 56.0 * (1.0 - h2 / 90.0))));
    const double s =
        0.5 *
        (1.0 -
         h2 / 6.0 * (1.0 - h2 / 20.0 * (1.0 - h2 / 42.0 * (1.0 - h2 / 72.0 * (1.0 - h2 / 110.0)))));
    return Quat(c, v.x() * s, v.y() * s, v.z() * s);
  }
  const double n = std::sqrt(n2);
  const double s = std::sin(0.5 * n) / n;
  return Quat(std::cos(0.5 * n), v.x() * s, v.y() * s, v.z() * s);
}

// Per output joint: 1 when some performer's style of it differs from the identity (or its
// translation style from zero) by more than rounding (1e-15) at some frame. Unanimated joints
// (fingers and eyes in most capture) have no style and skip the style blend.
std::vector<std::uint8_t> styled_joints(const Analysis& a, const SynthesisSetup& s) {
  const int joints = static_cast<int>(s.list_of_joint.size());
  std::vector<std::uint8_t> out(joints, 0);
  for (int k = 0; k < s.performers; ++k) {
    const Decomposition& d = a.performers[k].decomposition;
    for (int j = 0; j < joints; ++j) {
      const int pj = s.performer_joint[static_cast<size_t>(k) * joints + j];
      for (int f = 0; f < d.frame_count && !out[j]; ++f) {
        const size_t i = static_cast<size_t>(f) * d.joint_count + pj;
        const Vec3 t = pj == 0                       ? d.root_style[f]
                       : d.translation_style.empty() ? Vec3::Zero()
                                                     : d.translation_style[i];
        out[j] = d.style[i].vec().norm() > 1e-15 || t.norm() > 1e-15;
      }
    }
  }
  return out;
}

}  // namespace

// --- Synthesiser ---

namespace {

// A segment with at least this many (frame, joint) outputs is evaluated on two threads: about
// 0.25 ms of work at ~110 ns each, several times the cost of starting a thread.
constexpr long long kParallelEvaluations = 2000;

// True when the machine has a second core (asked once).
bool parallel_available() {
  static const bool available = std::thread::hardware_concurrency() >= 2;
  return available;
}

// Where to split `joints` so that both parts hold about half the work: a styled joint (a style
// blend and the output) counts four, an unstyled one (the output only) one. In [1, size).
size_t balanced_split(const std::vector<int>& joints, const std::vector<std::uint8_t>& styled) {
  auto cost = [&](int j) { return styled[static_cast<size_t>(j)] != 0 ? 4 : 1; };
  long long total = 0;
  for (int j : joints) total += cost(j);
  long long sum = 0;
  size_t split = 0;
  while (split + 1 < joints.size() && 2 * (sum + cost(joints[split])) <= total)
    sum += cost(joints[split++]);
  return std::max<size_t>(split, 1);
}

}  // namespace

Synthesiser::Synthesiser(const Analysis& analysis, SynthesisSetup setup)
    : analysis_(&analysis), setup_(std::move(setup)) {
  const Motion& ref = analysis.performers[setup_.reference].motion;
  motion_.skeleton = ref.skeleton;
  motion_.frame_time = ref.frame_time;
  animated_.assign(ref.joint_count(), 0);
  for (int j = 1; j < ref.joint_count(); ++j)
    animated_[j] = setup_.translations && ref.skeleton.has_position_channels(j);
  scratch_.resize(setup_.performers);
  for (StyleScratch& b : style_scratch_) {
    b.samples.resize(setup_.performers);
    b.track.resize(setup_.performers);
  }
  const size_t per_joint = static_cast<size_t>(setup_.performers) * ref.joint_count();
  sources_.resize(per_joint);
  track_.resize(per_joint);
  arcs_.resize(ref.joint_count());
  styled_ = styled_joints(analysis, setup_);
  for (const PerformerAnalysis& p : analysis.performers) {
    const Decomposition& d = p.decomposition;
    const size_t joints = static_cast<size_t>(d.joint_count);
    std::vector<Vec3>& delta = style_deltas_.emplace_back(d.style.size(), Vec3::Zero());
    for (size_t i = 0; i + joints < d.style.size(); ++i)
      delta[i] = quat_log(d.style[i].conjugate() * d.style[i + joints]);
  }
}

Result<Synthesiser> Synthesiser::create(const Analysis& analysis, const BlendRatios& ratios) {
  auto setup = synthesis_setup(analysis);
  if (!setup) return setup.error();
  if (Status p = validate_ratios(ratios, setup->shape); !p) return p.error();
  Synthesiser s(analysis, std::move(setup.value()));
  s.ratios_ = ratios;
  s.frames_ = s.blended_frames(ratios);
  s.resize_frames(blend_frame_count(s.frames_[0].back()));
  s.keys_.resize(s.motion_.joint_count());
  for (size_t l = 0; l < s.setup_.lists.size(); ++l) {
    const int boundaries = s.setup_.lists[l].boundary_count();
    for (int j : s.setup_.joints_of_list[l]) s.keys_[j].resize(boundaries);
    for (int b = 0; b < boundaries; ++b) s.blend_keys(static_cast<int>(l), b);
  }
  for (size_t l = 0; l < s.setup_.lists.size(); ++l)
    for (int seg = 0; seg < s.setup_.lists[l].segment_count(); ++seg)
      s.evaluate_segment(static_cast<int>(l), seg, true);
  s.work_.resized = true;
  return s;
}

std::vector<std::vector<double>> Synthesiser::blended_frames(const BlendRatios& r) const {
  const int k = setup_.performers;
  double least = 0.0;
  for (const CorrespondingBoundaries& c : setup_.lists) {
    const std::vector<double> minimum = minimum_segment_lengths(c.frames, k);
    least = std::max(least, std::accumulate(minimum.begin(), minimum.end(), 0.0));
  }
  const double last =
      blended_last_frame(setup_.lists[0].frames, r.body.stop_time, k, static_cast<int>(least));
  std::vector<std::vector<double>> out;
  for (size_t l = 0; l < setup_.lists.size(); ++l)
    out.push_back(blend_boundary_frames(setup_.lists[l].frames,
                                        list_ratios(r, static_cast<int>(l)).stop_time, k, last));
  return out;
}

Status Synthesiser::update(const BlendRatios& ratios) {
  if (Status p = validate_ratios(ratios, setup_.shape); !p) return p.error();
  work_ = {};
  const BlendRatios old = std::move(ratios_);
  ratios_ = ratios;
  const std::vector<std::vector<double>> old_frames = std::move(frames_);
  frames_ = blended_frames(ratios);
  const int frame_count = blend_frame_count(frames_[0].back());
  if (frame_count != motion_.frame_count) {
    resize_frames(frame_count);
    work_.resized = true;
  }
  const bool gain_changed = old.style_gain != ratios.style_gain;
  const int k = setup_.performers;
  for (size_t l = 0; l < setup_.lists.size(); ++l) {
    const int list = static_cast<int>(l);
    const ListRatios& before = list_ratios(old, list);
    const ListRatios& now = list_ratios(ratios_, list);
    const int boundaries = setup_.lists[l].boundary_count();
    std::vector<char> pose(boundaries), moved(boundaries);
    for (int b = 0; b < boundaries; ++b) {
      pose[b] = !std::ranges::equal(entry_weights(before.stop_pose, b, k),
                                    entry_weights(now.stop_pose, b, k));
      moved[b] = old_frames[l][b] != frames_[l][b];
      if (pose[b] || moved[b]) blend_keys(list, b);
    }
    for (int s = 0; s + 1 < boundaries; ++s) {
      const bool style =
          gain_changed || moved[s] || moved[s + 1] ||
          !std::ranges::equal(entry_weights(before.style, s, k), entry_weights(now.style, s, k));
      if (style || pose[s] || pose[s + 1]) evaluate_segment(list, s, style);
    }
  }
  return Ok{};
}

void Synthesiser::resize_frames(int frame_count) {
  const size_t n = static_cast<size_t>(frame_count) * motion_.joint_count();
  motion_.frame_count = frame_count;
  motion_.rotations.resize(n, Quat::Identity());
  motion_.root_positions.resize(frame_count, Vec3::Zero());
  if (setup_.translations) motion_.translations.resize(n, Vec3::Zero());
  style_.resize(n, Quat::Identity());
  translation_style_.resize(n, Vec3::Zero());
}

void Synthesiser::blend_keys(int list, int b) {
  const int k_count = setup_.performers;
  const int joints = motion_.joint_count();
  const CorrespondingBoundaries& c = setup_.lists[list];
  const std::span<const double> w = entry_weights(list_ratios(ratios_, list).stop_pose, b, k_count);
  std::vector<Quat> tilts(k_count);
  for (int j : setup_.joints_of_list[list]) {
    BoundaryKey out;
    out.frame = frames_[list][b];
    out.translation = Vec3::Zero();
    for (int k = 0; k < k_count; ++k) {
      const size_t kj = static_cast<size_t>(k) * joints + j;
      const Decomposition& d = analysis_->performers[k].decomposition;
      const BoundaryKey& key =
          d.keys[setup_.performer_joint[kj]][c.key_index[static_cast<size_t>(b) * k_count + k]];
      scratch_[k] = key.rotation;
      tilts[k] = key.tilt;
      out.heading += w[k] * (key.heading + setup_.heading_offset[kj]);
      out.translation += w[k] * key.translation;
    }
    if (setup_.heading_joint[j]) {
      out.tilt = blend_rotations(tilts, w);
      out.rotation = join_heading({out.heading, out.tilt});
    } else {
      out.rotation = out.tilt = blend_rotations(scratch_, w);
    }
    keys_[j][b] = out;
  }
}

Synthesiser::Arc Synthesiser::make_arc(const Quat& a, const Quat& b) {
  Arc arc{a, quat_same_hemisphere(b, a), 0.0, 0.0};
  arc.theta = std::acos(std::min(1.0, quat_dot(arc.a, arc.b)));
  arc.sin_theta = std::sin(arc.theta);
  return arc;
}

Quat Synthesiser::arc_at(const Arc& arc, double t) {
  if (arc.theta < 1e-6) return Quat(arc.a.coeffs() * (1.0 - t) + arc.b.coeffs() * t).normalized();
  const double wa = std::sin((1.0 - t) * arc.theta) / arc.sin_theta;
  const double wb = std::sin(t * arc.theta) / arc.sin_theta;
  return Quat(arc.a.coeffs() * wa + arc.b.coeffs() * wb).normalized();
}

void Synthesiser::evaluate_segment(int list, int s, bool style) {
  const std::vector<double>& e = frames_[list];
  const int segments = static_cast<int>(e.size()) - 1;
  const int t0 = s == 0 ? 0 : static_cast<int>(std::ceil(e[s]));
  const int t1 = s + 1 == segments ? motion_.frame_count : static_cast<int>(std::ceil(e[s + 1]));
  const std::vector<int>& joints = setup_.joints_of_list[list];
  for (int j : joints) {
    arcs_[j] = make_arc(keys_[j][s].rotation, keys_[j][s + 1].rotation);
    if (style) start_styles(list, s, j);
  }
  const long long n = static_cast<long long>(t1 - t0) * static_cast<long long>(joints.size());
  const std::span<const int> all(joints);
  const size_t split = n >= kParallelEvaluations && parallel_available() && joints.size() >= 2
                           ? balanced_split(joints, styled_)
                           : joints.size();
  bool done = false;
  if (split < joints.size()) {
    try {
      std::thread other(
          [&] { evaluate_joints(list, s, style, t0, t1, all.subspan(split), style_scratch_[1]); });
      evaluate_joints(list, s, style, t0, t1, all.first(split), style_scratch_[0]);
      other.join();
      done = true;
    } catch (const std::system_error&) {  // no thread could be started: the one thread does all
    }
  }
  if (!done) evaluate_joints(list, s, style, t0, t1, all, style_scratch_[0]);
  work_.evaluated += n;
  if (style) work_.styles_blended += n;
}

void Synthesiser::evaluate_joints(int list, int s, bool style, int t0, int t1,
                                  std::span<const int> joints, StyleScratch& scratch) {
  // Frame by frame, joints inner: the frames x joints arrays are read and written in order.
  for (int t = t0; t < t1; ++t)
    for (int j : joints) {
      if (style) evaluate_style(list, s, t, j, scratch);
      evaluate_output(s, t, j);
    }
}

void Synthesiser::start_styles(int list, int s, int j) {
  const int k_count = setup_.performers;
  const int joints = motion_.joint_count();
  const CorrespondingBoundaries& c = setup_.lists[list];
  const double length = frames_[list][s + 1] - frames_[list][s];
  for (int k = 0; k < k_count; ++k) {
    const Decomposition& d = analysis_->performers[k].decomposition;
    const size_t kj = static_cast<size_t>(k) * joints + j;
    const int pj = setup_.performer_joint[kj];
    Source& src = sources_[kj];
    src.f0 = c.frames[static_cast<size_t>(s) * k_count + k];
    src.f1 = c.frames[static_cast<size_t>(s + 1) * k_count + k];
    src.scale = length > 0.0 ? (src.f1 - src.f0) / length : 0.0;
    src.style = d.style.data() + pj;
    src.delta = style_deltas_[k].data() + pj;
    src.stride = d.joint_count;
    src.translation = nullptr;
    if (pj == 0) {
      src.translation = d.root_style.data();
      src.translation_stride = 1;
    } else if (!d.translation_style.empty()) {
      src.translation = d.translation_style.data() + pj;
      src.translation_stride = d.joint_count;
    }
    track_[kj] = Quat::Identity();
  }
}

Synthesiser::StyleSample Synthesiser::sample_style(const Source& src, double dt) const {
  const double x =
      std::clamp(src.f0 + dt * src.scale, static_cast<double>(src.f0), static_cast<double>(src.f1));
  int i0 = static_cast<int>(std::floor(x));
  double a = x - i0;
  if (i0 >= src.f1) {
    i0 = src.f1;
    a = 0.0;
  }
  const size_t at = static_cast<size_t>(i0);
  StyleSample out{src.style[at * src.stride], Vec3::Zero()};
  if (src.translation != nullptr) out.translation = src.translation[at * src.translation_stride];
  if (a == 0.0) return out;
  // slerp_shortest(style[i0], style[i0 + 1], a) = style[i0] * exp(a * delta[i0]).
  out.rotation = out.rotation * exp_vector(a * src.delta[at * src.stride]);
  if (src.translation != nullptr)
    out.translation =
        (1.0 - a) * out.translation + a * src.translation[(at + 1) * src.translation_stride];
  return out;
}

void Synthesiser::evaluate_style(int list, int s, int t, int j, StyleScratch& scratch) {
  const int k_count = setup_.performers;
  const size_t joints = static_cast<size_t>(motion_.joint_count());
  const size_t i = t * joints + j;
  const double gain = ratios_.style_gain;
  if (gain == 0.0 || !styled_[j]) {
    style_[i] = Quat::Identity();
    translation_style_[i] = Vec3::Zero();
    return;
  }
  const std::span<const double> w = entry_weights(list_ratios(ratios_, list).style, s, k_count);
  const double dt = t - frames_[list][s];
  Vec3 translation = Vec3::Zero();
  for (int k = 0; k < k_count; ++k) {
    const StyleSample sample = sample_style(sources_[k * joints + j], dt);
    scratch.samples[k] = sample.rotation;
    translation += w[k] * sample.translation;
  }
  // track_ holds performer-major state; gather this joint's K entries.
  for (int k = 0; k < k_count; ++k) scratch.track[k] = track_[k * joints + j];
  const Quat blended = blend_rotations_tracked(scratch.samples, w, scratch.track);
  for (int k = 0; k < k_count; ++k) track_[k * joints + j] = scratch.track[k];
  if (gain == 1.0) {
    style_[i] = blended;
    translation_style_[i] = translation;
  } else {
    style_[i] = quat_slerp_shortest(Quat::Identity(), blended, gain);
    translation_style_[i] = gain * translation;
  }
}

void Synthesiser::evaluate_output(int s, int t, int j) {
  const size_t i = static_cast<size_t>(t) * motion_.joint_count() + j;
  const BoundaryKey& a = keys_[j][s];
  const BoundaryKey& b = keys_[j][s + 1];
  // A zero-length segment (see minimum_segment_lengths()) holds a frame only at the very end,
  // where both its keys are the same performer's key.
  const double u =
      b.frame > a.frame ? std::clamp(segment_parameter(t, a.frame, b.frame), 0.0, 1.0) : 1.0;
  const Quat basic =
      setup_.heading_joint[j] ? basic_key_rotation(a, b, u, true) : arc_at(arcs_[j], u);
  motion_.rotations[i] = (basic * style_[i]).normalized();
  const Vec3 translation =
      basic_translation(a.translation, b.translation, u) + translation_style_[i];
  if (j == 0)
    motion_.root_positions[t] = translation;
  else if (setup_.translations)
    motion_.translations[i] = animated_[j] ? translation : motion_.skeleton.offsets[j];
}

Result<Motion> synthesise(const Analysis& analysis, const BlendRatios& ratios) {
  auto s = Synthesiser::create(analysis, ratios);
  if (!s) return s.error();
  return s->motion();
}

}  // namespace kosei

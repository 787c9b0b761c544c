// Synthesis (section 4.4, NOTES "Synthesis (4.4)"): a new motion from K >= 2 analysed performers
// and the user's ratios (blend_ratios.h).
//
// For every boundary list (the body's, and each limb's in per-part mode) and every boundary b:
//  1. stop time:  e_b = sum_k w_k f_k,b, a real frame (not rounded), so the new segment between b
//     and b + 1 lasts T_E = sum_k w_k T_k frames when both boundaries use the same weights;
//  2. stop pose:  every joint's rotation blended by blend_rotations() (slerp on the shorter arc for
//     K = 2), translations (the root position) by sum_k w_k p_k, and for the heading joints of the
//     decomposition (root down to the waist) the unwrapped heading blended linearly as an angle
//     and the tilt by blend_rotations(), so a blend of two 270-degree turns is a 270-degree turn.
// Then every output frame t (an integer) of segment [e_s, e_s+1] and every joint:
//  3. style: u = (t - e_s) / (e_s+1 - e_s); performer k's style is read at its own frame
//     x_k = f_k,s + u (f_k,s+1 - f_k,s), interpolated between the two frames around it by slerp
//     (translation styles by lerp), blended with the segment's style weights by
//     blend_rotations_tracked() (continuous along the segment even where two styles pass half a
//     turn apart), raised to the style gain (slerp from the identity), and applied to the basic
//     motion of the new segment:
//         E(t) = E^B(t) * slerp(identity, blend_k(C_k'^S(t)), gain)                   (eq. 10)
//     where E^B is basic_key_rotation() between the blended keys (decomposition.h), and the root
//     and joint translations are E^B_p(t) + gain * sum_k w_k C_k'^S_p(t). Joints without a style
//     for any performer (|style - identity| below 1e-15 everywhere: unanimated fingers, eyes)
//     skip the style blend.
//
// Boundary frames: e_0 = 0; the last boundary of every list is the body's last stop time, blended
// like the others and kept real. The output samples the blend at every frame t = 0, 1, ... up to
// it: blend_frame_count() frames, the last at floor(e_last) (within 1e-9, the rounding of the
// weighted sum). It is not rounded to a frame because the whole last segment would then be
// resampled whenever the rounded value changed: a jump in the middle of a slider's path, 8% of the
// body height on the Bandai walks (273 and 250 frames) and 0.9% on the demo pair. With a real end
// a slider only adds or removes the final frame, where the blend reaches its end (u = 1), and
// every other frame moves continuously with the ratios.
// Interior boundaries then are made increasing with segments of at least a minimum length:
// forward e_b = max(e_b, e_b-1 + m_b-1), backward e_b = min(e_b, e_b+1 - m_b) (and the last
// frame is at least the sum of the minimum lengths). The minimum m_s is one frame, so boundaries
// are strictly increasing, except in a segment that has zero length for some performer (a
// restored boundary, see below), where it is 0: then every ratio on that performer still gives
// it back exactly. With every ratio in [0, 1] the rule only acts where neighbouring boundaries'
// weights differ a lot; with extrapolated ratios it keeps the blend well defined.
//
// Correspondence: boundary b of a list is the same segmentation boundary (timeline position) for
// every performer. The analysis drops a performer's boundary that would repeat its previous frame
// (boundary_frames()); synthesis restores such a boundary as a zero-length segment of that
// performer (its style there is the boundary's, the identity), and merges boundaries that every
// performer dropped.
//
// Exactness: every ratio on performer k gives back performer k's prepared motion
// (PerformerAnalysis::motion) to rounding (about 1e-15 rad): e_b are then k's integer stop
// frames, every style is read exactly on one of k's frames, and a blend with weight 1 returns
// its input bit for bit, so the output is recompose() of k's decomposition.
//
// The output skeleton, frame time and channel layout are the reference performer's prepared
// motion's (the reference skeleton after link-length normalisation); other performers' joints are
// matched by name.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/analysis/decomposition.h"
#include "core/base/result.h"
#include "core/model/motion.h"
#include "core/synthesis/blend_ratios.h"

namespace kosei {

// --- Blending formulas --------------------------------------------------------------------------

// The weighted blend of unit rotations q_k with weights w_k summing to 1 (any sign: extrapolation).
// Base m = the rotation with the largest weight (the first of equals). For K = 2 the result is
// m * (m^-1 q_o)^w_o along the shorter arc, i.e. quat_slerp_shortest(m, q_o, w_o) to rounding
// (slerp is symmetric, so the choice of base does not matter). For K > 2 it iterates
// m <- m * exp(sum_k w_k log(m^-1 q_k)) (each log on the shorter arc: the hemisphere flip) until
// the step is below 1e-13 rad or after 32 steps: the weighted Karcher mean, which does not depend
// on the base and reduces to slerp when only two weights are non-zero. Weight 1 on one input (the
// others 0) returns that input bit for bit. Preconditions: q.size() == w.size() >= 1.
Quat blend_rotations(std::span<const Quat> q, std::span<const double> w);

// blend_rotations() as one step of a sequence (the styles along a segment): each q_k is first put
// on the hemisphere of previous[k], its value at the previous step (then updated to it), and the
// logs are not flipped onto the shorter arc. The blend then follows its inputs continuously where
// two of them pass half a turn apart, where the shorter arc jumps to the other side (salsa: the
// dancers' shoulder styles are 130 degrees and nearly opposite in one segment). Start a sequence
// with previous = identity when its inputs start near the identity (styles do, at a boundary).
// Weight 1 on one input (the others 0) returns that input bit for bit, as blend_rotations().
// Preconditions: q.size() == w.size() == previous.size() >= 1.
Quat blend_rotations_tracked(std::span<const Quat> q, std::span<const double> w,
                             std::span<Quat> previous);

// The minimum length of every segment of a list (frames: boundaries x K, entry-major): 1 frame,
// or 0 where some performer's segment has zero length.
std::vector<double> minimum_segment_lengths(std::span<const int> frames, int performers);

// Blended boundary frames of one list: e_b = sum_k w_k,b frames[b][k], then the rules above with
// `last` as the last boundary (its own weights ignored). frames is boundaries x K (entry-major),
// weights likewise. Preconditions: at least 2 boundaries, last >= the sum of the minimum
// segment lengths.
std::vector<double> blend_boundary_frames(std::span<const int> frames,
                                          std::span<const double> weights, int performers,
                                          double last);

// The output's last boundary: the body's last stop time blended (a real frame, not rounded), at
// least `least` (the largest sum of minimum segment lengths of any list). frames and weights as
// above for the body's list.
double blended_last_frame(std::span<const int> frames, std::span<const double> weights,
                          int performers, int least);

// The number of output frames for the last boundary `last` (>= 0): floor(last) + 1, counting a
// last boundary within 1e-9 below an integer as that integer (the weighted sum of equal integer
// last frames can fall just short of them).
int blend_frame_count(double last);

// --- Correspondence -----------------------------------------------------------------------------

// One boundary list's correspondence across the performers.
struct CorrespondingBoundaries {
  int performers = 0;
  // Boundary b's frame of performer k at [b * K + k]: per performer non-decreasing, 0 first and
  // its last frame last; no two consecutive boundaries equal for every performer.
  std::vector<int> frames;
  // The index of that boundary among performer k's own boundary keys (Decomposition::keys of the
  // list's joints), same layout.
  std::vector<int> key_index;
  int boundary_count() const {
    return performers > 0 ? static_cast<int>(frames.size()) / performers : 0;
  }
  int segment_count() const { return boundary_count() - 1; }
};

// What synthesis reads from an analysis besides the decompositions, gathered once.
struct SynthesisSetup {
  int performers = 0;
  int reference = 0;
  // [0]: the body's list; in per-part mode then one per kLimbParts entry.
  std::vector<CorrespondingBoundaries> lists;
  // Per output joint (the reference's joint order): its list.
  std::vector<int> list_of_joint;
  // Per list: its output joints, increasing.
  std::vector<std::vector<int>> joints_of_list;
  // [k * J + j]: the joint of performer k with the name of output joint j.
  std::vector<int> performer_joint;
  // [k * J + j]: a multiple of 2 pi added to performer k's headings of heading joint j, so that
  // its first boundary's heading lies within pi of the reference's (0 for the reference and for
  // joints without heading).
  std::vector<double> heading_offset;
  std::vector<std::uint8_t> heading_joint;  // per output joint, from the reference's decomposition
  bool translations = false;                // the output animates joint translations
  RatioShape shape;
};

// Builds the setup. Errors: performers whose joints do not match the reference's by name, whose
// decomposition does not match their boundary lists or whose heading joints differ, boundary
// lists that cannot be put into correspondence (the analysis changed).
Result<SynthesisSetup> synthesis_setup(const Analysis& analysis);

// The shape of the ratios an analysis takes (synthesis_setup(analysis)->shape).
Result<RatioShape> ratio_shape(const Analysis& analysis);

// --- Synthesis ----------------------------------------------------------------------------------

// The blend of `analysis` with `ratios` (see above). Errors: synthesis_setup() errors, and
// validate_ratios() against the analysis's shape.
Result<Motion> synthesise(const Analysis& analysis, const BlendRatios& ratios);

// Synthesis kept up to date under ratio changes, for interactive editing: holds the blended
// boundary frames, the blended keys, the blended (gained) styles and the output, and update()
// takes the new ratios, finds what changed against the current ones and recomputes only the
// segments whose inputs changed. The output of a segment (in the joints of its list) is the same
// pure function of its two boundary frames and keys, its style weights and the gain, and
// segments are always recomputed whole (the style blend follows hemispheres along a segment),
// so an update gives bit for bit the motion synthesise() gives for the new ratios.
//
// What a change recomputes, in the lists (and so the joints) it belongs to:
//  * stop pose at boundary b: the keys at b, then the basic motion of segments b - 1 and b (the
//    cached styles are kept: they do not depend on poses);
//  * style of segment s, or the gain (every segment): the style and output of those segments;
//  * stop time of boundary b: the segments on either side of every boundary whose clamped frame
//    moved (b, and neighbours pushed by the minimum segment length). Stop times are absolute
//    frames, so later segments do not move. The body's last stop time moves the last boundary of
//    every list, so the last segment of every list is recomputed; only it changes the output's
//    length: the arrays are then cut or extended at the end (frame-major, earlier frames stay in
//    place).
// A segment of 2,000 (frame, joint) outputs or more is computed on two threads, its joints split
// between them (each output is the same computation, so the bits do not depend on it).
// The Analysis must outlive the Synthesiser and stay unchanged.
class Synthesiser {
 public:
  // How much the last create() or update() computed.
  struct Work {
    long long evaluated = 0;       // (frame, joint) outputs recomputed
    long long styles_blended = 0;  // of which also their style recomputed
    bool resized = false;          // the frame count changed
  };

  // Synthesises `ratios` in full. Errors as synthesise().
  static Result<Synthesiser> create(const Analysis& analysis, const BlendRatios& ratios);

  // Moves to `ratios`, recomputing what changed since the current ratios (see above). On error
  // (validate_ratios() fails) the state is unchanged.
  Status update(const BlendRatios& ratios);

  const Motion& motion() const { return motion_; }
  const BlendRatios& ratios() const { return ratios_; }
  const SynthesisSetup& setup() const { return setup_; }
  // The blended boundary frames of list `list` (index into setup().lists): increasing (strictly,
  // but for zero-length segments: see minimum_segment_lengths()), 0 first, the real last boundary
  // last (blend_frame_count() of it is motion().frame_count).
  const std::vector<double>& boundary_frames(int list) const { return frames_[list]; }
  // Per output joint, its blended stop poses at its list's boundary_frames() (BoundaryKey::frame
  // set to them): the keys of a Decomposition of the output.
  const std::vector<std::vector<BoundaryKey>>& keys() const { return keys_; }
  const Work& last_work() const { return work_; }

 private:
  // The joint and segment being evaluated: per performer its frames, its frames per output
  // frame, and its style columns (frames apart by the strides).
  struct Source {
    int f0 = 0, f1 = 0;
    double scale = 1.0;
    const Quat* style = nullptr;
    const Vec3* delta = nullptr;  // style_deltas_ of the same joint
    size_t stride = 0;
    const Vec3* translation = nullptr;  // null: no translation style
    size_t translation_stride = 0;
  };
  struct StyleSample {
    Quat rotation;
    Vec3 translation;
  };
  // quat_slerp_shortest(a, b, t) for many t: the same operations (so the same bits), with the
  // hemisphere flip, the angle and its sine computed once.
  struct Arc {
    Quat a, b;  // b on a's hemisphere
    double theta = 0.0, sin_theta = 0.0;
  };
  static Arc make_arc(const Quat& a, const Quat& b);
  static Quat arc_at(const Arc& arc, double t);

  Synthesiser(const Analysis& analysis, SynthesisSetup setup);
  // The blended boundary frames of every list for `ratios`.
  std::vector<std::vector<double>> blended_frames(const BlendRatios& ratios) const;
  void resize_frames(int frame_count);
  // Blends the keys of list `list` at boundary b for all its joints.
  void blend_keys(int list, int b);
  // Recomputes the output of segment s of list `list` (and its styles first when `style`).
  void evaluate_segment(int list, int s, bool style);
  // Prepares sources_ and track_ for the styles of joint j in segment s.
  void start_styles(int list, int s, int j);
  // A performer's style at dt frames after the start of the output segment: at its frame
  // f0 + dt * scale, between its two frames around it by slerp (lerp for translations).
  StyleSample sample_style(const Source& src, double dt) const;
  // Per-thread buffers of evaluate_style(): one rotation per performer each.
  struct StyleScratch {
    std::vector<Quat> samples;
    std::vector<Quat> track;  // one joint's entries of track_
  };
  // The blended, gained style of joint j at frame t of segment s (frames in increasing order
  // after start_styles(): the blend tracks hemispheres from frame to frame).
  void evaluate_style(int list, int s, int t, int j, StyleScratch& scratch);
  // evaluate_style() (when `style`) and evaluate_output() of frames [t0, t1) of segment s for
  // `joints` (a part of the list's joints).
  void evaluate_joints(int list, int s, bool style, int t0, int t1, std::span<const int> joints,
                       StyleScratch& scratch);
  // The output of joint j at frame t of segment s from the keys and the cached style.
  void evaluate_output(int s, int t, int j);

  const Analysis* analysis_ = nullptr;
  SynthesisSetup setup_;
  BlendRatios ratios_;
  std::vector<std::vector<double>> frames_;     // per list
  std::vector<std::vector<BoundaryKey>> keys_;  // per output joint
  std::vector<Quat> style_;                     // frames x joints: blended style after the gain
  std::vector<Vec3> translation_style_;         // frames x joints: after the gain (joint 0: root)
  Motion motion_;
  std::vector<std::uint8_t> animated_;  // per output joint: its translation is animated
  std::vector<std::uint8_t> styled_;    // per output joint: some performer has a style for it
  std::vector<Quat> scratch_;           // one rotation per performer
  // Per performer, frames x joints: quat_log(style(f)^-1 style(f + 1)), the shorter arc from one
  // frame's style to the next (zero on the last frame), for slerps between frames.
  std::vector<std::vector<Vec3>> style_deltas_;
  // Per performer and output joint ([k * J + j]) in the segment being evaluated: its style
  // source and its blend_rotations_tracked() state.
  std::vector<Source> sources_;
  std::vector<Quat> track_;
  // evaluate_segment() splits a large segment's joints between this thread and one more, each
  // with its own buffers; every (frame, joint) output is the same computation either way.
  std::array<StyleScratch, 2> style_scratch_;
  std::vector<Arc> arcs_;  // per output joint: its basic rotation in the segment
  Work work_;
};

}  // namespace kosei

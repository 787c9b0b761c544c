// kosei-cli blend: analyse the inputs, blend them with uniform ratios or a session's, write the
// blend as BVH or glTF with its feet cleaned (foot_cleanup.h; --no-contact-cleanup turns it off),
// and print a short JSON summary with foot sliding and floor penetration (contact_metrics.h).
#include "cli/blend_command.h"

#include <iostream>
#include <nlohmann/json.hpp>
#include <tuple>

#include "cli/analysis_args.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/contacts/blend_output.h"
#include "core/formats/motion_io.h"
#include "core/session/blend_json.h"
#include "core/session/session.h"
#include "core/synthesis/ratio_settings.h"
#include "core/synthesis/synthesis.h"

namespace kosei::cli {

const std::string kBlendUsage =
    std::string(
        "usage: kosei-cli blend A B [C ...] [analysis options] [--session S.json]\n"
        "                 [--stop-time R] [--stop-pose R] [--style R] [--style-gain G]\n"
        "                 [--save-session S.json] [--no-contact-cleanup] -o OUT\n"
        "  -o OUT                 the blend, .bvh, .glb or .gltf (never one of the inputs)\n"
        "  --stop-time R          performer A's ratio for every stop time (1 = A, 0 = B; for\n"
        "  --stop-pose R          three or more inputs the others share 1 - R equally);\n"
        "  --style R              from -1 to 2, outside [0, 1] exaggerates; default: an equal\n"
        "                         blend, or the session's ratios\n"
        "  --style-gain G         0 = basic motion only, 1 = as blended (default), up to 3\n"
        "  --session S.json       inputs, analysis options and ratios from a session; files,\n"
        "                         options and ratios given on the command line replace them\n"
        "                         (the session's ratios must fit the analysis unless all three\n"
        "                         are given)\n"
        "  --save-session S.json  write the inputs, options and ratios used\n"
        "  --no-contact-cleanup   keep the blend's feet as blended (default: planted feet are\n"
        "                         pinned during the contacts the performers make, fading out\n"
        "                         within 0.05 of a single performer, so ratio 1 gives A as\n"
        "                         captured; the summary's \"contacts\" reports foot sliding and\n"
        "                         floor penetration)\n") +
    kAnalysisUsage;

namespace {

// Checks that the ratio options given are numbers in range; false and `error` otherwise.
bool check_ratio_options(const Args& args, std::string& error) {
  const std::tuple<const char*, double, double> ranges[] = {
      {"--stop-time", kMinBlendWeight, kMaxBlendWeight},
      {"--stop-pose", kMinBlendWeight, kMaxBlendWeight},
      {"--style", kMinBlendWeight, kMaxBlendWeight},
      {"--style-gain", kMinStyleGain, kMaxStyleGain}};
  for (const auto& [name, lo, hi] : ranges) {
    auto v = args.value(name);
    if (!v) continue;
    auto d = parse_double(*v);
    if (!d || !(*d >= lo && *d <= hi)) {
      error = std::string(name) + " needs a number from " + nlohmann::json(lo).dump() + " to " +
              nlohmann::json(hi).dump() + ", got '" + *v + "'";
      return false;
    }
  }
  return true;
}

// The analysis options: the session's (or the defaults), with every option given on the command
// line replacing the session's. Sets `error` on a bad option; `skeleton_path` to the reference
// skeleton's file, if any.
std::optional<AnalysisOptions> merged_options(const Args& args, const Session* session, int count,
                                              std::string& skeleton_path, std::string& error) {
  auto given = analysis_options(args, count, error);
  if (!given) return std::nullopt;
  if (!session) {
    skeleton_path = args.value("--reference-skeleton").value_or("");
    return given;
  }
  AnalysisOptions o = session->options;
  if (args.has("--mirror")) o.mirrored = given->mirrored;
  if (args.has("--reference")) o.reference = given->reference;
  if (args.has("--effector")) o.effectors = given->effectors;
  if (args.has("--align-on")) o.alignment_effectors = given->alignment_effectors;
  if (args.has("--per-part")) o.per_part = true;
  if (args.has("--alpha")) o.dtw.alpha = given->dtw.alpha;
  if (args.has("--beta")) o.dtw.beta = given->dtw.beta;
  if (args.has("--band")) o.dtw.band = given->dtw.band;
  if (args.has("--segments")) o.mixture.components = given->mixture.components;
  if (args.has("--smoothing")) o.velocity.smoothing_s = given->velocity.smoothing_s;
  for (int k : o.mirrored)
    if (k >= count) {
      error = "the session mirrors input " + std::to_string(k) + ", there are " +
              std::to_string(count) + " inputs";
      return std::nullopt;
    }
  if (args.has("--reference-skeleton")) {
    skeleton_path = *args.value("--reference-skeleton");
    o.reference_skeleton = given->reference_skeleton;
  } else {
    skeleton_path = session->reference_skeleton_path;
    auto loaded = session_analysis_options(*session);
    if (!loaded) {
      error = loaded.error().what();
      return std::nullopt;
    }
    o.reference_skeleton = loaded->reference_skeleton;
  }
  return o;
}

// The ratios: the session's (checked against the analysis; not needed when the command line
// gives all three aspects) or an equal blend, then the command line's uniform ratios and gain
// (apply_ratio_settings(), as the Python module).
Result<BlendRatios> blend_ratios(const Args& args, const RatioShape& shape, const Session* session,
                                 const std::string& session_path) {
  BlendRatios r = equal_ratios(shape);
  const bool all_given = args.has("--stop-time") && args.has("--stop-pose") && args.has("--style");
  if (session && session->ratios) {
    if (all_given) {
      r.style_gain = session->ratios->style_gain;
    } else if (std::string p = problem_of(validate_ratios(*session->ratios, shape)); !p.empty()) {
      return Error{session_path, 0, "its ratios do not fit the analysis: " + p};
    } else {
      r = *session->ratios;
    }
  }
  RatioSettings settings;
  const std::pair<const char*, Aspect> aspects[] = {{"--stop-time", Aspect::StopTime},
                                                    {"--stop-pose", Aspect::StopPose},
                                                    {"--style", Aspect::Style}};
  for (const auto& [name, aspect] : aspects)
    if (auto v = args.value(name))
      settings.master[static_cast<int>(aspect)] = GivenWeights{*parse_double(*v)};
  if (auto g = args.value("--style-gain")) settings.style_gain = *parse_double(*g);
  return apply_ratio_settings(std::move(r), settings);
}

// True when `path` names one of `inputs` (empty entries are ignored).
bool overwrites_input(const std::string& path, const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs)
    if (!in.empty() && same_file(in, path)) return true;
  return false;
}

}  // namespace

ArgSpec blend_arg_spec() {
  ArgSpec spec{{"-o", "--session", "--stop-time", "--stop-pose", "--style", "--style-gain",
                "--save-session"},
               {"--no-contact-cleanup"}};
  add_analysis_args(spec);
  return spec;
}

namespace {

// Sets `error` and returns false, for the checks below.
bool refuse(BlendRequestError& error, std::string message, bool usage = true) {
  error = {std::move(message), usage};
  return false;
}

// The request's files, session and output, before the analysis options; false and `error`.
bool read_files_and_outputs(const Args& args, BlendRequest& r, BlendRequestError& error) {
  const auto out = args.value("-o");
  if (!out) return refuse(error, "blend needs an output file: -o OUT.bvh, .glb or .gltf");
  r.output = *out;
  const std::string ext = file_extension(r.output);
  if (ext != ".bvh" && ext != ".glb" && ext != ".gltf")
    return refuse(error, r.output + ": the output must be .bvh, .glb or .gltf");
  if (!check_ratio_options(args, error.message)) return false;
  r.session_path = args.value("--session").value_or("");
  if (!r.session_path.empty()) {
    auto s = load_session(r.session_path);
    if (!s) return refuse(error, s.error().what(), false);
    r.session = std::move(s.value());
  }
  r.files = args.positional;
  if (r.files.empty() && r.session) r.files = r.session->inputs;
  if (r.files.size() < 2) return refuse(error, "blend needs at least two input files");
  if (r.session && !args.positional.empty() && r.files.size() != r.session->inputs.size())
    return refuse(error, "the session has " + std::to_string(r.session->inputs.size()) +
                             " inputs, the command line gives " + std::to_string(r.files.size()));
  r.save_path = args.value("--save-session").value_or("");
  return true;
}

}  // namespace

std::optional<BlendRequest> blend_request(const Args& args, BlendRequestError& error) {
  BlendRequest r;
  r.args = args;
  if (!read_files_and_outputs(args, r, error)) return std::nullopt;
  auto options = merged_options(args, r.session ? &*r.session : nullptr,
                                static_cast<int>(r.files.size()), r.skeleton_path, error.message);
  if (!options) return std::nullopt;
  r.options = std::move(*options);
  // Nothing written may replace a file the blend is made from (or the other output).
  const std::vector<std::string> sources = {r.session_path, r.skeleton_path};
  if (overwrites_input(r.output, r.files) || overwrites_input(r.output, sources)) {
    error = {r.output + ": refusing to overwrite an input file", false};
    return std::nullopt;
  }
  if (!r.save_path.empty() && (overwrites_input(r.save_path, r.files) ||
                               overwrites_input(r.save_path, {r.skeleton_path, r.output}))) {
    error = {r.save_path + ": refusing to overwrite an input file", false};
    return std::nullopt;
  }
  r.cleanup = !args.has("--no-contact-cleanup") && (!r.session || r.session->contact_cleanup);
  return r;
}

Result<BlendOutcome> run_blend_request(const BlendRequest& r) {
  const Session* session = r.session ? &*r.session : nullptr;
  auto analysis = analyse_files(r.files, r.options);
  if (!analysis) return analysis.error();
  auto shape = ratio_shape(*analysis);
  if (!shape) return shape.error();
  auto ratios = blend_ratios(r.args, *shape, session, r.session_path);
  if (!ratios) return ratios.error();
  if (Status p = validate_ratios(*ratios, *shape); !p) return p.error();

  auto blend = blend_output(*analysis, *ratios, r.cleanup);
  if (!blend) return blend.error();
  const Motion& motion = blend->motion;
  std::vector<std::string> sources = r.files;
  sources.push_back(r.session_path);
  sources.push_back(r.skeleton_path);
  if (Status s = save_motion(motion, r.output, sources); !s) return s.error();
  if (!r.save_path.empty()) {
    Session saved{r.files, r.options, r.skeleton_path, *ratios, r.cleanup};
    saved.options.reference_skeleton.reset();
    if (Status s = save_session(saved, r.save_path); !s) return s.error();
  }
  nlohmann::ordered_json summary;
  summary["output"] = r.output;
  summary["frames"] = motion.frame_count;
  summary["fps"] = motion.fps();
  summary["duration_s"] = motion.duration();
  summary["performers"] = shape->performers;
  summary["segments"] = shape->body_segments;
  summary["synthesis_ms"] = blend->synthesis_ms;
  summary["contacts"] = blend_contacts_json(*analysis, *blend);
  return BlendOutcome{std::move(analysis.value()), std::move(summary)};
}

int run_blend(const std::vector<std::string>& raw) {
  std::string message;
  auto args = parse_args(raw, blend_arg_spec(), message);
  if (!args) return usage_error(message, kBlendUsage);
  BlendRequestError error;
  auto request = blend_request(*args, error);
  if (!request) return error.usage ? usage_error(error.message, kBlendUsage) : fail(error.message);
  auto outcome = run_blend_request(*request);
  if (!outcome) return fail(outcome.error().what());
  std::cout << outcome->summary.dump(2) << "\n";
  return 0;
}

}  // namespace kosei::cli

// kosei-cli stability: the segmentation's stability figures (core/study/segmentation_study.h) as
// JSON.
#include <iostream>
#include <sstream>

#include "cli/analysis_args.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/study/segmentation_study.h"
#include "nlohmann/json.hpp"

namespace kosei::cli {

namespace {

using Json = nlohmann::ordered_json;

const std::string kUsage =
    std::string(
        "usage: kosei-cli stability partners TAKE TAKE [TAKE ...] [--group N] [--tolerance S]\n"
        "                          [--confident C] [analysis options] [-o out.json]\n"
        "       kosei-cli stability variants A B [C ...] [--warped K] [--warp-seeds 1,2,3]\n"
        "                          [--noise 0,1,2,4,6] [--noise-seed S] [--rates 120,60,30]\n"
        "                          [--tempo 2,3] [--tolerance S] [--details] [analysis options]\n"
        "                          [-o out.json]\n"
        "partners: every take analysed with every group of N - 1 others (default N = 2), each "
        "take's\n"
        "  stop times compared across its groups (mean pairwise F1 within --tolerance, default\n"
        "  0.1 s; also over the boundaries of confidence >= --confident, default 0.5).\n"
        "variants: the inputs analysed as given and changed (performer K, default 1, time-warped\n"
        "  with each seed; noise in mm on every performer; resampled to each rate; slowed down by\n"
        "  each factor, all performers and performer 0 alone), every performer's stop times "
        "mapped\n"
        "  back and compared with the original's (precision and recall within --tolerance, "
        "default\n"
        "  0.05 s of original time); with warps, the DTW's recovery of each warp (RMS frames);\n"
        "  --details adds every performer's stop times (s, mapped back) and confidences.\n"
        "Both the mixture's boundaries and the speed-minima baseline's are reported.\n") +
    kAnalysisUsage;

std::optional<std::vector<double>> number_list(const Args& args, const std::string& name,
                                               std::vector<double> fallback, std::string& error) {
  auto v = args.value(name);
  if (!v) return fallback;
  std::vector<double> out;
  std::stringstream in(*v);
  for (std::string item; std::getline(in, item, ',');) {
    auto d = parse_double(item);
    if (!d) {
      error = name + " needs numbers separated by commas, got '" + *v + "'";
      return std::nullopt;
    }
    out.push_back(*d);
  }
  return out;
}

Json agreement_json(const BoundaryAgreement& a) {
  return {{"precision", a.precision()},
          {"recall", a.recall()},
          {"matched", a.matched},
          {"found", a.found},
          {"reference", a.reference}};
}

Json method_json(const MethodStability& m) {
  Json takes = Json::array();
  for (const TakeStability& t : m.takes)
    takes.push_back({{"name", t.name},
                     {"analyses", t.analyses},
                     {"boundaries", t.boundaries},
                     {"mean_f1", t.mean_f1},
                     {"confident_share", t.confident_share},
                     {"confident_f1", t.confident_f1},
                     {"confident_strict_f1", t.confident_strict_f1},
                     {"clear_peaks", t.clear_peaks},
                     {"own_segment", t.own_segment},
                     {"segments_per_second", t.segments_per_second}});
  return {{"mean_f1", m.mean_f1},
          {"confident_share", m.confident_share},
          {"confident_f1", m.confident_f1},
          {"confident_strict_f1", m.confident_strict_f1},
          {"clear_peak_share", m.clear_peak_share},
          {"segments_per_second", m.segments_per_second},
          {"takes", takes}};
}

Json method_agreement_json(const MethodAgreement& m, bool details) {
  Json performers = Json::array();
  for (size_t k = 0; k < m.performers.size(); ++k) {
    Json p = agreement_json(m.performers[k]);
    if (details) {
      p["stop_times_s"] = m.stops[k].seconds;
      p["confidence"] = m.stops[k].confidence;
    }
    performers.push_back(p);
  }
  Json out = agreement_json(m.total);
  out["performers"] = performers;
  return out;
}

int write_json(const Args& args, const Json& json) {
  const std::string text = json.dump(1) + "\n";
  if (auto out = args.value("-o")) {
    for (const std::string& in : args.positional)
      if (same_file(in, *out)) return fail(*out + ": refusing to overwrite an input file");
    Status s = write_file_atomic(*out, text);
    if (!s) return fail(s.error().what());
    std::cerr << "wrote " << *out << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

int run_partners(const Args& args, const std::vector<std::string>& files,
                 const AnalysisOptions& analysis) {
  PartnerStudyOptions o;
  std::string error;
  if (auto g = args.value("--group")) {
    auto n = parse_int(*g);
    if (!n || *n < 2) return usage_error("--group needs a number >= 2, got '" + *g + "'", kUsage);
    o.group_size = *n;
  }
  for (auto [name, target] :
       {std::pair{"--tolerance", &o.tolerance_s}, std::pair{"--confident", &o.confident}})
    if (auto v = args.value(name)) {
      auto d = parse_double(*v);
      if (!d || *d < 0.0) return usage_error(std::string(name) + " needs a number >= 0", kUsage);
      *target = *d;
    }
  auto takes = load_performances(files);
  if (!takes) return fail(takes.error().what());
  auto study = partner_study(*takes, analysis, o);
  if (!study) return fail(study.error().what());
  return write_json(args, {{"study", "partners"},
                           {"group_size", study->group_size},
                           {"tolerance_s", o.tolerance_s},
                           {"confident", o.confident},
                           {"analyses", study->analyses},
                           {"mixture", method_json(study->mixture)},
                           {"speed_minima", method_json(study->speed_minima)}});
}

int run_variants(const Args& args, const std::vector<std::string>& files,
                 const AnalysisOptions& analysis) {
  std::string error;
  const auto seeds = number_list(args, "--warp-seeds", {1, 2, 3}, error);
  const auto noise = number_list(args, "--noise", {1, 2, 4, 6}, error);
  const auto rates = number_list(args, "--rates", {}, error);
  const auto tempo = number_list(args, "--tempo", {2, 3}, error);
  const auto tolerance = number_list(args, "--tolerance", {0.05}, error);
  const auto warped = number_list(args, "--warped", {1}, error);
  const auto noise_seed = number_list(args, "--noise-seed", {7}, error);
  if (!seeds || !noise || !rates || !tempo || !tolerance || !warped || !noise_seed)
    return usage_error(error, kUsage);
  const int k = static_cast<int>(warped->front());
  if (k < 0 || k >= static_cast<int>(files.size()))
    return usage_error("--warped needs a performer index", kUsage);
  auto inputs = load_performances(files);
  if (!inputs) return fail(inputs.error().what());
  std::vector<std::uint64_t> warp_seeds;
  for (double s : *seeds) warp_seeds.push_back(static_cast<std::uint64_t>(s));
  std::vector<Variant> variants = warp_variants(*inputs, k, warp_seeds);
  for (auto more :
       {noise_variants(*inputs, *noise, static_cast<std::uint64_t>(noise_seed->front())),
        rate_variants(*inputs, *rates), tempo_variants(*inputs, *tempo, true),
        tempo_variants(*inputs, *tempo, false)})
    for (Variant& v : more) variants.push_back(std::move(v));
  auto study = variant_study(*inputs, variants, analysis, tolerance->front());
  if (!study) return fail(study.error().what());
  Json recovery = Json::array();
  for (std::uint64_t seed : warp_seeds) {
    const Motion& m = (*inputs)[k].motion;
    auto rms = warp_recovery_rms_frames(
        (*inputs)[k], smooth_time_warp(m.duration(), m.frame_time, seed), analysis);
    if (!rms) return fail(rms.error().what());
    recovery.push_back({{"seed", seed}, {"rms_frames", *rms}});
  }
  Json rows = Json::array();
  const bool details = args.flags.count("--details") > 0;
  for (const VariantAgreement& v : *study)
    rows.push_back({{"variant", v.name},
                    {"alignment_rms_frames", v.alignment_rms_frames},
                    {"mixture", method_agreement_json(v.mixture, details)},
                    {"speed_minima", method_agreement_json(v.speed_minima, details)}});
  return write_json(args, {{"study", "variants"},
                           {"tolerance_s", tolerance->front()},
                           {"warp_recovery", recovery},
                           {"variants", rows}});
}

}  // namespace

int run_stability(const std::vector<std::string>& raw) {
  ArgSpec spec{{"-o", "--group", "--tolerance", "--confident", "--warped", "--warp-seeds",
                "--noise", "--noise-seed", "--rates", "--tempo"},
               {"--details"}};
  add_analysis_args(spec);
  std::string error;
  auto args = parse_args(raw, spec, error);
  if (!args) return usage_error(error, kUsage);
  if (args->positional.empty()) return usage_error("stability needs a study", kUsage);
  const std::string study = args->positional.front();
  const std::vector<std::string> files(args->positional.begin() + 1, args->positional.end());
  if (files.size() < 2) return usage_error("stability needs at least two files", kUsage);
  auto options = analysis_options(*args, static_cast<int>(files.size()), error);
  if (!options) return usage_error(error, kUsage);
  if (study == "partners") {
    if (!options->mirrored.empty())
      return usage_error("partners cannot mirror: every take meets every other", kUsage);
    return run_partners(*args, files, *options);
  }
  if (study == "variants") return run_variants(*args, files, *options);
  return usage_error("unknown study '" + study + "' (partners or variants)", kUsage);
}

}  // namespace kosei::cli

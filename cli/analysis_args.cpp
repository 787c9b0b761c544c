#include "cli/analysis_args.h"

#include <iostream>

#include "core/formats/motion_io.h"

namespace kosei::cli {

const char* const kAnalysisUsage =
    "analysis options:\n"
    "  --mirror K             mirror performer K (counting from 0) left/right; repeatable\n"
    "  --reference K          reference performer (default 0)\n"
    "  --reference-skeleton F normalise link lengths to the skeleton of file F\n"
    "  --effector E           segment on left_hand (default), right_hand, left_foot, right_foot\n"
    "                         or all\n"
    "  --align-on E           align on all (default: both hands and feet) or one of the above\n"
    "  --per-part             segment each limb from its own end effector\n"
    "  --alpha X              DTW discount on the diagonal, 0 <= X < 1 (default 0.5; 0 = classic)\n"
    "  --beta Y               DTW time tolerance, >= 0 (default 44.4: 15% of the length)\n"
    "  --band N               DTW band half-width in frames (0 = full, default automatic)\n"
    "  --segments auto|N      number of Gaussians (default auto)\n"
    "  --smoothing S          velocity smoothing in seconds (default 0.0167)\n";

void add_analysis_args(ArgSpec& spec) {
  for (const char* o : {"--mirror", "--reference", "--reference-skeleton", "--effector",
                        "--align-on", "--alpha", "--beta", "--band", "--segments", "--smoothing"})
    spec.value_options.insert(o);
  spec.flags.insert("--per-part");
}

namespace {

bool read_number(const Args& args, const std::string& name, double& out, std::string& error) {
  auto v = args.value(name);
  if (!v) return true;
  auto d = parse_double(*v);
  if (!d) {
    error = name + " needs a number, got '" + *v + "'";
    return false;
  }
  out = *d;
  return true;
}

// Reads the effector option `name` (a limb or "all") into `out` when it is given.
bool read_effector(const Args& args, const std::string& name, std::vector<BodyPart>& out,
                   std::string& error) {
  auto e = args.value(name);
  if (!e) return true;
  auto parts = limb_effectors(*e);
  if (!parts) {
    error = name + " must be left_hand, right_hand, left_foot, right_foot or all, got '" + *e + "'";
    return false;
  }
  out = std::move(*parts);
  return true;
}

bool read_index(const std::string& name, const std::string& value, int count, int& out,
                std::string& error) {
  auto k = parse_int(value);
  if (!k || *k < 0 || *k >= count) {
    error = name + " needs a performer index from 0 to " + std::to_string(count - 1) + ", got '" +
            value + "'";
    return false;
  }
  out = *k;
  return true;
}

}  // namespace

Result<std::vector<NamedMotion>> load_performances(const std::vector<std::string>& paths) {
  std::vector<NamedMotion> out;
  for (const std::string& path : paths) {
    Result<Motion> m = load_motion(path);
    if (!m) return m.error();
    out.push_back({path, std::move(m.value())});
  }
  return out;
}

Result<Analysis> analyse_files(const std::vector<std::string>& paths,
                               const AnalysisOptions& options) {
  auto performers = load_performances(paths);
  if (!performers) return performers.error();
  auto analysis = analyse(std::move(performers.value()), options);
  if (!analysis) return analysis.error();
  for (const std::string& w : analysis->warnings) std::cerr << "kosei-cli: warning: " << w << "\n";
  return analysis;
}

std::optional<AnalysisOptions> analysis_options(const Args& args, int count, std::string& error) {
  AnalysisOptions o;
  if (auto it = args.values.find("--mirror"); it != args.values.end())
    for (const std::string& v : it->second) {
      int k = 0;
      if (!read_index("--mirror", v, count, k, error)) return std::nullopt;
      o.mirrored.push_back(k);
    }
  if (auto v = args.value("--reference"))
    if (!read_index("--reference", *v, count, o.reference, error)) return std::nullopt;
  if (auto f = args.value("--reference-skeleton")) {
    Result<Motion> m = load_motion(*f);
    if (!m) {
      error = m.error().what();
      return std::nullopt;
    }
    o.reference_skeleton = m->skeleton;
  }
  if (!read_effector(args, "--effector", o.effectors, error) ||
      !read_effector(args, "--align-on", o.alignment_effectors, error))
    return std::nullopt;
  o.per_part = args.flags.count("--per-part") > 0;
  double band = -1;
  if (!read_number(args, "--alpha", o.dtw.alpha, error) ||
      !read_number(args, "--beta", o.dtw.beta, error) ||
      !read_number(args, "--band", band, error) ||
      !read_number(args, "--smoothing", o.velocity.smoothing_s, error))
    return std::nullopt;
  o.dtw.band = static_cast<int>(band);
  if (auto s = args.value("--segments"); s && *s != "auto") {
    auto n = parse_int(*s);
    if (!n || *n < 1) {
      error = "--segments needs 'auto' or a number of Gaussians >= 1, got '" + *s + "'";
      return std::nullopt;
    }
    o.mixture.components = *n;
  }
  return o;
}

}  // namespace kosei::cli

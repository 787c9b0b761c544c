#include <sys/resource.h>

#include <iostream>

#include "cli/analysis_args.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/formats/motion_io.h"
#include "core/session/analysis_json.h"

namespace kosei::cli {

namespace {

const std::string kUsage =
    std::string("usage: kosei-cli analyze A B [C ...] [options] [--timings] [-o analysis.json]\n") +
    kAnalysisUsage;

// Peak resident set size of this process in MiB.
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

int run_analyze(const std::vector<std::string>& raw) {
  ArgSpec spec{{"-o"}, {"--timings"}};
  add_analysis_args(spec);
  std::string error;
  auto args = parse_args(raw, spec, error);
  if (!args) return usage_error(error, kUsage);
  if (args->positional.size() < 2) return usage_error("analyze needs at least two files", kUsage);
  auto options = analysis_options(*args, static_cast<int>(args->positional.size()), error);
  if (!options) return usage_error(error, kUsage);
  auto analysis = analyse_files(args->positional, *options);
  if (!analysis) return fail(analysis.error().what());
  auto json = analysis_json(*analysis, {args->flags.count("--timings") > 0});
  if (args->flags.count("--timings")) json["peak_rss_mb"] = peak_rss_mb();
  const std::string text = json.dump(1) + "\n";
  if (auto out = args->value("-o")) {
    for (const std::string& in : args->positional)
      if (same_file(in, *out)) return fail(*out + ": refusing to overwrite an input file");
    Status s = write_file_atomic(*out, text);
    if (!s) return fail(s.error().what());
    std::cerr << "wrote " << *out << " (" << analysis->body.boundaries.segment_count()
              << " segments)\n";
  } else {
    std::cout << text;
  }
  return 0;
}

}  // namespace kosei::cli

#include "cli/analyze_command.h"

#include <sys/resource.h>

#include <iostream>

#include "cli/analysis_args.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/session/analysis_json.h"

namespace kosei::cli {

const std::string kAnalyzeUsage =
    std::string("usage: kosei-cli analyze A B [C ...] [options] [--timings] [-o analysis.json]\n") +
    kAnalysisUsage;

namespace {

// Peak resident set size of this process in MiB.
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

ArgSpec analyze_arg_spec() {
  ArgSpec spec{{"-o"}, {"--timings"}};
  add_analysis_args(spec);
  return spec;
}

std::optional<AnalyzeRequest> analyze_request(const Args& args, std::string& error) {
  if (args.positional.size() < 2) {
    error = "analyze needs at least two files";
    return std::nullopt;
  }
  auto options = analysis_options(args, static_cast<int>(args.positional.size()), error);
  if (!options) return std::nullopt;
  return AnalyzeRequest{args.positional, std::move(*options), args.flags.count("--timings") > 0,
                        args.value("-o").value_or("")};
}

Result<AnalyzeOutcome> run_analyze_request(const AnalyzeRequest& request) {
  auto analysis = analyse_files(request.files, request.options);
  if (!analysis) return analysis.error();
  auto json = analysis_json(*analysis, {request.timings});
  if (request.timings) json["peak_rss_mb"] = peak_rss_mb();
  std::string text = json.dump(1) + "\n";
  return AnalyzeOutcome{std::move(analysis.value()), std::move(text)};
}

int run_analyze(const std::vector<std::string>& raw) {
  std::string error;
  auto args = parse_args(raw, analyze_arg_spec(), error);
  if (!args) return usage_error(error, kAnalyzeUsage);
  auto request = analyze_request(*args, error);
  if (!request) return usage_error(error, kAnalyzeUsage);
  const std::string& out = request->output;
  if (!out.empty())
    for (const std::string& in : request->files)
      if (same_file(in, out)) return fail(out + ": refusing to overwrite an input file");
  auto outcome = run_analyze_request(*request);
  if (!outcome) return fail(outcome.error().what());
  if (out.empty()) {
    std::cout << outcome->text;
    return 0;
  }
  Status s = write_file_atomic(out, outcome->text);
  if (!s) return fail(s.error().what());
  std::cerr << "wrote " << out << " (" << outcome->analysis.body.boundaries.segment_count()
            << " segments)\n";
  return 0;
}

}  // namespace kosei::cli

#include "cli/analyse_command.h"

#include <sys/resource.h>

#include <iostream>

#include "cli/analysis_args.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/session/analysis_json.h"

namespace kosei::cli {

const std::string kAnalyseUsage =
    std::string("usage: kosei-cli analyse A B [C ...] [options] [--timings] [-o analysis.json]\n") +
    kAnalysisUsage;

namespace {

// Peak resident set size of this process in MiB.
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

ArgSpec analyse_arg_spec() {
  ArgSpec spec{{"-o"}, {"--timings"}};
  add_analysis_args(spec);
  return spec;
}

std::optional<AnalyseRequest> analyse_request(const Args& args, std::string& error) {
  if (args.positional.size() < 2) {
    error = "analyse needs at least two files";
    return std::nullopt;
  }
  auto options = analysis_options(args, static_cast<int>(args.positional.size()), error);
  if (!options) return std::nullopt;
  return AnalyseRequest{args.positional, std::move(*options), args.flags.count("--timings") > 0,
                        args.value("-o").value_or("")};
}

Result<AnalyseOutcome> run_analyse_request(const AnalyseRequest& request) {
  auto analysis = analyse_files(request.files, request.options);
  if (!analysis) return analysis.error();
  auto json = analysis_json(*analysis, {request.timings});
  if (request.timings) json["peak_rss_mb"] = peak_rss_mb();
  std::string text = json.dump(1) + "\n";
  return AnalyseOutcome{std::move(analysis.value()), std::move(text)};
}

int run_analyse(const std::vector<std::string>& raw) {
  std::string error;
  auto args = parse_args(raw, analyse_arg_spec(), error);
  if (!args) return usage_error(error, kAnalyseUsage);
  auto request = analyse_request(*args, error);
  if (!request) return usage_error(error, kAnalyseUsage);
  const std::string& out = request->output;
  if (!out.empty())
    for (const std::string& in : request->files)
      if (same_file(in, out)) return fail(out + ": refusing to overwrite an input file");
  auto outcome = run_analyse_request(*request);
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

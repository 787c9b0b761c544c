// kosei-cli analyse as two functions, the command line read into a request and the request run
// into the analysis and the JSON text the command writes, so that `kosei-cli batch` runs exactly
// what `analyse` runs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/analysis/analysis.h"
#include "core/base/result.h"

namespace kosei::cli {

// analyse's usage text.
extern const std::string kAnalyseUsage;

// The options analyse understands: -o, --timings and the analysis options.
ArgSpec analyse_arg_spec();

struct AnalyseRequest {
  std::vector<std::string> files;  // at least two
  AnalysisOptions options;
  bool timings = false;  // --timings: timings_ms and peak_rss_mb in the JSON
  std::string output;    // -o; empty: stdout
};

// Reads analyse's parsed command line. Usage errors (fewer than two files, a bad option value)
// return nullopt and set `error`.
std::optional<AnalyseRequest> analyse_request(const Args& args, std::string& error);

struct AnalyseOutcome {
  Analysis analysis;
  std::string text;  // the JSON analyse writes, with its final line break
};

// Loads and analyses the request's files (analyse_files()) and renders the JSON; writes nothing.
// Errors: the files' or the analysis's.
Result<AnalyseOutcome> run_analyse_request(const AnalyseRequest& request);

}  // namespace kosei::cli

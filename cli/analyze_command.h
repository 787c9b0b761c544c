// kosei-cli analyze as two functions, the command line read into a request and the request run
// into the analysis and the JSON text the command writes, so that `kosei-cli batch` runs exactly
// what `analyze` runs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/analysis/analysis.h"
#include "core/base/result.h"

namespace kosei::cli {

// analyze's usage text.
extern const std::string kAnalyzeUsage;

// The options analyze understands: -o, --timings and the analysis options.
ArgSpec analyze_arg_spec();

struct AnalyzeRequest {
  std::vector<std::string> files;  // at least two
  AnalysisOptions options;
  bool timings = false;  // --timings: timings_ms and peak_rss_mb in the JSON
  std::string output;    // -o; empty: stdout
};

// Reads analyze's parsed command line. Usage errors (fewer than two files, a bad option value)
// return nullopt and set `error`.
std::optional<AnalyzeRequest> analyze_request(const Args& args, std::string& error);

struct AnalyzeOutcome {
  Analysis analysis;
  std::string text;  // the JSON analyze writes, with its final line break
};

// Loads and analyses the request's files (analyse_files()) and renders the JSON; writes nothing.
// Errors: the files' or the analysis's.
Result<AnalyzeOutcome> run_analyze_request(const AnalyzeRequest& request);

}  // namespace kosei::cli

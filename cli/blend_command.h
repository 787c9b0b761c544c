// kosei-cli blend as two functions, the command line read into a request and the request run into
// the blend (written) and its JSON summary, so that `kosei-cli batch` runs exactly what `blend`
// runs.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/analysis/analysis.h"
#include "core/base/result.h"
#include "core/session/session.h"

namespace kosei::cli {

// blend's usage text.
extern const std::string kBlendUsage;

// The options blend understands: its own and the analysis options.
ArgSpec blend_arg_spec();

struct BlendRequest {
  Args args;  // the command line; its ratio options are applied once the analysis is known
  std::vector<std::string> files;  // the inputs: the command line's, else the session's
  std::optional<Session> session;  // --session
  std::string session_path;
  AnalysisOptions options;    // the session's, replaced by the command line's
  std::string skeleton_path;  // the reference skeleton's file, if any
  std::string output;         // -o
  std::string save_path;      // --save-session; empty: none
  bool cleanup = true;        // the blend's feet are cleaned
};

// Why a blend request could not be made: a usage error (a bad command line: kosei-cli exits with 2
// and prints the usage) or a failure (a session that does not load, an output that would replace
// an input: exit 1).
struct BlendRequestError {
  std::string message;
  bool usage = true;
};

// Reads blend's parsed command line (and the session it names). Errors: nullopt and `error`.
std::optional<BlendRequest> blend_request(const Args& args, BlendRequestError& error);

struct BlendOutcome {
  Analysis analysis;
  nlohmann::ordered_json summary;  // what blend prints
};

// Analyses the inputs, blends them, writes the blend to request.output (and the session to
// save_path) and returns the summary. Errors: the files', the analysis's, ratios that do not fit,
// the synthesis's and the writes'.
Result<BlendOutcome> run_blend_request(const BlendRequest& request);

}  // namespace kosei::cli

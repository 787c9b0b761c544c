// Analysis options shared by `analyse` and `blend`: parsed from the command line into
// AnalysisOptions, with usage errors as messages.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/analysis/analysis.h"

namespace kosei::cli {

// The options `analyse` and `blend` understand (merged into a command's own ArgSpec).
void add_analysis_args(ArgSpec& spec);
// Reads them from `args`; on error returns nullopt and sets `error`. `count` is the number of
// performers (for range checks of --mirror and --reference).
std::optional<AnalysisOptions> analysis_options(const Args& args, int count, std::string& error);

// Loads every file in `paths` (any format load_motion() reads), named by its path.
Result<std::vector<NamedMotion>> load_performances(const std::vector<std::string>& paths);

// Loads `paths` (load_performances()) and analyses them with `options`, printing the analysis's
// warnings to stderr ("kosei-cli: warning: ..."). Errors: the files' or the analysis's.
Result<Analysis> analyse_files(const std::vector<std::string>& paths,
                               const AnalysisOptions& options);

// Help text for the options above.
extern const char* const kAnalysisUsage;

}  // namespace kosei::cli

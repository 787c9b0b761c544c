// The kosei-cli subcommands. Each takes its arguments (after the command name), writes its
// result to stdout and diagnostics to stderr, and returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace kosei::cli {

int run_info(const std::vector<std::string>& args);
int run_convert(const std::vector<std::string>& args);
int run_demo(const std::vector<std::string>& args);
int run_analyse(const std::vector<std::string>& args);
int run_blend(const std::vector<std::string>& args);
int run_figure(const std::vector<std::string>& args);
int run_stability(const std::vector<std::string>& args);
int run_manifest(const std::vector<std::string>& args);
int run_batch(const std::vector<std::string>& args);
int run_batch_summary(const std::vector<std::string>& args);

// Prints "kosei-cli: <message>" to stderr and returns the failure exit code (1).
int fail(const std::string& message);
// Exit code for command-line usage errors (2), after printing the message and `usage`.
int usage_error(const std::string& message, const std::string& usage);

}  // namespace kosei::cli

// kosei-cli: the headless command-line tool. Links only the core library.
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace {

constexpr const char* kUsage =
    "usage: kosei-cli <command> [arguments]\n"
    "commands:\n"
    "  info FILE              print a JSON summary of a motion file\n"
    "  convert IN OUT         convert a motion file (format from the extension)\n"
    "  demo -o DIR            write the built-in demo pair as two BVH files\n"
    "  analyse A B [C ...]    segment performances into basic motions and styles (JSON)\n"
    "  blend A B [C ...] -o F blend performances by stop time, stop pose and style\n"
    "  figure A B [C ...] -o F the analysis graphs as an SVG figure\n"
    "  stability partners|variants FILES...  the segmentation's stability figures (JSON)\n"
    "  manifest pairs|groups|reference FILES... [-o M.jsonl]  a batch manifest of pairs\n"
    "  batch MANIFEST -o OUTDIR [--task I | --shard I/N]  run a manifest's analyses and blends\n"
    "  batch-summary OUTDIR [-o table.csv]  one CSV row per batch task\n"
    "Run a command without arguments for its options.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "info") return kosei::cli::run_info(args);
  if (command == "convert") return kosei::cli::run_convert(args);
  if (command == "demo") return kosei::cli::run_demo(args);
  // "analyze", the American spelling, is accepted for the scripts written before kosei settled
  // on British spelling (README "Command line").
  if (command == "analyse" || command == "analyze") return kosei::cli::run_analyse(args);
  if (command == "blend") return kosei::cli::run_blend(args);
  if (command == "figure") return kosei::cli::run_figure(args);
  if (command == "stability") return kosei::cli::run_stability(args);
  if (command == "manifest") return kosei::cli::run_manifest(args);
  if (command == "batch") return kosei::cli::run_batch(args);
  if (command == "batch-summary") return kosei::cli::run_batch_summary(args);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "kosei-cli: unknown command '" << command << "'\n" << kUsage;
  return 2;
}

// kosei-cli figure: analyse the inputs and write the analysis graphs (per-performer speeds, the
// fitted Gaussians along the timeline, the DTW paths) as one SVG figure.
#include <iostream>
#include <tuple>

#include "cli/analysis_args.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/figures/figure_svg.h"
#include "core/formats/motion_io.h"

namespace kosei::cli {

namespace {

const std::string kUsage =
    std::string(
        "usage: kosei-cli figure A B [C ...] [analysis options] [--width W] [--height H]\n"
        "                 [--title T] [--frames] -o OUT.svg\n"
        "  -o OUT.svg             the figure (never one of the inputs)\n"
        "  --width W, --height H  figure size in pixels (default 960 x 720; 480 x 360 to 20000)\n"
        "  --title T              a title line above the graphs\n"
        "  --frames               performer axes in frames (default: seconds)\n") +
    kAnalysisUsage;

// The figure options from the command line; nullopt and `error` on a bad size.
std::optional<FigureOptions> figure_options(const Args& args, std::string& error) {
  FigureOptions o;
  const std::tuple<const char*, double FigureOptions::*, double> sizes[] = {
      {"--width", &FigureOptions::width, 480.0}, {"--height", &FigureOptions::height, 360.0}};
  for (const auto& [name, field, least] : sizes) {
    auto v = args.value(name);
    if (!v) continue;
    auto d = parse_double(*v);
    if (!d || !(*d >= least && *d <= 20000.0)) {
      error = std::string(name) + " needs a number of pixels from " +
              std::to_string(static_cast<int>(least)) + " to 20000, got '" + *v + "'";
      return std::nullopt;
    }
    o.*field = *d;
  }
  o.title = args.value("--title").value_or("");
  o.seconds = args.flags.count("--frames") == 0;
  return o;
}

}  // namespace

int run_figure(const std::vector<std::string>& raw) {
  ArgSpec spec{{"-o", "--width", "--height", "--title"}, {"--frames"}};
  add_analysis_args(spec);
  std::string error;
  auto args = parse_args(raw, spec, error);
  if (!args) return usage_error(error, kUsage);
  const auto out = args->value("-o");
  if (!out) return usage_error("figure needs an output file: -o OUT.svg", kUsage);
  if (args->positional.size() < 2) return usage_error("figure needs at least two files", kUsage);
  // Checked first: whatever else is wrong, a file the figure is made from is never replaced.
  std::vector<std::string> sources = args->positional;
  if (auto skeleton = args->value("--reference-skeleton")) sources.push_back(*skeleton);
  for (const std::string& in : sources)
    if (same_file(in, *out)) return fail(*out + ": refusing to overwrite an input file");
  if (file_extension(*out) != ".svg")
    return usage_error(*out + ": the output must be an .svg file", kUsage);
  auto figure = figure_options(*args, error);
  if (!figure) return usage_error(error, kUsage);
  auto options = analysis_options(*args, static_cast<int>(args->positional.size()), error);
  if (!options) return usage_error(error, kUsage);

  auto analysis = analyse_files(args->positional, *options);
  if (!analysis) return fail(analysis.error().what());
  const std::string svg = analysis_figure_svg(*analysis, *figure);
  if (Status s = write_file_atomic(*out, svg); !s) return fail(s.error().what());
  std::cerr << "wrote " << *out << " (" << analysis->body.boundaries.segment_count()
            << " segments, " << svg.size() << " bytes)\n";
  return 0;
}

}  // namespace kosei::cli

// Publication figures of an analysis as SVG (what `kosei-cli figure` writes and the viewer's
// "save graphs" saves): the same three graphs as the viewer's analysis panel, drawn for print on
// a white background. Core only: no GL, no ImGui, no font metrics (text widths are estimated).
#pragma once

#include <string>
#include <vector>

#include "core/analysis/analysis.h"

namespace kosei {

// How the figure is drawn.
struct FigureOptions {
  double width = 960.0;  // figure size in pixels (the viewBox); at least 480 x 360 is used
  double height = 720.0;
  // Performer k is drawn in performer_colours[k % size] (any SVG colour, e.g. "#f59e47"); empty:
  // amber #f59e47, sky #4dc2e0, violet #ad8af5, green #85d16b.
  std::vector<std::string> performer_colours;
  std::string title;    // above the graphs when not empty (and the document's <title>)
  bool seconds = true;  // performer frames as seconds (when the analysis has a frame rate)
};

// The analysis graphs as one standalone SVG document (UTF-8, viewBox, fonts as generic
// sans-serif, white background):
//  (a) per performer (<g class="panel" id="speed-K">): the alignment effectors' normalised speed
//      over the performer's own frames, its segment boundaries as vertical lines
//      (class="segment", one per entry of segment_frames, both ends included);
//  (b) the summed speed along the common timeline (<g class="panel" id="mixture">) with every
//      fitted Gaussian (thin, class="gaussian", one per component), their sum with the background
//      level (thick, class="mixture-sum"), the segment boundaries (class="segment", one per
//      body.boundaries entry) and the speed-minima baseline boundaries as ticks at the bottom
//      (class="baseline", one per baseline.boundaries entry, on the same timeline)
//      (the paper's figures 7 and 8);
//  (c) the DTW path of every performer against the reference (class="dtw-path"), reference
//      frame against performer frame, in a square panel (<g class="panel" id="dtw">) with each
//      performer's normalised diagonal dashed and the segment frames as ticks on the axes;
// plus a legend (<g id="legend">). Axes have round-numbered ticks and labels. Performers are
// labelled by the last path component of their names, escaped for XML. Long curves are reduced
// to at most two points per pixel column, coordinates written with 2 decimals, so the size does
// not grow with the length of the analysis beyond its boundary and Gaussian counts.
std::string analysis_figure_svg(const Analysis& analysis, const FigureOptions& options = {});

// The label of a performer in figures: the part of `name` after its last '/' or '\\' (all of
// it when that part would be empty).
std::string figure_performer_label(const std::string& name);

}  // namespace kosei

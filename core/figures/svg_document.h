// A minimal SVG writer for figures: XML escaping, numbers of limited precision and the few
// elements a plot needs (groups, lines, paths, rectangles, text, clip rectangles). Coordinates
// are figure pixels, y down. No GL, no fonts: text is laid out by the viewer of the file.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace kosei {

// `text` escaped for XML character data and attribute values: & < > " ' as entities; bytes that
// are not valid UTF-8 and control characters other than tab, newline and carriage return (not
// allowed in XML 1.0) replaced by U+FFFD. Valid UTF-8 passes unchanged.
std::string xml_escape(std::string_view text);

// `x` with at most `decimals` (0 to 6) digits after the point, trailing zeros and a trailing
// point dropped, "-0" written as "0"; a non-finite x is written as "0".
std::string svg_number(double x, int decimals = 2);

// "#rrggbb" of a colour with channels in [0, 1] (clamped; NaN as 0), e.g. the viewer's
// performer colours for FigureOptions::performer_colours.
std::string svg_hex_colour(double r, double g, double b);

// ` name="value"` with the value escaped (for the attribute strings the writer takes).
std::string svg_attr(std::string_view name, std::string_view value);
std::string svg_attr(std::string_view name, double value);

// A point of the figure, pixels (x right, y down).
struct SvgPoint {
  double x = 0.0;
  double y = 0.0;
};

// Builds one standalone SVG document: an XML declaration, an <svg> root with a viewBox of
// width x height and a generic sans-serif font, a <title>, then the elements added in order.
// `attributes` arguments are pre-formatted (svg_attr()) and inserted verbatim.
class SvgDocument {
 public:
  SvgDocument(double width, double height, std::string_view title);

  // <g attributes>; each needs a close_group(). finish() closes any left open.
  void open_group(const std::string& attributes);
  void close_group();
  // A <clipPath id="id"> holding one rectangle; use with svg_attr("clip-path", "url(#id)").
  void clip_rect(std::string_view id, double x, double y, double width, double height);
  void rect(double x, double y, double width, double height, const std::string& attributes);
  void line(SvgPoint a, SvgPoint b, const std::string& attributes);
  // The points joined by straight lines as one <path d="M..L.."> (nothing for no points; one
  // point gives a path of that point alone).
  void path(std::span<const SvgPoint> points, const std::string& attributes);
  // <text> at `at` (the baseline's start, or per text-anchor in `attributes`) with `text`
  // escaped.
  void text(SvgPoint at, std::string_view text, const std::string& attributes);
  // The document so far with every open group and the root closed. Call once.
  std::string finish();

 private:
  std::string out_;
  int open_groups_ = 0;
};

}  // namespace kosei

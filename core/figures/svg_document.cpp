#include "core/figures/svg_document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kosei {

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// Length of the valid UTF-8 sequence starting at text[i] (1 to 4) and its code point in `cp`;
// 0 when the bytes there are not valid UTF-8 (overlong, surrogate, beyond U+10FFFF, cut short).
size_t utf8_sequence(std::string_view text, size_t i, unsigned& cp) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned b0 = byte(i);
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  size_t length = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  cp = b0 & (0x7Fu >> length);
  for (size_t k = 1; k < length; ++k) {
    const unsigned b = byte(i + k);
    if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return 0;
    cp = (cp << 6) | (b & 0x3F);
  }
  return length;
}

// True for code points XML 1.0 does not allow in a document.
bool forbidden_in_xml(unsigned cp) {
  return (cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r') || cp == 0xFFFE || cp == 0xFFFF;
}

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    unsigned cp = 0;
    const size_t n = utf8_sequence(text, i, cp);
    if (n == 0 || forbidden_in_xml(cp)) {
      out += kReplacement;
      i += std::max<size_t>(n, 1);
      continue;
    }
    switch (cp) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out.append(text.substr(i, n));
    }
    i += n;
  }
  return out;
}

std::string svg_number(double x, int decimals) {
  if (!std::isfinite(x)) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 6), x);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string svg_hex_colour(double r, double g, double b) {
  const auto channel = [](double c) {
    return static_cast<unsigned>(
        std::lround(255.0 * (std::isnan(c) ? 0.0 : std::clamp(c, 0.0, 1.0))));
  };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(r), channel(g), channel(b));
  return buffer;
}

std::string svg_attr(std::string_view name, std::string_view value) {
  std::string out = " ";
  out.append(name);
  out += "=\"";
  out += xml_escape(value);
  out += '"';
  return out;
}

std::string svg_attr(std::string_view name, double value) {
  return svg_attr(name, svg_number(value));
}

SvgDocument::SvgDocument(double width, double height, std::string_view title) {
  const std::string w = svg_number(width), h = svg_number(height);
  out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w +
          "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
          "\" font-family=\"sans-serif\">\n";
  out_ += "<title>" + xml_escape(title) + "</title>\n";
}

void SvgDocument::open_group(const std::string& attributes) {
  out_ += "<g" + attributes + ">\n";
  ++open_groups_;
}

void SvgDocument::close_group() {
  if (open_groups_ == 0) return;
  out_ += "</g>\n";
  --open_groups_;
}

void SvgDocument::clip_rect(std::string_view id, double x, double y, double width, double height) {
  out_ += "<clipPath" + svg_attr("id", id) + "><rect" + svg_attr("x", x) + svg_attr("y", y) +
          svg_attr("width", width) + svg_attr("height", height) + "/></clipPath>\n";
}

void SvgDocument::rect(double x, double y, double width, double height,
                       const std::string& attributes) {
  out_ += "<rect" + svg_attr("x", x) + svg_attr("y", y) + svg_attr("width", width) +
          svg_attr("height", height) + attributes + "/>\n";
}

void SvgDocument::line(SvgPoint a, SvgPoint b, const std::string& attributes) {
  out_ += "<line" + svg_attr("x1", a.x) + svg_attr("y1", a.y) + svg_attr("x2", b.x) +
          svg_attr("y2", b.y) + attributes + "/>\n";
}

void SvgDocument::path(std::span<const SvgPoint> points, const std::string& attributes) {
  if (points.empty()) return;
  out_ += "<path d=\"";
  for (size_t i = 0; i < points.size(); ++i) {
    out_ += i == 0 ? 'M' : 'L';
    out_ += svg_number(points[i].x);
    out_ += ',';
    out_ += svg_number(points[i].y);
  }
  out_ += '"';
  out_ += attributes;
  out_ += "/>\n";
}

void SvgDocument::text(SvgPoint at, std::string_view text, const std::string& attributes) {
  out_ += "<text" + svg_attr("x", at.x) + svg_attr("y", at.y) + attributes + ">" +
          xml_escape(text) + "</text>\n";
}

std::string SvgDocument::finish() {
  while (open_groups_ > 0) close_group();
  out_ += "</svg>\n";
  return std::move(out_);
}

}  // namespace kosei

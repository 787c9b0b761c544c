// The SVG writer: XML escaping (entities, invalid UTF-8, control characters), numbers of limited
// precision and a document that a strict XML parser accepts.
#include "core/figures/svg_document.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/xml_check.h"

namespace kosei {
namespace {

TEST(SvgDocument, EscapesMarkupCharacters) {
  EXPECT_EQ(xml_escape("a<b & c>\"d\" 'e'"), "a&lt;b &amp; c&gt;&quot;d&quot; &apos;e&apos;");
  EXPECT_EQ(xml_escape("plain text"), "plain text");
}

TEST(SvgDocument, KeepsValidUtf8AndReplacesWhatXmlCannotHold) {
  EXPECT_EQ(xml_escape("Zo\xC3\xAB \xE2\x82\xAC \xF0\x9F\x92\x83"),
            "Zo\xC3\xAB \xE2\x82\xAC \xF0\x9F\x92\x83");
  const std::string r = "\xEF\xBF\xBD";
  EXPECT_EQ(xml_escape("a\xFF"
                       "b"),
            "a" + r + "b");                                              // not UTF-8 at all
  EXPECT_EQ(xml_escape("\xC3"), r);                                      // cut short
  EXPECT_EQ(xml_escape("\xC0\xAF"), r + r);                              // overlong
  EXPECT_EQ(xml_escape("\xED\xA0\x80"), r + r + r);                      // a surrogate
  EXPECT_EQ(xml_escape(std::string("a\0b\x1b", 4)), "a" + r + "b" + r);  // control characters
  EXPECT_EQ(xml_escape("tab\tnew\nline"), "tab\tnew\nline");
}

TEST(SvgDocument, NumbersHaveAtMostTwoDecimals) {
  EXPECT_EQ(svg_number(3.14159), "3.14");
  EXPECT_EQ(svg_number(2.5), "2.5");
  EXPECT_EQ(svg_number(100.0), "100");
  EXPECT_EQ(svg_number(-0.001), "0");
  EXPECT_EQ(svg_number(-12.346), "-12.35");
  EXPECT_EQ(svg_number(7.0, 0), "7");
  EXPECT_EQ(svg_number(std::nan("")), "0");
  EXPECT_EQ(svg_number(std::numeric_limits<double>::infinity()), "0");
}

TEST(SvgDocument, HexColoursFromUnitChannels) {
  EXPECT_EQ(svg_hex_colour(0.96, 0.62, 0.28), "#f59e47");
  EXPECT_EQ(svg_hex_colour(0.0, 1.0, 0.5), "#00ff80");
  EXPECT_EQ(svg_hex_colour(-1.0, 2.0, std::nan("")), "#00ff00");
}

TEST(SvgDocument, DocumentParsesWithEveryElementKind) {
  SvgDocument doc(640.5, 480, "a <title> & more");
  doc.open_group(svg_attr("id", "g1") + svg_attr("class", "x \"y\""));
  doc.clip_rect("clip", 1, 2, 3, 4);
  doc.rect(0, 0, 10, 10, svg_attr("fill", "#fff"));
  doc.line({0, 0}, {1.234, 5.678}, svg_attr("stroke", "black"));
  const SvgPoint points[] = {{0, 0}, {1, 2}, {3.333, -4}};
  doc.path(points, svg_attr("class", "curve"));
  doc.path({}, svg_attr("class", "nothing"));
  doc.open_group("");  // left open: finish() closes it
  doc.text({5, 6}, "x < y & z", svg_attr("font-size", 10.0));
  const std::string svg = doc.finish();
  testing::XmlParser parser(svg);
  auto root = parser.parse();
  ASSERT_TRUE(root.has_value()) << parser.error() << "\n" << svg;
  EXPECT_EQ(root->attribute("viewBox"), "0 0 640.5 480");
  EXPECT_EQ(root->children.at(0).name, "title");
  EXPECT_EQ(root->children.at(0).text, "a <title> & more");
  const testing::XmlElement* g = root->with_id("g1");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->attribute("class"), "x \"y\"");
  const auto curves = root->with_class("curve");
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0]->attribute("d"), "M0,0L1,2L3.33,-4");
  EXPECT_TRUE(root->with_class("nothing").empty());
  auto texts = root->find_all([](const testing::XmlElement& e) { return e.name == "text"; });
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_EQ(texts[0]->text, "x < y & z");
}

TEST(SvgDocument, TheCheckerRejectsMalformedXml) {
  for (const char* bad :
       {"<svg><g></svg>", "<svg a=\"1\" a=\"2\"/>", "<svg>a & b</svg>", "<svg a=\"<\"/>",
        "<svg>&nbsp;</svg>", "<svg/><svg/>", "<svg a=1/>", "<svg><g>"}) {
    testing::XmlParser parser(bad);
    EXPECT_FALSE(parser.parse().has_value()) << bad;
  }
}

}  // namespace
}  // namespace kosei

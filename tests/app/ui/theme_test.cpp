// The viewer's theme as data (assets/ui/theme.json, app/ui/theme.h): the shipped theme is today's
// look (DejaVu Sans 15 px, the panels where they were), a bad theme is refused with FILE:LINE.
#include "app/ui/theme.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace kosei {
namespace {

TEST(UiTheme, TheShippedThemeIsTheDefaultLook) {
  const UiTheme theme = embedded_ui_theme();
  EXPECT_EQ(theme.font.file, "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  EXPECT_EQ(theme.font.size, 15.0f);
  const PanelLayout defaults;  // the constants panels.cpp and files.cpp used before the asset
  EXPECT_EQ(theme.layout.margin, defaults.margin);
  EXPECT_EQ(theme.layout.panel_width, defaults.panel_width);
  EXPECT_EQ(theme.layout.transport_height, defaults.transport_height);
  EXPECT_EQ(defaults.margin, 12.0f);
  EXPECT_EQ(defaults.panel_width, 330.0f);
  EXPECT_EQ(defaults.transport_height, 64.0f);
}

TEST(UiTheme, TheSourceAssetIsTheEmbeddedOne) {
  const std::string path = std::string(KOSEI_SOURCE_DIR) + "/assets/ui/theme.json";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, embedded_ui_theme_json());
  const Result<UiTheme> read = read_ui_theme(path);
  ASSERT_TRUE(read.ok()) << read.error().what();
}

std::string theme_text(const std::string& font, const std::string& layout) {
  return "{\n  \"format\": \"kosei-ui-theme\",\n  \"version\": 1,\n  \"font\": " + font +
         ",\n  \"layout\": " + layout + "\n}\n";
}

const std::string kLayout = R"({"margin": 8, "panel_width": 300, "transport_height": 60})";

TEST(UiTheme, ARelativeFontIsFoundNextToTheTheme) {
  const Result<UiTheme> t = parse_ui_theme(
      theme_text(R"({"file": "fonts/a.ttf", "size": 18})", kLayout), "/opt/kosei/ui/theme.json");
  ASSERT_TRUE(t.ok()) << t.error().what();
  EXPECT_EQ(t->font.file, "/opt/kosei/ui/fonts/a.ttf");
  EXPECT_EQ(t->font.size, 18.0f);
  EXPECT_EQ(t->layout.margin, 8.0f);
  EXPECT_EQ(t->layout.panel_width, 300.0f);
  EXPECT_EQ(t->layout.transport_height, 60.0f);
  const Result<UiTheme> builtin =
      parse_ui_theme(theme_text(R"({"file": "", "size": 13})", kLayout), "theme.json");
  ASSERT_TRUE(builtin.ok()) << builtin.error().what();
  EXPECT_EQ(builtin->font.file, "");
}

TEST(UiTheme, BadThemesGiveFileAndLine) {
  const auto error_of = [](const std::string& text) {
    const Result<UiTheme> t = parse_ui_theme(text, "theme.json");
    EXPECT_FALSE(t.ok());
    return t.ok() ? std::string() : t.error().what();
  };
  const std::string font = R"({"file": "", "size": 15})";
  EXPECT_EQ(error_of(theme_text("15", kLayout)), "theme.json:4: '/font' must be an object");
  EXPECT_EQ(error_of(theme_text(R"({"file": "", "size": 200})", kLayout)),
            "theme.json:4: '/font/size' must be between 6 and 72");
  EXPECT_EQ(error_of(theme_text(font, R"({"margin": 8, "panel_width": 300})")),
            "theme.json:5: missing 'transport_height'");
  EXPECT_EQ(error_of(theme_text(font, R"({"margin": 8, "panel_width": 300, "transport_height": 60,
  "colour": 1})")),
            "theme.json:6: unknown key 'colour'");
  EXPECT_EQ(error_of("{\n  \"format\": \"kosei-ui-theme\",\n  \"version\": 1,\n  \"font\": {\n}")
                .rfind("theme.json:5: invalid JSON: ", 0),
            0u);
  EXPECT_EQ(error_of("{}"), "theme.json:1: missing 'format'");
  const Result<UiTheme> missing = read_ui_theme("/nonexistent/theme.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().what().rfind("/nonexistent/theme.json: ", 0), 0u);
}

}  // namespace
}  // namespace kosei

// Where the viewer finds its assets (app/platform/assets.h) and what it does when they are
// missing or broken: warnings, the embedded theme, no window icon; never a failure.
#include "app/platform/assets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/platform/window_icon.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

const std::string kSourceAssets = std::string(KOSEI_SOURCE_DIR) + "/assets";

// A folder laid out like an installed prefix: PREFIX/bin/kosei and PREFIX/share/kosei/.
fs::path fake_prefix(const std::string& tag) {
  const fs::path prefix = testing::temp_dir(tag);
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "kosei");
  fs::copy(kSourceAssets, prefix / "share" / "kosei",
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  return prefix;
}

TEST(ViewerAssets, LookupOrderIsOverrideThenInstalledThenSourceTree) {
  const fs::path prefix = fake_prefix("assets-lookup");
  const std::string exe = (prefix / "bin" / "kosei").string();
  const std::string installed = (prefix / "share" / "kosei").lexically_normal().string();

  AssetLookup found = find_assets(kSourceAssets, exe, "/nonexistent");
  EXPECT_EQ(found.dir, kSourceAssets);  // the override wins
  EXPECT_TRUE(found.warnings.empty());

  found = find_assets("", exe, kSourceAssets);
  EXPECT_EQ(found.dir, installed);  // next to the executable, before the source tree

  found = find_assets("", "/nonexistent/bin/kosei", kSourceAssets);
  EXPECT_EQ(found.dir, kSourceAssets);  // the build tree's viewer

  found = find_assets("/nonexistent/assets", exe, kSourceAssets);
  EXPECT_EQ(found.dir, installed);  // a bad override is skipped, with a warning
  ASSERT_EQ(found.warnings.size(), 1u);
  EXPECT_NE(found.warnings[0].find("KOSEI_ASSETS=/nonexistent/assets"), std::string::npos);

  found = find_assets("", "", "");
  EXPECT_EQ(found.dir, "");
  ASSERT_EQ(found.warnings.size(), 1u);
  EXPECT_NE(found.warnings[0].find("no assets folder found"), std::string::npos);
}

TEST(ViewerAssets, TheShippedAssetsLoadWithoutWarnings) {
  const ViewerAssets assets = load_viewer_assets(find_assets(kSourceAssets, "", ""));
  EXPECT_TRUE(assets.warnings.empty());
  EXPECT_EQ(assets.theme.font.size, 15.0f);
  EXPECT_EQ(assets.icon, kSourceAssets + "/icons/kosei.png");
  const Result<IconImage> icon = load_icon_png(assets.icon);
  ASSERT_TRUE(icon.ok()) << icon.error().what();
  EXPECT_EQ(icon->width, 64);
  EXPECT_EQ(icon->height, 64);
  EXPECT_EQ(icon->rgba.size(), 64u * 64u * 4u);
  EXPECT_EQ(icon->rgba[3], 0);  // the corner is transparent (rounded square)
  const size_t centre = (32 * 64 + 32) * 4;
  EXPECT_EQ(icon->rgba[centre + 3], 255);
}

TEST(ViewerAssets, NoFolderOrABrokenThemeFallsBackToTheEmbeddedTheme) {
  const ViewerAssets none = load_viewer_assets(find_assets("", "", ""));
  EXPECT_EQ(none.dir, "");
  EXPECT_EQ(none.icon, "");
  EXPECT_EQ(none.theme.layout.panel_width, embedded_ui_theme().layout.panel_width);
  EXPECT_EQ(none.warnings.size(), 1u);

  const fs::path prefix = fake_prefix("assets-broken-theme");
  const fs::path dir = prefix / "share" / "kosei";
  std::ofstream(dir / "ui" / "theme.json") << "{\n  \"format\": \"kosei-ui-theme\",\n  oops\n}\n";
  const ViewerAssets broken = load_viewer_assets(find_assets(dir.string(), "", ""));
  EXPECT_EQ(broken.dir, dir.string());
  EXPECT_EQ(broken.theme.font.file, embedded_ui_theme().font.file);
  ASSERT_EQ(broken.warnings.size(), 1u);
  EXPECT_NE(broken.warnings[0].find((dir / "ui" / "theme.json").string() + ":3: invalid JSON"),
            std::string::npos)
      << broken.warnings[0];
}

TEST(WindowIcon, AMissingOrBadIconIsAnErrorValue) {
  const Result<IconImage> missing = load_icon_png("/nonexistent/kosei.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().what().rfind("/nonexistent/kosei.png: cannot read the icon", 0), 0u)
      << missing.error().what();
  const fs::path bad = testing::temp_dir("assets-bad-icon") / "kosei.png";
  std::ofstream(bad) << "not a png";
  const Result<IconImage> garbage = load_icon_png(bad.string());
  ASSERT_FALSE(garbage.ok());
  EXPECT_NE(garbage.error().what().find("cannot read the icon"), std::string::npos);
}

}  // namespace
}  // namespace kosei

#include "app/platform/assets.h"

#include <cstdlib>
#include <filesystem>

#include "app/platform/window_icon.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

// The marker of an assets folder: every complete one holds the theme.
bool holds_assets(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "ui" / "theme.json", ec);
}

}  // namespace

AssetLookup find_assets(const std::string& env_override, const std::string& executable,
                        const std::string& compiled_in) {
  AssetLookup out;
  if (!env_override.empty()) {
    if (holds_assets(env_override)) {
      out.dir = env_override;
      return out;
    }
    out.warnings.push_back("kosei: warning: KOSEI_ASSETS=" + env_override +
                           " holds no ui/theme.json; looking elsewhere");
  }
  if (!executable.empty()) {
    const fs::path installed = fs::path(executable).parent_path().parent_path() / "share" / "kosei";
    if (holds_assets(installed)) {
      out.dir = installed.lexically_normal().string();
      return out;
    }
  }
  if (!compiled_in.empty() && holds_assets(compiled_in)) {
    out.dir = compiled_in;
    return out;
  }
  out.warnings.push_back(
      "kosei: warning: no assets folder found (set KOSEI_ASSETS); using the built-in theme and "
      "no window icon");
  return out;
}

ViewerAssets load_viewer_assets(AssetLookup lookup) {
  ViewerAssets out;
  out.dir = std::move(lookup.dir);
  out.warnings = std::move(lookup.warnings);
  out.theme = embedded_ui_theme();
  if (out.dir.empty()) return out;
  out.icon = window_icon_path(out.dir);
  const std::string theme_path = (fs::path(out.dir) / "ui" / "theme.json").string();
  if (Result<UiTheme> theme = read_ui_theme(theme_path); theme)
    out.theme = std::move(theme).value();
  else
    out.warnings.push_back("kosei: warning: " + theme.error().what() +
                           " (using the built-in theme)");
  return out;
}

int print_viewer_assets(std::ostream& out, std::ostream& err) {
  const ViewerAssets assets = load_viewer_assets(find_viewer_assets());
  for (const std::string& w : assets.warnings) err << w << "\n";
  if (assets.dir.empty()) {
    out << "assets: none found\n";
    return 1;
  }
  out << "assets: " << assets.dir << "\n";
  out << "theme: " << (fs::path(assets.dir) / "ui" / "theme.json").string() << " (font "
      << (assets.theme.font.file.empty() ? std::string("built-in") : assets.theme.font.file) << ", "
      << assets.theme.font.size << " px)\n";
  const Result<IconImage> icon = load_icon_png(assets.icon);
  if (!icon) {
    err << "kosei: warning: " << icon.error().what() << "\n";
    out << "icon: " << assets.icon << " (unreadable)\n";
    return 1;
  }
  out << "icon: " << assets.icon << " (" << icon->width << "x" << icon->height << ")\n";
  return assets.warnings.empty() ? 0 : 1;
}

AssetLookup find_viewer_assets() {
  const char* env = std::getenv("KOSEI_ASSETS");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return find_assets(env != nullptr ? env : "", ec ? std::string() : exe.string(),
                     KOSEI_SOURCE_ASSETS_DIR);
}

}  // namespace kosei

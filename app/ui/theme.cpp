#include "app/ui/theme.h"

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>

#include "core/base/file_io.h"
#include "core/base/json_error.h"
#include "core/base/json_lines.h"

namespace kosei {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "kosei-ui-theme";
constexpr int kVersion = 1;

// Thrown inside parse_ui_theme() only, to keep the readers short.
struct ReadError {
  Error error;
};

class Reader {
 public:
  Reader(const std::string& file, std::map<std::string, int> lines)
      : file_(file), lines_(std::move(lines)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw ReadError{Error{file_, json_line_of(lines_, pointer), message}};
  }
  // `j` must be an object with exactly the keys of `required`, plus any of `optional`.
  void object(const Json& j, const std::string& p, std::initializer_list<const char*> required,
              std::initializer_list<const char*> optional = {}) const {
    if (!j.is_object()) fail(p, (p.empty() ? "the theme" : "'" + p + "'") + " must be an object");
    const auto listed = [](std::initializer_list<const char*> names, const std::string& key) {
      return std::any_of(names.begin(), names.end(), [&](const char* n) { return key == n; });
    };
    for (const auto& item : j.items())
      if (!listed(required, item.key()) && !listed(optional, item.key()))
        fail(p + "/" + item.key(), "unknown key '" + item.key() + "'");
    for (const char* key : required)
      if (!j.contains(key)) fail(p, "missing '" + std::string(key) + "'");
  }
  // The number at j[key], which must lie in [lo, hi].
  float number(const Json& j, const std::string& p, const char* key, double lo, double hi) const {
    const Json& v = j.at(key);
    const std::string where = p + "/" + key;
    if (!v.is_number()) fail(where, "'" + where + "' must be a number");
    const double d = v.get<double>();
    if (!(d >= lo && d <= hi))
      fail(where, "'" + where + "' must be between " + std::to_string(static_cast<int>(lo)) +
                      " and " + std::to_string(static_cast<int>(hi)));
    return static_cast<float>(d);
  }
  std::string text(const Json& j, const std::string& p, const char* key) const {
    const Json& v = j.at(key);
    if (!v.is_string()) fail(p + "/" + key, "'" + p + "/" + key + "' must be a string");
    return v.get<std::string>();
  }

 private:
  const std::string& file_;
  std::map<std::string, int> lines_;
};

UiTheme read_theme(const Reader& r, const Json& j, const std::string& file) {
  r.object(j, "", {"format", "version", "font", "layout"}, {"about"});
  if (r.text(j, "", "format") != kFormat)
    r.fail("/format", "format must be \"" + std::string(kFormat) + "\"");
  if (!j["version"].is_number_integer() || j["version"].get<int>() != kVersion)
    r.fail("/version",
           "unsupported version (this kosei reads version " + std::to_string(kVersion) + ")");
  if (j.contains("about")) r.text(j, "", "about");
  UiTheme theme;
  const Json& font = j["font"];
  r.object(font, "/font", {"file", "size"});
  theme.font.file = r.text(font, "/font", "file");
  if (!theme.font.file.empty() && std::filesystem::path(theme.font.file).is_relative())
    theme.font.file = (std::filesystem::path(file).parent_path() / theme.font.file).string();
  theme.font.size = r.number(font, "/font", "size", 6, 72);
  const Json& layout = j["layout"];
  r.object(layout, "/layout", {"margin", "panel_width", "transport_height"});
  theme.layout.margin = r.number(layout, "/layout", "margin", 0, 200);
  theme.layout.panel_width = r.number(layout, "/layout", "panel_width", 120, 2000);
  theme.layout.transport_height = r.number(layout, "/layout", "transport_height", 32, 400);
  return theme;
}

}  // namespace

Result<UiTheme> parse_ui_theme(std::string_view text, const std::string& file) {
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    return Error{file, json_line_at(text, e.byte), "invalid JSON: " + json_error_message(e.what())};
  }
  try {
    return read_theme(Reader(file, json_value_lines(text)), j, file);
  } catch (const ReadError& e) {
    return e.error;
  }
}

Result<UiTheme> read_ui_theme(const std::string& path) {
  const Result<std::string> text = read_text_file(path, size_t{1} << 20);
  if (!text) return text.error();
  return parse_ui_theme(*text, path);
}

// The embedded copy is checked by tests/app/ui/theme_test.cpp; were it ever broken, the built-in
// font and PanelLayout's defaults (today's layout) are used rather than failing the viewer.
UiTheme embedded_ui_theme() {
  Result<UiTheme> theme = parse_ui_theme(embedded_ui_theme_json(), "assets/ui/theme.json");
  return theme ? std::move(theme).value() : UiTheme{};
}

}  // namespace kosei

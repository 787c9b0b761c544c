#include "app/editor/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/base/file_io.h"

namespace kosei {

namespace {

namespace fs = std::filesystem;

// `path` absolute and lexically normal, or "" when it cannot be made absolute.
std::string normalised(const std::string& path) {
  if (path.empty()) return {};
  std::error_code ec;
  const fs::path absolute = fs::absolute(fs::path(path), ec);
  if (ec) return {};
  return absolute.lexically_normal().string();
}

// The length of the UTF-8 sequence starting with `lead`, 0 when `lead` cannot start one.
size_t sequence_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xc2 && lead <= 0xdf) return 2;
  if (lead >= 0xe0 && lead <= 0xef) return 3;
  if (lead >= 0xf0 && lead <= 0xf4) return 4;
  return 0;
}

// True when `s` is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool valid_utf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    const auto lead = static_cast<unsigned char>(s[i]);
    const size_t n = sequence_length(lead);
    if (n == 0 || i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return false;
    if (n >= 3) {
      const auto second = static_cast<unsigned char>(s[i + 1]);
      if (lead == 0xe0 && second < 0xa0) return false;  // overlong
      if (lead == 0xed && second > 0x9f) return false;  // surrogate
      if (lead == 0xf0 && second < 0x90) return false;  // overlong
      if (lead == 0xf4 && second > 0x8f) return false;  // past U+10FFFF
    }
    i += n;
  }
  return true;
}

bool has_control_characters(std::string_view s) {
  return std::any_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

// A line of the recent-files text that can be an entry.
bool usable_line(std::string_view line) {
  return !line.empty() && line.front() == '/' && valid_utf8(line) && !has_control_characters(line);
}

}  // namespace

void RecentFiles::add(const std::string& path) {
  const std::string entry = normalised(path);
  if (entry.empty()) return;
  paths_.erase(std::remove(paths_.begin(), paths_.end(), entry), paths_.end());
  paths_.insert(paths_.begin(), entry);
  if (paths_.size() > kMaxRecentFiles) paths_.resize(kMaxRecentFiles);
}

void RecentFiles::remove(const std::string& path) {
  const std::string entry = normalised(path);
  paths_.erase(std::remove(paths_.begin(), paths_.end(), entry), paths_.end());
}

RecentFiles RecentFiles::parse(std::string_view text) {
  RecentFiles recent;
  while (!text.empty() && recent.paths_.size() < kMaxRecentFiles) {
    const size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!usable_line(line)) continue;
    const std::string entry = fs::path(line).lexically_normal().string();
    if (std::find(recent.paths_.begin(), recent.paths_.end(), entry) == recent.paths_.end())
      recent.paths_.push_back(entry);
  }
  return recent;
}

std::string RecentFiles::serialise() const {
  std::string text;
  for (const std::string& p : paths_) text += p + "\n";
  return text;
}

std::string recent_files_path() {
  const char* config = std::getenv("XDG_CONFIG_HOME");
  if (config != nullptr && *config != '\0')
    return (fs::path(config) / "kosei" / "recent.txt").string();
  const char* home = std::getenv("HOME");
  if (home != nullptr && *home != '\0')
    return (fs::path(home) / ".config" / "kosei" / "recent.txt").string();
  return {};
}

Result<RecentFiles> load_recent_files(const std::string& file) {
  if (file.empty()) return RecentFiles{};
  std::error_code ec;
  if (fs::symlink_status(file, ec).type() == fs::file_type::not_found) return RecentFiles{};
  Result<std::string> text = read_text_file(file, size_t{1} << 20);
  if (!text) return text.error();
  return RecentFiles::parse(*text);
}

Status save_recent_files(const RecentFiles& recent, const std::string& file) {
  if (file.empty()) return Ok{};
  const fs::path folder = fs::path(file).parent_path();
  std::error_code ec;
  if (!folder.empty()) fs::create_directories(folder, ec);
  if (ec) return Error{folder.string(), 0, "cannot create folder: " + ec.message()};
  return write_file_atomic(file, recent.serialise());
}

bool recent_file_exists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace kosei

#include "app/editor/file_browser.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/formats/motion_io.h"

namespace kosei {

namespace {

namespace fs = std::filesystem;

// Case-insensitive (ASCII) name order, ties broken by the exact name so the order is total.
bool name_less(const std::string& a, const std::string& b) {
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  const bool less = std::lexicographical_compare(
      a.begin(), a.end(), b.begin(), b.end(), [&](char x, char y) { return lower(x) < lower(y); });
  const bool greater = std::lexicographical_compare(
      b.begin(), b.end(), a.begin(), a.end(), [&](char x, char y) { return lower(x) < lower(y); });
  if (less != greater) return less;
  return a < b;
}

// Folders before files; Parent first of all.
int group(EntryKind kind) {
  switch (kind) {
    case EntryKind::Parent:
      return 0;
    case EntryKind::Folder:
      return 1;
    case EntryKind::Motion:
    case EntryKind::Session:
      return 2;
  }
  return 2;
}

bool entry_less(const BrowserEntry& a, const BrowserEntry& b) {
  if (group(a.kind) != group(b.kind)) return group(a.kind) < group(b.kind);
  return name_less(a.name, b.name);
}

// The listing entry for `entry`, or false when it is hidden, not listable, or cannot be examined.
bool make_entry(const fs::directory_entry& entry, BrowserEntry& out) {
  const std::string name = entry.path().filename().string();
  if (name.empty() || name.front() == '.') return false;
  std::error_code ec;
  const fs::file_status st = entry.status(ec);  // follows links
  if (ec) return false;
  out.name = name;
  out.path = entry.path().lexically_normal().string();
  if (fs::is_directory(st)) {
    out.kind = EntryKind::Folder;
    out.size = 0;
    return true;
  }
  if (!fs::is_regular_file(st)) return false;
  if (is_motion_file(name)) {
    out.kind = EntryKind::Motion;
  } else if (is_session_file(name)) {
    out.kind = EntryKind::Session;
  } else {
    return false;
  }
  out.size = entry.file_size(ec);
  if (ec) out.size = 0;
  return true;
}

Error folder_error(const std::string& folder, const std::string& message) {
  return Error{folder, 0, message};
}

}  // namespace

bool is_motion_file(const std::string& path) {
  const std::string ext = file_extension(path);
  return ext == ".bvh" || ext == ".gltf" || ext == ".glb";
}

bool is_session_file(const std::string& path) {
  return file_extension(path) == ".json";
}

std::string normal_folder(const std::string& folder) {
  std::string given = folder.empty() ? std::string(".") : folder;
  const char* home = std::getenv("HOME");
  if (home != nullptr && *home != '\0' && given.front() == '~' &&
      (given.size() == 1 || given[1] == '/'))
    given = std::string(home) + given.substr(1);
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(given), ec);
  if (ec) p = fs::path(folder);
  p = p.lexically_normal();
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

Result<std::vector<BrowserEntry>> list_folder(const std::string& folder) {
  const std::string dir = normal_folder(folder);
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (st.type() == fs::file_type::not_found) return folder_error(dir, "no such folder");
  if (!ec && !fs::is_directory(st)) return folder_error(dir, "not a folder");
  fs::directory_iterator it(dir, ec);
  if (ec) return folder_error(dir, "cannot open folder: " + ec.message());
  std::vector<BrowserEntry> entries;
  const fs::path parent = fs::path(dir).parent_path();
  if (dir != "/" && !parent.empty())
    entries.push_back({"..", parent.string(), EntryKind::Parent, 0});
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) return folder_error(dir, "cannot read folder: " + ec.message());
    BrowserEntry entry;
    if (make_entry(*it, entry)) entries.push_back(std::move(entry));
  }
  if (ec) return folder_error(dir, "cannot read folder: " + ec.message());
  std::sort(entries.begin(), entries.end(), entry_less);
  return entries;
}

}  // namespace kosei

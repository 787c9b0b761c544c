// The recently opened motion and session files, most recent first, kept between runs in a text
// file (one absolute path per line, UTF-8) under the user's configuration folder. No ImGui: the
// file window (file_window.h) shows the list, app_commands adds to it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace kosei {

// The longest list kept; older entries fall off the end.
inline constexpr size_t kMaxRecentFiles = 12;

// Absolute, lexically normal paths, most recent first, without duplicates, at most
// kMaxRecentFiles. Entries whose files have since disappeared are kept (shown greyed).
class RecentFiles {
 public:
  // Puts `path` (made absolute against the working directory and lexically normalised) at the
  // front; an equal entry already in the list moves there instead of appearing twice. An empty
  // path is ignored.
  void add(const std::string& path);
  // Removes the entry equal to `path` (after the same normalisation); no-op when absent.
  void remove(const std::string& path);
  // The entries, most recent first.
  const std::vector<std::string>& paths() const { return paths_; }
  bool empty() const { return paths_.empty(); }

  // The list read from `text` (one path per line, "\n" or "\r\n"), first line most recent.
  // Lines that are empty, not absolute, not valid UTF-8 or hold control characters are skipped;
  // duplicates keep their first position; at most kMaxRecentFiles are kept.
  static RecentFiles parse(std::string_view text);
  // The list as text for parse(): one path per line, each ending in "\n".
  std::string serialise() const;

 private:
  std::vector<std::string> paths_;
};

// Where the list is kept: $XDG_CONFIG_HOME/kosei/recent.txt, else $HOME/.config/kosei/recent.txt,
// or "" when neither variable is set (or both are empty), which turns persistence off.
std::string recent_files_path();

// Reads the list from `file`. A missing file gives an empty list; an unreadable one (a folder, no
// permission) gives the read error naming `file`. An empty `file` gives an empty list.
Result<RecentFiles> load_recent_files(const std::string& file);

// Writes the list to `file` atomically, creating its folder first. Errors name the folder or the
// file. An empty `file` writes nothing and succeeds (persistence off).
Status save_recent_files(const RecentFiles& recent, const std::string& file);

// True when `path` names an existing regular file (or a link to one): entries for which this is
// false are shown greyed.
bool recent_file_exists(const std::string& path);

}  // namespace kosei

#include "app/editor/file_window.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <system_error>

#include "app/editor/app_state.h"
#include "core/formats/motion_io.h"

namespace kosei {

namespace {

namespace fs = std::filesystem;

}  // namespace

const char* export_extension(ExportFormat format) {
  switch (format) {
    case ExportFormat::Glb:
      return ".glb";
    case ExportFormat::Gltf:
      return ".gltf";
    case ExportFormat::Bvh:
      return ".bvh";
  }
  return ".glb";
}

void enter_folder(FileWindowState& files, const std::string& folder) {
  const std::string target = normal_folder(folder);
  const bool refresh = files.folder.empty() || target == files.folder;
  files.listed = true;
  Result<std::vector<BrowserEntry>> listing = list_folder(target);
  if (!listing) {
    files.listing_error = listing.error().what();
    files.folder_input = folder.empty() ? target : folder;
    if (refresh) {
      files.folder = target;
      files.listing.clear();
      files.selected.clear();
    }
    return;
  }
  files.listing = std::move(*listing);
  files.listing_error.clear();
  files.folder = target;
  files.folder_input = target;
  if (!refresh) {
    files.selected.clear();
    return;
  }
  std::erase_if(files.selected, [&](const std::string& path) {
    return std::none_of(files.listing.begin(), files.listing.end(),
                        [&](const BrowserEntry& e) { return !e.is_dir() && e.path == path; });
  });
}

void click_file(FileWindowState& files, const BrowserEntry& entry, bool ctrl) {
  if (entry.is_dir()) return;
  std::vector<std::string>& sel = files.selected;
  if (!ctrl) {
    sel = {entry.path};
    return;
  }
  const auto at = std::find(sel.begin(), sel.end(), entry.path);
  if (at != sel.end()) {
    sel.erase(at);
  } else {
    sel.push_back(entry.path);
  }
}

std::vector<std::string> selected_motions(const FileWindowState& files) {
  std::vector<std::string> out;
  for (const std::string& p : files.selected)
    if (is_motion_file(p)) out.push_back(p);
  return out;
}

std::vector<std::string> selected_sessions(const FileWindowState& files) {
  std::vector<std::string> out;
  for (const std::string& p : files.selected)
    if (is_session_file(p)) out.push_back(p);
  return out;
}

std::string with_extension(const std::string& name, const std::string& extension) {
  static const std::array<const char*, 6> kWritten = {".glb",  ".gltf", ".bvh",
                                                      ".json", ".svg",  ".png"};
  std::string base = name;
  // A name that is only an extension (".png") has none as far as std::filesystem goes.
  const std::string file = fs::path(name).filename().string();
  const std::string ext =
      file_extension(!file.empty() && file.front() == '.' ? "blend" + file : file);
  if (std::find(kWritten.begin(), kWritten.end(), ext) != kWritten.end())
    base.resize(base.size() - ext.size());
  if (base.empty() || base.back() == '/') base += "blend";
  return base + extension;
}

std::string output_path(const std::string& folder, const std::string& name) {
  const fs::path p(name);
  return (p.is_absolute() ? p : fs::path(folder) / p).lexically_normal().string();
}

void ensure_recent_loaded(FileWindowState& files) {
  if (files.recent_loaded) return;
  files.recent_loaded = true;
  Result<RecentFiles> recent = load_recent_files(recent_files_path());
  if (recent) {
    files.recent = std::move(*recent);
    files.recent_error.clear();
  } else {
    files.recent_error = recent.error().what();
  }
}

void note_opened(FileWindowState& files, const std::string& path) {
  // Re-read first: another kosei may have opened files since (its entries are kept).
  Result<RecentFiles> on_disk = load_recent_files(recent_files_path());
  if (on_disk) files.recent = std::move(*on_disk);
  files.recent_loaded = true;
  files.recent.add(path);
  const Status s = save_recent_files(files.recent, recent_files_path());
  files.recent_error = s ? "" : s.error().what();
}

void request_dropped_files(const std::vector<std::string>& paths, Requests& requests,
                           std::vector<Notice>& notices) {
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      notices.push_back({path + ": a folder (drop motion files or a session)", true});
    } else if (is_motion_file(path)) {
      requests.add_files.push_back(path);
    } else if (is_session_file(path)) {
      requests.load_session = path;
    } else {
      notices.push_back(
          {path + ": not a motion file (.bvh .gltf .glb) or a session (.json)", true});
    }
  }
}

}  // namespace kosei

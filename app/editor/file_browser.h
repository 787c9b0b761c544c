// The listing of one folder for the file window (file_window.h): sub-folders and the files the app
// can open, in a stable order. No ImGui.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace kosei {

// What an entry of a listing is.
enum class EntryKind {
  Parent,   // ".." (the folder above)
  Folder,   // a sub-folder (or a link to one)
  Motion,   // .bvh, .gltf or .glb
  Session,  // .json
};

// One line of a folder listing.
struct BrowserEntry {
  std::string name;  // file name as on disk (".." for the parent)
  std::string path;  // absolute, lexically normal
  EntryKind kind = EntryKind::Folder;
  std::uintmax_t size = 0;  // bytes; 0 for folders
  bool is_dir() const { return kind == EntryKind::Parent || kind == EntryKind::Folder; }
};

// True for the motion file extensions load_motion reads (.bvh .gltf .glb, any case).
bool is_motion_file(const std::string& path);
// True for session files (.json, any case).
bool is_session_file(const std::string& path);

// `folder` made absolute (against the working directory; a leading "~" is $HOME) and lexically
// normal, without a trailing separator (except the root "/"). "" is the working directory.
std::string normal_folder(const std::string& folder);

// The entries of `folder` (normalised with normal_folder): first ".." unless `folder` is the root,
// then the sub-folders, then the motion and session files, each group sorted by name ignoring
// ASCII case (ties by exact name). Hidden entries (names starting with '.') and other files are
// left out; an entry that cannot be examined (a dangling link) is left out. Errors name the folder:
// "FOLDER: no such folder", "FOLDER: not a folder", "FOLDER: cannot open folder: <reason>".
Result<std::vector<BrowserEntry>> list_folder(const std::string& folder);

}  // namespace kosei

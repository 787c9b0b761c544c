// The file window (Ctrl+O): browse a folder, open or add motion files, load a session, reopen a
// recent file, and export the blend, save the session or the analysis graphs. The window only
// fills AppState::requests; app_commands carries them out after the UI pass and calls
// note_opened() for every file it opened, so the recent list also learns of files opened from the
// command line, by drag and drop or by a script. The state and helpers here need no ImGui
// context; app/ui/files.h draws the window.
#pragma once

#include <string>
#include <vector>

#include "app/editor/file_browser.h"
#include "app/editor/recent_files.h"

namespace kosei {

struct AppState;  // app/editor/app_state.h (which holds a FileWindowState)
struct Requests;  // app/editor/app_state.h
struct Notice;    // app/editor/app_state.h

// The formats the blend can be exported to, in the order of the format combo.
enum class ExportFormat { Glb = 0, Gltf = 1, Bvh = 2 };
// The extension of `format`, with the dot (".glb").
const char* export_extension(ExportFormat format);

// What the file window remembers between frames.
struct FileWindowState {
  std::string folder;                 // the folder listed (absolute); "" = the working directory
  std::string folder_input;           // the path input's text (applied on Enter)
  std::vector<BrowserEntry> listing;  // list_folder(folder), refreshed on entering a folder
  std::string listing_error;          // why `folder` could not be listed ("" = listed)
  bool listed = false;                // `listing` belongs to `folder`
  std::vector<std::string> selected;  // paths of the selected files, in the order clicked
  std::string output_name = "blend.glb";  // relative to `folder`, or absolute
  ExportFormat format = ExportFormat::Glb;
  bool graphs_png = false;  // save the graphs as .png, else .svg
  RecentFiles recent;
  bool recent_loaded = false;  // `recent` was read from recent_files_path()
  std::string recent_error;    // the last failed read or write of the recent list
  std::string last_clicked;    // the entry of the last click, so a double-click must hit it twice
  float below_listing_height = 0.0f;  // layout: the height of what follows the listing (pixels)
};

// Lists `folder` (normal_folder) into `files` and makes it the current folder; the path input
// follows. Entering another folder clears the selection; re-entering the current one (a refresh)
// keeps the selected files that are still listed. When `folder` cannot be listed, listing_error
// says why and the path input keeps the text: another folder leaves the current folder and its
// listing as they were, the current one (or the first folder) is shown with an empty listing.
void enter_folder(FileWindowState& files, const std::string& folder);

// A click on a file entry: without `ctrl` the selection becomes that file alone; with `ctrl` the
// file is added to the selection, or removed when it was selected. Folders are not selectable.
void click_file(FileWindowState& files, const BrowserEntry& entry, bool ctrl);

// The selected motion files / session files, in the order clicked.
std::vector<std::string> selected_motions(const FileWindowState& files);
std::vector<std::string> selected_sessions(const FileWindowState& files);

// `name` with its extension replaced by `extension` (".glb") when it has one of the extensions the
// window writes (.glb .gltf .bvh .json .svg .png, any case), else with `extension` appended;
// "blend" + extension when `name` is empty or only an extension.
std::string with_extension(const std::string& name, const std::string& extension);

// The path `name` names in `folder`: `name` itself when absolute, else folder/name; lexically
// normal.
std::string output_path(const std::string& folder, const std::string& name);

// Loads the recent list from recent_files_path() unless already loaded (errors go to
// recent_error; the list is then empty).
void ensure_recent_loaded(FileWindowState& files);

// Records that `path` was opened (a motion file or a session): moves it to the front of the
// recent list and saves the list (recent_error holds a failure to save). Call after a successful
// open.
void note_opened(FileWindowState& files, const std::string& path);

// Turns files dropped on the window into requests: motion files are appended to add_files, a
// session (.json) becomes load_session (the last one dropped when several are), anything else
// (a folder, another file type) adds an error notice naming it.
void request_dropped_files(const std::vector<std::string>& paths, Requests& requests,
                           std::vector<Notice>& notices);

}  // namespace kosei

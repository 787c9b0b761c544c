// Autosave of the editing session, so that hours of slider work survive a crash: while the viewer
// runs, the session (app_commands.h current_session(): inputs, analysis options, mirroring, every
// ratio) is written atomically to <config>/kosei/autosave-<pid>.json a few seconds after it last
// changed; a clean exit removes the file. At start, a file left by a process that no longer runs
// is a crashed session: the viewer offers to restore it (AppState::restore_offer). Sessions of the
// built-in demo have no files and are not autosaved. No GL, no ImGui.
#pragma once

#include <string>
#include <vector>

#include "app/editor/app_state.h"

namespace kosei {

// The folder autosaves live in ($XDG_CONFIG_HOME/kosei, else $HOME/.config/kosei; "" when neither
// is set: autosave is then off).
std::string autosave_folder();

// Autosave files in `folder` left by processes that no longer run, newest first.
std::vector<std::string> orphaned_autosaves(const std::string& folder);

class Autosaver {
 public:
  // Autosaves into `folder` (nothing when empty) under this process's id.
  explicit Autosaver(std::string folder);
  Autosaver(const Autosaver&) = delete;
  Autosaver& operator=(const Autosaver&) = delete;
  // Removes this process's autosave (a clean exit).
  ~Autosaver();

  // Call once per frame with a monotonic time in seconds: when what the session holds changed
  // and then stayed the same for kDelaySeconds, writes it. A failed write becomes one error
  // notice (not repeated until a write succeeds again).
  void update(AppState& state, double now_s);

  const std::string& path() const { return path_; }
  static constexpr double kDelaySeconds = 2.0;
  static constexpr double kCheckSeconds = 0.5;  // a check builds the session's text

 private:
  std::string path_;
  std::string saved_;    // the fingerprint last written
  std::string pending_;  // the fingerprint seen changing
  double changed_at_ = 0.0;
  double checked_at_ = -1e30;
  bool failing_ = false;
};

}  // namespace kosei

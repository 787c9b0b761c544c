#include "app/editor/autosave.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <filesystem>

#include "app/editor/app_commands.h"
#include "core/session/session.h"

namespace kosei {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPrefix = "autosave-";

// The process id in an autosave file name, or 0.
long autosave_pid(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name.rfind(kPrefix, 0) != 0 || file.extension() != ".json") return 0;
  const std::string digits = file.stem().string().substr(std::char_traits<char>::length(kPrefix));
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(),
                                     [](unsigned char c) { return std::isdigit(c) != 0; }))
    return 0;
  return std::strtol(digits.c_str(), nullptr, 10);
}

bool process_runs(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// What the session holds, as text: equal fingerprints give equal session files.
std::string fingerprint(const AppState& state, const std::string& path) {
  Result<Session> session = current_session(state);
  return session ? session_text(*session, path) : std::string();
}

}  // namespace

std::string autosave_folder() {
  const char* config = std::getenv("XDG_CONFIG_HOME");
  if (config != nullptr && *config != '\0') return (fs::path(config) / "kosei").string();
  const char* home = std::getenv("HOME");
  if (home != nullptr && *home != '\0') return (fs::path(home) / ".config" / "kosei").string();
  return {};
}

std::vector<std::string> orphaned_autosaves(const std::string& folder) {
  std::vector<std::pair<fs::file_time_type, std::string>> found;
  std::error_code ec;
  if (folder.empty() || !fs::is_directory(folder, ec)) return {};
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    const long pid = autosave_pid(e.path());
    if (pid <= 0 || process_runs(pid)) continue;
    found.emplace_back(e.last_write_time(ec), e.path().string());
  }
  std::sort(found.begin(), found.end(), std::greater<>());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

Autosaver::Autosaver(std::string folder) {
  if (!folder.empty())
    path_ = (fs::path(folder) / (kPrefix + std::to_string(::getpid()) + ".json")).string();
}

Autosaver::~Autosaver() {
  std::error_code ec;
  if (!path_.empty()) fs::remove(path_, ec);
}

void Autosaver::update(AppState& state, double now_s) {
  if (path_.empty() || state.performers.empty() || now_s - checked_at_ < kCheckSeconds) return;
  checked_at_ = now_s;
  std::string now = fingerprint(state, path_);
  if (now.empty() || now == saved_) {
    pending_.clear();
    return;
  }
  if (now != pending_) {  // still changing: wait until it settles
    pending_ = std::move(now);
    changed_at_ = now_s;
    return;
  }
  if (now_s - changed_at_ < kDelaySeconds) return;
  std::error_code ec;
  fs::create_directories(fs::path(path_).parent_path(), ec);
  Result<Session> session = current_session(state);
  const Status s = session ? save_session(*session, path_) : Status(session.error());
  if (!s) {
    if (!failing_) notify(state, "autosave failed: " + s.error().what(), true);
    failing_ = true;
    return;
  }
  failing_ = false;
  saved_ = std::move(pending_);
  pending_.clear();
}

}  // namespace kosei

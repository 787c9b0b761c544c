// The file window's state without a window: entering folders, selecting, naming outputs, the
// recent list learning of opened files, and files dropped on the window becoming requests.
#include "app/editor/file_window.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/editor/app_state.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::write_text_file;

namespace fs = std::filesystem;

// Points XDG_CONFIG_HOME at `dir` for the life of the object.
class ConfigHome {
 public:
  explicit ConfigHome(const fs::path& dir) {
    if (const char* old = std::getenv("XDG_CONFIG_HOME")) old_ = old;
    ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  }
  ~ConfigHome() {
    if (old_) {
      ::setenv("XDG_CONFIG_HOME", old_->c_str(), 1);
    } else {
      ::unsetenv("XDG_CONFIG_HOME");
    }
  }
  ConfigHome(const ConfigHome&) = delete;
  ConfigHome& operator=(const ConfigHome&) = delete;

 private:
  std::optional<std::string> old_;
};

const BrowserEntry& entry_named(const FileWindowState& files, const std::string& name) {
  for (const BrowserEntry& e : files.listing)
    if (e.name == name) return e;
  throw std::runtime_error("no entry " + name);
}

// A folder with two motion files, a session and a sub-folder.
fs::path sample_folder() {
  const fs::path dir = testing::temp_dir("ui-files");
  write_text_file(dir / "a.bvh", "a");
  write_text_file(dir / "b.glb", "b");
  write_text_file(dir / "s.json", "{}");
  fs::create_directories(dir / "sub");
  write_text_file(dir / "sub" / "c.bvh", "c");
  return dir;
}

TEST(FileWindow, EnteringAFolderListsItAndClearsTheSelection) {
  const fs::path dir = sample_folder();
  FileWindowState files;
  enter_folder(files, dir.string());
  EXPECT_EQ(files.folder, dir.string());
  EXPECT_EQ(files.folder_input, dir.string());
  EXPECT_TRUE(files.listed);
  EXPECT_TRUE(files.listing_error.empty());
  ASSERT_EQ(files.listing.size(), 5u);  // .., sub, a.bvh, b.glb, s.json
  click_file(files, entry_named(files, "a.bvh"), false);
  enter_folder(files, (dir / "sub").string());
  EXPECT_EQ(files.folder, (dir / "sub").string());
  EXPECT_TRUE(files.selected.empty());
  ASSERT_EQ(files.listing.size(), 2u);
  EXPECT_EQ(files.listing[1].name, "c.bvh");
}

TEST(FileWindow, ABadFolderKeepsTheCurrentListingAndSaysWhy) {
  const fs::path dir = sample_folder();
  FileWindowState files;
  enter_folder(files, dir.string());
  click_file(files, entry_named(files, "a.bvh"), false);
  const std::string typed = (dir / "typo").string();
  enter_folder(files, typed);
  EXPECT_EQ(files.folder, dir.string());
  EXPECT_EQ(files.listing.size(), 5u);
  EXPECT_EQ(files.selected.size(), 1u);
  EXPECT_EQ(files.folder_input, typed);
  EXPECT_EQ(files.listing_error, typed + ": no such folder");
  enter_folder(files, dir.string());
  EXPECT_TRUE(files.listing_error.empty());
}

TEST(FileWindow, RefreshKeepsTheSelectedFilesThatStillExist) {
  const fs::path dir = sample_folder();
  FileWindowState files;
  enter_folder(files, dir.string());
  click_file(files, entry_named(files, "a.bvh"), false);
  click_file(files, entry_named(files, "b.glb"), true);
  fs::remove(dir / "b.glb");
  write_text_file(dir / "new.bvh", "n");
  enter_folder(files, files.folder);
  EXPECT_EQ(files.selected, std::vector<std::string>{(dir / "a.bvh").string()});
  EXPECT_NO_THROW(entry_named(files, "new.bvh"));
}

TEST(FileWindow, CtrlClickTogglesAndAPlainClickSelectsOne) {
  const fs::path dir = sample_folder();
  FileWindowState files;
  enter_folder(files, dir.string());
  const BrowserEntry& a = entry_named(files, "a.bvh");
  const BrowserEntry& b = entry_named(files, "b.glb");
  const BrowserEntry& s = entry_named(files, "s.json");
  click_file(files, b, false);
  click_file(files, s, true);
  click_file(files, a, true);
  EXPECT_EQ(files.selected, (std::vector<std::string>{b.path, s.path, a.path}));
  EXPECT_EQ(selected_motions(files), (std::vector<std::string>{b.path, a.path}));
  EXPECT_EQ(selected_sessions(files), std::vector<std::string>{s.path});
  click_file(files, b, true);
  EXPECT_EQ(files.selected, (std::vector<std::string>{s.path, a.path}));
  click_file(files, entry_named(files, "sub"), true);  // folders are never selected
  EXPECT_EQ(files.selected.size(), 2u);
  click_file(files, b, false);
  EXPECT_EQ(files.selected, std::vector<std::string>{b.path});
}

TEST(FileWindow, OutputNamesGetTheFormatsExtension) {
  EXPECT_EQ(with_extension("blend.glb", ".bvh"), "blend.bvh");
  EXPECT_EQ(with_extension("blend.GLTF", ".json"), "blend.json");
  EXPECT_EQ(with_extension("take", ".glb"), "take.glb");
  EXPECT_EQ(with_extension("take.v2", ".glb"), "take.v2.glb");
  EXPECT_EQ(with_extension("", ".svg"), "blend.svg");
  EXPECT_EQ(with_extension(".png", ".svg"), "blend.svg");
  EXPECT_EQ(with_extension("out/", ".bvh"), "out/blend.bvh");
  EXPECT_STREQ(export_extension(ExportFormat::Glb), ".glb");
  EXPECT_STREQ(export_extension(ExportFormat::Gltf), ".gltf");
  EXPECT_STREQ(export_extension(ExportFormat::Bvh), ".bvh");
}

TEST(FileWindow, OutputPathsAreInTheFolderUnlessAbsolute) {
  EXPECT_EQ(output_path("/work/takes", "blend.glb"), "/work/takes/blend.glb");
  EXPECT_EQ(output_path("/work/takes", "../out/blend.glb"), "/work/out/blend.glb");
  EXPECT_EQ(output_path("/work/takes", "/tmp/blend.bvh"), "/tmp/blend.bvh");
}

TEST(FileWindow, NoteOpenedAddsToTheFrontAndSavesTheList) {
  const fs::path dir = sample_folder();
  ConfigHome config(dir / "config");
  FileWindowState files;
  note_opened(files, (dir / "a.bvh").string());
  note_opened(files, (dir / "s.json").string());
  note_opened(files, (dir / "." / "a.bvh").string());
  EXPECT_TRUE(files.recent_error.empty()) << files.recent_error;
  const std::vector<std::string> expected{(dir / "a.bvh").string(), (dir / "s.json").string()};
  EXPECT_EQ(files.recent.paths(), expected);
  // A second window (another run) reads the same list.
  FileWindowState later;
  ensure_recent_loaded(later);
  EXPECT_EQ(later.recent.paths(), expected);
  // And what another run noted meanwhile is kept when this one notes a file.
  note_opened(later, (dir / "b.glb").string());
  note_opened(files, (dir / "sub" / "c.bvh").string());
  EXPECT_EQ(files.recent.paths(),
            (std::vector<std::string>{(dir / "sub" / "c.bvh").string(), (dir / "b.glb").string(),
                                      (dir / "a.bvh").string(), (dir / "s.json").string()}));
}

TEST(FileWindow, NoteOpenedReportsAListThatCannotBeSaved) {
  const fs::path dir = sample_folder();
  write_text_file(dir / "config", "a file where the folder should be");
  ConfigHome config(dir / "config");
  FileWindowState files;
  note_opened(files, (dir / "a.bvh").string());
  EXPECT_EQ(files.recent.paths(), std::vector<std::string>{(dir / "a.bvh").string()});
  EXPECT_NE(files.recent_error.find((dir / "config").string()), std::string::npos)
      << files.recent_error;
}

TEST(FileWindow, DroppedFilesBecomeRequests) {
  const fs::path dir = sample_folder();
  Requests requests;
  std::vector<Notice> notices;
  request_dropped_files(
      {(dir / "a.bvh").string(), (dir / "notes.txt").string(), (dir / "b.glb").string(),
       (dir / "s.json").string(), (dir / "sub").string()},
      requests, notices);
  EXPECT_EQ(requests.add_files,
            (std::vector<std::string>{(dir / "a.bvh").string(), (dir / "b.glb").string()}));
  EXPECT_EQ(requests.load_session, (dir / "s.json").string());
  EXPECT_TRUE(requests.open_files.empty());
  ASSERT_EQ(notices.size(), 2u);
  EXPECT_TRUE(notices[0].error);
  EXPECT_NE(notices[0].text.find("notes.txt"), std::string::npos);
  EXPECT_NE(notices[1].text.find((dir / "sub").string()), std::string::npos);
}

}  // namespace
}  // namespace kosei

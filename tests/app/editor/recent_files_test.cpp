// The recent-files list: most recent first, normalised, without duplicates, capped; its text file
// under $XDG_CONFIG_HOME (or $HOME/.config), read leniently and written atomically.
#include "app/editor/recent_files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::write_text_file;

namespace fs = std::filesystem;

// Sets an environment variable for the life of the object, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(RecentFiles, AddPutsNewestFirstAndMovesDuplicatesToTheFront) {
  RecentFiles r;
  r.add("/data/a.bvh");
  r.add("/data/b.glb");
  r.add("/data/c.json");
  r.add("/data/x/../a.bvh");  // the same file as the first, spelled differently
  EXPECT_EQ(r.paths(), (std::vector<std::string>{"/data/a.bvh", "/data/c.json", "/data/b.glb"}));
  r.add("");
  EXPECT_EQ(r.paths().size(), 3u);
}

TEST(RecentFiles, RelativePathsBecomeAbsoluteAgainstTheWorkingDirectory) {
  RecentFiles r;
  r.add("walk.bvh");
  r.add("./sub/../dance.glb");
  const fs::path cwd = fs::current_path();
  EXPECT_EQ(r.paths(),
            (std::vector<std::string>{(cwd / "dance.glb").string(), (cwd / "walk.bvh").string()}));
}

TEST(RecentFiles, KeepsAtMostTwelveDroppingTheOldest) {
  RecentFiles r;
  for (int i = 0; i < 20; ++i) r.add("/m/" + std::to_string(i) + ".bvh");
  ASSERT_EQ(r.paths().size(), kMaxRecentFiles);
  EXPECT_EQ(r.paths().front(), "/m/19.bvh");
  EXPECT_EQ(r.paths().back(), "/m/8.bvh");
}

TEST(RecentFiles, RemoveTakesOutOnlyThatEntry) {
  RecentFiles r;
  r.add("/a.bvh");
  r.add("/b.bvh");
  r.remove("/x/../a.bvh");
  r.remove("/not-there.bvh");
  EXPECT_EQ(r.paths(), std::vector<std::string>{"/b.bvh"});
}

TEST(RecentFiles, ParseSkipsUnusableLinesAndKeepsOrder) {
  const std::string text =
      "/data/first.bvh\r\n"
      "\n"
      "relative/skipped.bvh\n"
      "/data/bad-\xff-utf8.bvh\n"
      "/data/overlong-\xc0\xaf.bvh\n"
      "/data/tab\there.bvh\n"
      "/data/d\xc3\xa9j\xc3\xa0-vu.glb\n"  // UTF-8 accents are fine
      "/data/./first.bvh\n"                // a duplicate of the first
      "/data/last.json";                   // no final newline
  const RecentFiles r = RecentFiles::parse(text);
  EXPECT_EQ(r.paths(),
            (std::vector<std::string>{"/data/first.bvh", "/data/d\xc3\xa9j\xc3\xa0-vu.glb",
                                      "/data/last.json"}));
}

TEST(RecentFiles, ParseKeepsTheFirstTwelve) {
  std::string text;
  for (int i = 0; i < 15; ++i) text += "/m/" + std::to_string(i) + ".bvh\n";
  const RecentFiles r = RecentFiles::parse(text);
  ASSERT_EQ(r.paths().size(), kMaxRecentFiles);
  EXPECT_EQ(r.paths().back(), "/m/11.bvh");
}

TEST(RecentFiles, PathFollowsXdgConfigHomeThenHome) {
  {
    ScopedEnv xdg("XDG_CONFIG_HOME", "/cfg");
    ScopedEnv home("HOME", "/home/dancer");
    EXPECT_EQ(recent_files_path(), "/cfg/kosei/recent.txt");
  }
  {
    ScopedEnv xdg("XDG_CONFIG_HOME", "");
    ScopedEnv home("HOME", "/home/dancer");
    EXPECT_EQ(recent_files_path(), "/home/dancer/.config/kosei/recent.txt");
  }
  {
    ScopedEnv xdg("XDG_CONFIG_HOME", nullptr);
    ScopedEnv home("HOME", nullptr);
    EXPECT_EQ(recent_files_path(), "");
  }
}

TEST(RecentFiles, SaveCreatesTheFolderAndLoadReadsItBack) {
  const fs::path dir = testing::temp_dir("recent-files");
  ScopedEnv xdg("XDG_CONFIG_HOME", (dir / "config").c_str());
  const std::string file = recent_files_path();
  ASSERT_EQ(file, (dir / "config" / "kosei" / "recent.txt").string());
  RecentFiles r;
  r.add("/data/one.bvh");
  r.add("/data/two.glb");
  ASSERT_TRUE(save_recent_files(r, file).ok());
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "/data/two.glb\n/data/one.bvh\n");
  // Nothing but the list in its folder (the temporary file was renamed over it).
  EXPECT_EQ(
      std::distance(fs::directory_iterator(dir / "config" / "kosei"), fs::directory_iterator{}), 1);
  const Result<RecentFiles> loaded = load_recent_files(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error().what();
  EXPECT_EQ(loaded->paths(), r.paths());
}

TEST(RecentFiles, AMissingFileIsAnEmptyListAndAnEmptyPathTurnsPersistenceOff) {
  const fs::path dir = testing::temp_dir("recent-files");
  const Result<RecentFiles> missing = load_recent_files((dir / "nope" / "recent.txt").string());
  ASSERT_TRUE(missing.ok()) << missing.error().what();
  EXPECT_TRUE(missing->empty());
  const Result<RecentFiles> off = load_recent_files("");
  ASSERT_TRUE(off.ok());
  EXPECT_TRUE(off->empty());
  RecentFiles r;
  r.add("/a.bvh");
  EXPECT_TRUE(save_recent_files(r, "").ok());
}

TEST(RecentFiles, AnUnreadableListIsAnErrorNamingIt) {
  const fs::path dir = testing::temp_dir("recent-files");
  const fs::path folder_in_the_way = dir / "recent.txt";
  fs::create_directories(folder_in_the_way);
  const Result<RecentFiles> r = load_recent_files(folder_in_the_way.string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().what().find(folder_in_the_way.string()), std::string::npos)
      << r.error().what();
}

TEST(RecentFiles, SaveFailsNamingTheFolderWhenItCannotBeCreated) {
  const fs::path dir = testing::temp_dir("recent-files");
  write_text_file(dir / "file", "not a folder");
  RecentFiles r;
  r.add("/a.bvh");
  const Status s = save_recent_files(r, (dir / "file" / "kosei" / "recent.txt").string());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().what().find((dir / "file").string()), std::string::npos) << s.error().what();
}

TEST(RecentFiles, ExistsIsTrueOnlyForExistingFiles) {
  const fs::path dir = testing::temp_dir("recent-files");
  write_text_file(dir / "here.bvh", "HIERARCHY\n");
  fs::create_symlink(dir / "here.bvh", dir / "link.bvh");
  EXPECT_TRUE(recent_file_exists((dir / "here.bvh").string()));
  EXPECT_TRUE(recent_file_exists((dir / "link.bvh").string()));
  EXPECT_FALSE(recent_file_exists((dir / "gone.bvh").string()));
  EXPECT_FALSE(recent_file_exists(dir.string()));  // a folder is not an openable entry
}

}  // namespace
}  // namespace kosei

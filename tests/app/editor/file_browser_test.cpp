// The file window's folder listing: parent first, folders, then motion and session files, each
// sorted ignoring case; hidden and other files left out; errors naming the folder.
#include "app/editor/file_browser.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::write_text_file;

namespace fs = std::filesystem;

std::vector<std::string> names(const std::vector<BrowserEntry>& entries) {
  std::vector<std::string> out;
  for (const BrowserEntry& e : entries) out.push_back(e.name);
  return out;
}

TEST(FileBrowser, ListsParentThenFoldersThenFilesIgnoringCase) {
  const fs::path dir = testing::temp_dir("file-browser");
  fs::create_directories(dir / "zeta");
  fs::create_directories(dir / "Alpha");
  fs::create_directories(dir / "beta");
  write_text_file(dir / "walk.BVH", "12345");
  write_text_file(dir / "Dance.glb", "");
  write_text_file(dir / "apple.gltf", "{}");
  write_text_file(dir / "session.json", "{}");
  write_text_file(dir / "notes.txt", "left out");
  write_text_file(dir / "model.obj", "left out");
  write_text_file(dir / ".hidden.bvh", "left out");
  fs::create_directories(dir / ".git");
  const auto r = list_folder(dir.string());
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(names(*r), (std::vector<std::string>{"..", "Alpha", "beta", "zeta", "apple.gltf",
                                                 "Dance.glb", "session.json", "walk.BVH"}));
  const std::vector<BrowserEntry>& e = *r;
  EXPECT_EQ(e[0].kind, EntryKind::Parent);
  EXPECT_EQ(e[0].path, dir.parent_path().string());
  EXPECT_TRUE(e[0].is_dir());
  EXPECT_EQ(e[1].kind, EntryKind::Folder);
  EXPECT_EQ(e[1].path, (dir / "Alpha").string());
  EXPECT_TRUE(e[1].is_dir());
  EXPECT_EQ(e[4].kind, EntryKind::Motion);
  EXPECT_EQ(e[4].size, 2u);
  EXPECT_EQ(e[6].kind, EntryKind::Session);
  EXPECT_FALSE(e[6].is_dir());
  EXPECT_EQ(e[7].kind, EntryKind::Motion);
  EXPECT_EQ(e[7].path, (dir / "walk.BVH").string());
  EXPECT_EQ(e[7].size, 5u);
}

TEST(FileBrowser, NamesDifferingOnlyInCaseHaveAStableOrder) {
  const fs::path dir = testing::temp_dir("file-browser");
  write_text_file(dir / "b.bvh", "");
  write_text_file(dir / "B.bvh", "");
  write_text_file(dir / "a.bvh", "");
  const auto r = list_folder(dir.string());
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(names(*r), (std::vector<std::string>{"..", "a.bvh", "B.bvh", "b.bvh"}));
}

TEST(FileBrowser, LinksCountAsWhatTheyPointToAndDanglingLinksAreLeftOut) {
  const fs::path dir = testing::temp_dir("file-browser");
  fs::create_directories(dir / "real");
  write_text_file(dir / "real" / "take.bvh", "x");
  fs::create_directory_symlink(dir / "real", dir / "linked");
  fs::create_symlink(dir / "real" / "take.bvh", dir / "alias.bvh");
  fs::create_symlink(dir / "missing.bvh", dir / "dangling.bvh");
  const auto r = list_folder(dir.string());
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(names(*r), (std::vector<std::string>{"..", "linked", "real", "alias.bvh"}));
  EXPECT_EQ((*r)[1].kind, EntryKind::Folder);
}

TEST(FileBrowser, TheRootHasNoParentEntry) {
  const auto r = list_folder("/");
  ASSERT_TRUE(r.ok()) << r.error().what();
  for (const BrowserEntry& e : *r) EXPECT_NE(e.kind, EntryKind::Parent) << e.name;
}

TEST(FileBrowser, FolderPathsAreNormalised) {
  const fs::path dir = testing::temp_dir("file-browser");
  fs::create_directories(dir / "sub");
  EXPECT_EQ(normal_folder((dir / "sub" / ".." / "sub" / "").string()), (dir / "sub").string());
  EXPECT_EQ(normal_folder("/"), "/");
  EXPECT_EQ(normal_folder(""), fs::current_path().string());
  const auto r = list_folder((dir / "sub" / "..").string());
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ((*r)[1].path, (dir / "sub").string());
}

TEST(FileBrowser, AFileOrAMissingFolderIsAnErrorNamingIt) {
  const fs::path dir = testing::temp_dir("file-browser");
  write_text_file(dir / "take.bvh", "x");
  const auto file = list_folder((dir / "take.bvh").string());
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().what(), (dir / "take.bvh").string() + ": not a folder");
  const auto missing = list_folder((dir / "nope").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().what(), (dir / "nope").string() + ": no such folder");
}

TEST(FileBrowser, APermissionDeniedFolderIsAnErrorNamingIt) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every folder";
  const fs::path dir = testing::temp_dir("file-browser");
  const fs::path locked = dir / "locked";
  fs::create_directories(locked);
  ASSERT_EQ(::chmod(locked.c_str(), 0), 0);
  const auto r = list_folder(locked.string());
  ::chmod(locked.c_str(), 0755);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, locked.string());
  EXPECT_NE(r.error().message.find("cannot open folder"), std::string::npos) << r.error().what();
}

TEST(FileBrowser, RecognisesMotionAndSessionExtensionsInAnyCase) {
  EXPECT_TRUE(is_motion_file("/a/b.bvh"));
  EXPECT_TRUE(is_motion_file("B.GLTF"));
  EXPECT_TRUE(is_motion_file("c.Glb"));
  EXPECT_FALSE(is_motion_file("d.json"));
  EXPECT_FALSE(is_motion_file("bvh"));
  EXPECT_TRUE(is_session_file("s.JSON"));
  EXPECT_FALSE(is_session_file("s.json.bak"));
}

}  // namespace
}  // namespace kosei

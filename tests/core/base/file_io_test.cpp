// File access: whole-file reads with path-naming errors, atomic writes that never damage the
// previous file.
#include "core/base/file_io.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Entries of `dir`, to check that no temporary file is left behind.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FileIo, WriteThenReadRoundTripsBytesExactly) {
  const fs::path dir = testing::temp_dir("file-io");
  const std::string path = (dir / "a.bvh").string();
  const std::string content("line 1\r\nline 2\n\0binary\xff", 24);
  ASSERT_TRUE(write_file_atomic(path, content).ok());
  const auto r = read_text_file(path);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(*r, content);
  EXPECT_EQ(listing(dir), std::vector<std::string>{"a.bvh"});
  ASSERT_TRUE(write_file_atomic(path, "").ok());
  EXPECT_EQ(*read_text_file(path), "");
}

TEST(FileIo, OverwriteReplacesContentKeepsPermissionsAndLeavesNoTemporaryFile) {
  const fs::path dir = testing::temp_dir("file-io");
  const std::string path = (dir / "out.bvh").string();
  ASSERT_TRUE(write_file_atomic(path, std::string(100000, 'a')).ok());
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  ASSERT_TRUE(write_file_atomic(path, "short").ok());
  EXPECT_EQ(slurp(path), "short");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(listing(dir), std::vector<std::string>{"out.bvh"});
}

TEST(FileIo, WriteIntoAMissingDirectoryFailsAndNamesThePath) {
  const fs::path dir = testing::temp_dir("file-io");
  const std::string existing = (dir / "keep.bvh").string();
  ASSERT_TRUE(write_file_atomic(existing, "precious").ok());
  const std::string path = (dir / "no-such-dir" / "keep.bvh").string();
  const Status s = write_file_atomic(path, "new");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().what(), path + ": cannot write file: No such file or directory");
  EXPECT_EQ(slurp(existing), "precious");
  EXPECT_EQ(listing(dir), std::vector<std::string>{"keep.bvh"});
}

// A write that fails halfway (here: the file-size limit is hit after 4 KB) must leave the existing
// file exactly as it was and remove the partial temporary file.
TEST(FileIo, FailedWriteLeavesTheExistingFileUntouched) {
  const fs::path dir = testing::temp_dir("file-io");
  const std::string path = (dir / "keep.bvh").string();
  ASSERT_TRUE(write_file_atomic(path, "precious").ok());

  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const Status s = write_file_atomic(path, std::string(1 << 20, 'x'));
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);

  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().what(), path + ": cannot write file: File too large");
  EXPECT_EQ(slurp(path), "precious");
  EXPECT_EQ(listing(dir), std::vector<std::string>{"keep.bvh"});
}

TEST(FileIo, WritingOverADirectoryFailsAndKeepsIt) {
  const fs::path dir = testing::temp_dir("file-io");
  fs::create_directory(dir / "sub");
  const std::string path = (dir / "sub").string();
  const Status s = write_file_atomic(path, "x");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().what().rfind(path + ": cannot write file: ", 0), 0u) << s.error().what();
  EXPECT_TRUE(fs::is_directory(dir / "sub"));
  EXPECT_EQ(listing(dir), std::vector<std::string>{"sub"});
}

TEST(FileIo, ReadErrorsNameThePath) {
  const fs::path dir = testing::temp_dir("file-io");
  const std::string missing = (dir / "missing.bvh").string();
  const auto r = read_text_file(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, missing);
  EXPECT_EQ(r.error().line, 0);
  EXPECT_EQ(r.error().what(), missing + ": cannot open file: No such file or directory");
  EXPECT_EQ(read_text_file(dir.string()).error().what(), dir.string() + ": is a directory");
  const std::string big = (dir / "big.bvh").string();
  ASSERT_TRUE(write_file_atomic(big, "12345").ok());
  EXPECT_EQ(read_text_file(big, 4).error().what(), big + ": file is larger than 4 bytes");
  EXPECT_EQ(*read_text_file(big, 5), "12345");
}

TEST(FileIo, SameFileComparesIdentityNotSpelling) {
  const fs::path dir = testing::temp_dir("file-io");
  const std::string a = (dir / "a.bvh").string();
  const std::string b = (dir / "b.bvh").string();
  ASSERT_TRUE(write_file_atomic(a, "x").ok());
  ASSERT_TRUE(write_file_atomic(b, "x").ok());
  EXPECT_TRUE(same_file(a, a));
  EXPECT_TRUE(same_file(a, (dir / "." / "a.bvh").string()));
  fs::create_hard_link(a, dir / "link.bvh");
  EXPECT_TRUE(same_file(a, (dir / "link.bvh").string()));
  EXPECT_FALSE(same_file(a, b));
  EXPECT_FALSE(same_file(a, (dir / "missing.bvh").string()));
  EXPECT_FALSE(same_file((dir / "missing.bvh").string(), (dir / "missing.bvh").string()));
}

}  // namespace
}  // namespace kosei

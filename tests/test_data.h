// Access to the real motion capture in ../shared/data for tests. The product never reads it.
// A missing file is a skip on a developer machine and a failure in CI (CI=true).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace kosei::testing {

// Absolute path of `relative` inside the shared data folder.
std::string shared_data(const std::string& relative);
// Every *.bvh file below the shared data folder, sorted by path.
std::vector<std::string> shared_bvh_files();
// True when CI=true in the environment.
bool in_ci();
// A fresh empty temporary directory for one test (removed by the OS eventually, not by us).
std::filesystem::path temp_dir(const std::string& tag);

}  // namespace kosei::testing

// Skips (developer machine) or fails (CI) the current test when `path` does not exist.
#define KOSEI_REQUIRE_FILE(path)                                                 \
  do {                                                                           \
    if (!std::filesystem::exists(path)) {                                        \
      if (::kosei::testing::in_ci()) FAIL() << "missing test data file " << (path); \
      GTEST_SKIP() << "missing test data file " << (path);                       \
    }                                                                            \
  } while (0)

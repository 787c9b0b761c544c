// The help window's list (app/ui/help.h): complete and grouped.
#include "app/ui/help.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace kosei {
namespace {

bool listed(const std::string& keys) {
  for (const HelpEntry& e : help_entries())
    if (std::string(e.keys).find(keys) != std::string::npos) return true;
  return false;
}

TEST(HelpEntries, ListEveryShortcutAndMouseAction) {
  for (const char* keys : {"Space", "Left / Right", "Home", "Tab", "G", "B", "F1", "?", "Ctrl+Z",
                           "Ctrl+Shift+Z", "Ctrl+Y", "Ctrl+O", "Ctrl + click", "left drag",
                           "middle drag", "mouse wheel", "right-click"})
    EXPECT_TRUE(listed(keys)) << keys;
}

TEST(HelpEntries, SectionsAreContiguousAndEntriesComplete) {
  std::set<std::string> finished;
  std::string current;
  for (const HelpEntry& e : help_entries()) {
    EXPECT_FALSE(std::string(e.keys).empty());
    EXPECT_FALSE(std::string(e.action).empty());
    if (current != e.section) {
      EXPECT_EQ(finished.count(e.section), 0u) << e.section << " appears twice";
      if (!current.empty()) finished.insert(current);
      current = e.section;
    }
  }
  EXPECT_GE(finished.size() + 1, 5u);
}

}  // namespace
}  // namespace kosei

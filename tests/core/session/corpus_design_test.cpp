// Corpus designs (core/session/corpus_design.h): the pairs they choose and the ids they give.
#include "core/session/corpus_design.h"

#include <gtest/gtest.h>

#include <set>

namespace kosei {
namespace {

std::vector<std::string> wave_takes() {
  std::vector<std::string> files;
  for (int take = 20; take <= 30; ++take)
    files.push_back("/d/wave/dataset-2_wave-both-hands_normal_0" + std::to_string(take) + ".bvh");
  return files;
}

const std::vector<std::string> kWalks = {"/d/dataset-2_walk_feminine_001.bvh",
                                         "/d/dataset-2_walk_masculine_001.bvh",
                                         "/d/dataset-2_walk_normal_001.bvh"};

// Every task's id is valid and unique, every task has two different inputs.
void expect_sound(const std::vector<BatchTask>& tasks) {
  std::set<std::string> ids;
  for (size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_EQ(tasks[i].index, static_cast<int>(i));
    EXPECT_TRUE(valid_task_id(tasks[i].id)) << tasks[i].id;
    EXPECT_TRUE(ids.insert(tasks[i].id).second) << tasks[i].id;
    ASSERT_EQ(tasks[i].inputs.size(), 2u);
    EXPECT_NE(tasks[i].inputs[0], tasks[i].inputs[1]);
    EXPECT_EQ(tasks[i].command, "analyse");
  }
}

TEST(CorpusDesign, AllPairsOfElevenTakesAreFiftyFive) {
  const auto tasks = all_pairs(wave_takes());
  EXPECT_EQ(tasks.size(), 55u);
  expect_sound(tasks);
  EXPECT_EQ(tasks[0].id,
            "dataset-2_wave-both-hands_normal_020--dataset-2_wave-both-hands_normal_021");
  EXPECT_EQ(tasks[0].inputs, (std::vector<std::string>{wave_takes()[0], wave_takes()[1]}));
  EXPECT_EQ(tasks[10].inputs, (std::vector<std::string>{wave_takes()[1], wave_takes()[2]}));
  EXPECT_TRUE(all_pairs({"/d/only.bvh"}).empty());
}

TEST(CorpusDesign, GroupsPairOnlyFilesWithTheSameKey) {
  std::vector<std::string> files = kWalks;
  for (const std::string& w : wave_takes()) files.push_back(w);
  files.push_back("/d/notes.bvh");  // matches no group
  auto tasks = pairs_within_groups(files, "dataset-2_([a-z-]+)_");
  ASSERT_TRUE(tasks.ok()) << tasks.error().what();
  EXPECT_EQ(tasks->size(), 3u + 55u);
  expect_sound(*tasks);
  EXPECT_EQ((*tasks)[0].id.rfind("walk__", 0), 0u) << (*tasks)[0].id;
  EXPECT_EQ((*tasks)[3].id.rfind("wave-both-hands__", 0), 0u) << (*tasks)[3].id;
  for (const BatchTask& t : *tasks)
    EXPECT_EQ(t.inputs[0].find("walk") != std::string::npos,
              t.inputs[1].find("walk") != std::string::npos);
  // Without a capture group the whole match is the key: one group per style of walk here.
  auto by_style = pairs_within_groups(files, "walk_[a-z]+");
  ASSERT_TRUE(by_style.ok());
  EXPECT_TRUE(by_style->empty());
}

TEST(CorpusDesign, BadPatternIsAnError) {
  auto tasks = pairs_within_groups(kWalks, "walk_(");
  ASSERT_FALSE(tasks.ok());
  EXPECT_NE(tasks.error().what().find("'walk_(' is not a regular expression"), std::string::npos)
      << tasks.error().what();
}

TEST(CorpusDesign, AgainstAReferenceIsOneTaskPerOtherFile) {
  const auto files = wave_takes();
  const auto tasks = against_reference(files[3], files);
  EXPECT_EQ(tasks.size(), 10u);
  expect_sound(tasks);
  for (const BatchTask& t : tasks) EXPECT_EQ(t.inputs[0], files[3]);
  EXPECT_EQ(against_reference("/elsewhere/ref.bvh", files).size(), 11u);
}

TEST(CorpusDesign, RepeatedNamesGetNumberedIds) {
  const auto tasks = all_pairs({"/a/x.bvh", "/b/y.bvh", "/c/x.bvh", "/d/y.bvh"});
  ASSERT_EQ(tasks.size(), 6u);
  expect_sound(tasks);
  EXPECT_EQ(tasks[0].id, "x--y");
  EXPECT_EQ(tasks[2].id, "x--y-2");
  const auto odd = all_pairs({"/a/.walk one.bvh", "/a/two.bvh"});
  ASSERT_EQ(odd.size(), 1u);
  EXPECT_EQ(odd[0].id, "_walk_one--two");
}

}  // namespace
}  // namespace kosei

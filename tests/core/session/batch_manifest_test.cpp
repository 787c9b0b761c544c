// Batch manifests (core/session/batch_manifest.h): reading JSON lines into tasks, their hashes,
// and errors with the manifest's line.
#include "core/session/batch_manifest.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace kosei {
namespace {

TEST(BatchManifest, AcceptsTheAmericanSpellingOfAnalyse) {
  auto tasks = parse_manifest("{\"id\": \"x\", \"command\": \"analyze\", \"inputs\": [\"a.bvh\", "
                              "\"b.bvh\"]}",
                              "m.jsonl");
  ASSERT_TRUE(tasks.ok()) << tasks.error().what();
  EXPECT_EQ((*tasks)[0].command, "analyse");
}

TEST(BatchManifest, ReadsTasksSkippingBlankLines) {
  const std::string text =
      "{\"id\": \"a--b\", \"inputs\": [\"a.bvh\", \"/data/b.bvh\"]}\n"
      "\n"
      "  \r\n"
      "{\"id\": \"mix\", \"command\": \"blend\", \"inputs\": [\"x.bvh\", \"y.bvh\"],"
      " \"args\": [\"--mirror\", \"1\", \"--stop-time\", \"0.25\"], \"output\": \"mix.glb\"}";
  auto tasks = parse_manifest(text, "runs/m.jsonl");
  ASSERT_TRUE(tasks.ok()) << tasks.error().what();
  ASSERT_EQ(tasks->size(), 2u);
  const BatchTask& a = (*tasks)[0];
  EXPECT_EQ(a.index, 0);
  EXPECT_EQ(a.line, 1);
  EXPECT_EQ(a.id, "a--b");
  EXPECT_EQ(a.command, "analyse");
  // Relative inputs are relative to the manifest's folder, absolute ones as written.
  EXPECT_EQ(a.inputs, (std::vector<std::string>{"runs/a.bvh", "/data/b.bvh"}));
  EXPECT_TRUE(a.args.empty());
  EXPECT_EQ(a.hash.size(), 16u);
  const BatchTask& b = (*tasks)[1];
  EXPECT_EQ(b.index, 1);
  EXPECT_EQ(b.line, 4);
  EXPECT_EQ(b.command, "blend");
  EXPECT_EQ(b.args, (std::vector<std::string>{"--mirror", "1", "--stop-time", "0.25"}));
  EXPECT_EQ(b.output, "mix.glb");
}

TEST(BatchManifest, HashFollowsTheContentNotItsSpellingOrLine) {
  auto one = parse_manifest("{\"id\": \"t\", \"inputs\": [\"a.bvh\", \"b.bvh\"]}\n", "m.jsonl");
  auto reordered =
      parse_manifest("\n{ \"inputs\":[\"a.bvh\",\"b.bvh\"],  \"id\":\"t\" }\n", "m.jsonl");
  auto changed = parse_manifest(
      "{\"id\": \"t\", \"inputs\": [\"a.bvh\", \"b.bvh\"], \"args\": [\"--segments\", \"6\"]}\n",
      "m.jsonl");
  ASSERT_TRUE(one.ok() && reordered.ok() && changed.ok());
  EXPECT_EQ((*one)[0].hash, (*reordered)[0].hash);
  EXPECT_NE((*one)[0].hash, (*changed)[0].hash);
}

TEST(BatchManifest, ManifestLineReadsBack) {
  BatchTask t;
  t.id = "w020--w021";
  t.command = "blend";
  t.inputs = {"/d/w 020.bvh", "/d/w,021.bvh"};
  t.args = {"--style", "0.75"};
  t.output = "blend.glb";
  const std::string line = manifest_line(t);
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  auto back = parse_manifest(line, "m.jsonl");
  ASSERT_TRUE(back.ok()) << back.error().what();
  ASSERT_EQ(back->size(), 1u);
  EXPECT_EQ((*back)[0].id, t.id);
  EXPECT_EQ((*back)[0].command, t.command);
  EXPECT_EQ((*back)[0].inputs, t.inputs);
  EXPECT_EQ((*back)[0].args, t.args);
  EXPECT_EQ((*back)[0].output, t.output);
}

TEST(BatchManifest, BadLinesAreRefusedWithTheirLine) {
  const std::string good = "{\"id\": \"ok\", \"inputs\": [\"a.bvh\", \"b.bvh\"]}\n";
  const std::pair<std::string, std::string> cases[] = {
      {"{\"id\": \"x\", \"inputs\": [\"a.bvh\"", "m.jsonl:2: not one JSON object"},
      {"[1, 2]", "m.jsonl:2: a task must be a JSON object"},
      {"{\"id\": \"x\", \"inputs\": [], \"ratios\": 1}", "m.jsonl:2: unknown key \"ratios\""},
      {"{\"inputs\": [\"a.bvh\"]}", "m.jsonl:2: a task needs an \"id\""},
      {"{\"id\": \"x\"}", "m.jsonl:2: a task needs \"inputs\""},
      {"{\"id\": \"x\", \"inputs\": \"a.bvh\"}", "m.jsonl:2: \"inputs\" must be an array"},
      {"{\"id\": \"x\", \"inputs\": [], \"args\": [\"--band\", 3]}",
       "m.jsonl:2: \"args\" must be an array"},
      {"{\"id\": \"../up\", \"inputs\": []}", "m.jsonl:2: bad id \"../up\""},
      {"{\"id\": \".hidden\", \"inputs\": []}", "m.jsonl:2: bad id"},
      {"{\"id\": \"ok\", \"inputs\": []}", "m.jsonl:2: id \"ok\" is used by an earlier task"},
      {"{\"id\": \"x\", \"command\": \"render\", \"inputs\": []}",
       "m.jsonl:2: \"command\" must be \"analyse\" or \"blend\""},
      {"{\"id\": \"x\", \"inputs\": [], \"output\": \"a.bvh\"}",
       "m.jsonl:2: \"output\" is for blend tasks"},
      {"{\"id\": \"x\", \"command\": \"blend\", \"inputs\": [], \"output\": \"../a.bvh\"}",
       "m.jsonl:2: bad output"},
      {"{\"id\": \"x\", \"command\": \"blend\", \"inputs\": [], \"output\": \"a.fbx\"}",
       "m.jsonl:2: bad output"},
  };
  for (const auto& [line, message] : cases) {
    auto r = parse_manifest(good + line + "\n", "m.jsonl");
    ASSERT_FALSE(r.ok()) << line;
    EXPECT_EQ(r.error().what().rfind(message, 0), 0u) << r.error().what();
  }
}

TEST(BatchManifest, TaskIdsAreSafeFolderNames) {
  EXPECT_TRUE(valid_task_id("dataset-2_walk_normal_001--dataset-2_walk_feminine_001"));
  EXPECT_TRUE(valid_task_id("a.b"));
  EXPECT_FALSE(valid_task_id(""));
  EXPECT_FALSE(valid_task_id("."));
  EXPECT_FALSE(valid_task_id(".."));
  EXPECT_FALSE(valid_task_id("a/b"));
  EXPECT_FALSE(valid_task_id("a b"));
  EXPECT_FALSE(valid_task_id(std::string(201, 'a')));
  EXPECT_TRUE(valid_output_name("blend.glb"));
  EXPECT_TRUE(valid_output_name("mix.gltf"));
  EXPECT_FALSE(valid_output_name("mix.json"));
  EXPECT_FALSE(valid_output_name("sub/mix.bvh"));
  EXPECT_FALSE(valid_output_name(".bvh"));
}

TEST(BatchManifest, MissingFileIsAnError) {
  auto r = load_manifest("/nonexistent/m.jsonl");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().what().find("/nonexistent/m.jsonl: cannot open file"), std::string::npos);
}

}  // namespace
}  // namespace kosei

// End-to-end tests of `kosei-cli manifest`, `batch` and `batch-summary` on the shared captures:
// results equal to `analyse` and `blend`, re-runs that skip finished work and redo the rest,
// failures recorded without stopping the batch, shards, and the summary table.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/base/csv.h"
#include "core/session/batch_manifest.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::quoted;

CliRun cli(const std::string& args) {
  return testing::run_cli(args);
}

const std::string kWalks = testing::shared_data("bandai-styles");
const std::string kWaves = testing::shared_data("bandai-styles/wave-both-hands");
const std::string kWalkNormal = kWalks + "/dataset-2_walk_normal_001.bvh";
const std::string kWalkFeminine = kWalks + "/dataset-2_walk_feminine_001.bvh";
const std::string kWalkMasculine = kWalks + "/dataset-2_walk_masculine_001.bvh";

std::string wave(int take) {
  return kWaves + "/dataset-2_wave-both-hands_normal_0" + std::to_string(take) + ".bvh";
}

// Skips (or fails in CI) unless the walks and the first four wave takes are there.
#define REQUIRE_CAPTURES()                                                                     \
  do {                                                                                         \
    for (const std::string& f :                                                                \
         {kWalkNormal, kWalkFeminine, kWalkMasculine, wave(20), wave(21), wave(22), wave(23)}) \
      KOSEI_REQUIRE_FILE(f);                                                                   \
  } while (0)

std::string task_line(const std::string& id, const std::vector<std::string>& inputs,
                      const std::vector<std::string>& args = {}) {
  BatchTask t;
  t.id = id;
  t.inputs = inputs;
  t.args = args;
  return manifest_line(t);
}

// The three walks, all pairs, and two pairs of wave takes (one with an option).
std::string corpus_manifest() {
  return task_line("normal--feminine", {kWalkNormal, kWalkFeminine}) +
         task_line("normal--masculine", {kWalkNormal, kWalkMasculine}) +
         task_line("feminine--masculine", {kWalkFeminine, kWalkMasculine}) +
         task_line("wave020--wave021", {wave(20), wave(21)}) +
         task_line("wave022--wave023", {wave(22), wave(23)}, {"--effector", "all"});
}

const std::vector<std::string> kCorpusIds = {"normal--feminine", "normal--masculine",
                                             "feminine--masculine", "wave020--wave021",
                                             "wave022--wave023"};

nlohmann::json json_file(const fs::path& p) {
  return nlohmann::json::parse(testing::file_bytes(p));
}

// The batch's printed totals.
nlohmann::json totals(const CliRun& r) {
  return nlohmann::json::parse(r.out);
}

CliRun batch(const fs::path& manifest, const fs::path& out, const std::string& extra = "") {
  return cli("batch " + quoted(manifest) + " -o " + quoted(out) + extra);
}

TEST(CliBatch, ResultsEqualAnalyseOnTheSamePair) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("batch-equal");
  testing::write_text_file(dir / "m.jsonl", corpus_manifest());
  const CliRun r = batch(dir / "m.jsonl", dir / "out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(totals(r)["done"], 5);
  EXPECT_EQ(totals(r)["failed"], 0);
  const auto tasks = load_manifest((dir / "m.jsonl").string());
  ASSERT_TRUE(tasks.ok());
  for (const BatchTask& t : *tasks) {
    std::string args = "analyse";
    for (const std::string& a : t.inputs) args += " " + quoted(a);
    for (const std::string& a : t.args) args += " " + quoted(a);
    const CliRun analyse = cli(args);
    ASSERT_EQ(analyse.exit_code, 0) << analyse.err;
    EXPECT_EQ(testing::file_bytes(dir / "out" / t.id / "analysis.json"), analyse.out) << t.id;
    const auto record = json_file(dir / "out" / t.id / "task.json");
    EXPECT_EQ(record["status"], "ok");
    EXPECT_EQ(record["hash"], t.hash);
    const auto analysis = nlohmann::json::parse(analyse.out);
    const auto& figures = record["figures"];
    EXPECT_EQ(figures["segment_count"], analysis["segment_count"]);
    EXPECT_EQ(figures["dtw_costs"][0], analysis["alignments"][1]["cost"]);
    ASSERT_EQ(figures["performers"].size(), 2u);
    const auto& p = figures["performers"][1];
    EXPECT_EQ(p["segment_durations_s"].size(), analysis["segment_count"].get<size_t>());
    EXPECT_EQ(p["style_rms_deg"].size(), analysis["segment_count"].get<size_t>());
    double total = 0;
    for (const auto& d : p["segment_durations_s"]) total += d.get<double>();
    const auto frames = analysis["performers"][1]["frames"].get<double>();
    EXPECT_NEAR(total, (frames - 1) / analysis["fps"].get<double>(), 1e-9);
    // Real captures are never their basic motion: style wherever a segment has frames.
    for (size_t seg = 0; seg < p["style_rms_deg"].size(); ++seg) {
      const double style = p["style_rms_deg"][seg].get<double>();
      if (p["segment_durations_s"][seg].get<double>() > 0.0)
        EXPECT_GT(style, 0.0) << t.id << " segment " << seg;
      else
        EXPECT_EQ(style, 0.0) << t.id << " segment " << seg;
      EXPECT_LT(style, 90.0);
    }
  }
}

TEST(CliBatch, ReRunSkipsFinishedTasksAndRedoesTheRest) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("batch-rerun");
  const fs::path out = dir / "out";
  testing::write_text_file(dir / "m.jsonl", corpus_manifest());
  ASSERT_EQ(batch(dir / "m.jsonl", out).exit_code, 0);
  std::map<std::string, fs::file_time_type> written;
  for (const std::string& id : kCorpusIds)
    written[id] = fs::last_write_time(out / id / "task.json");

  CliRun r = batch(dir / "m.jsonl", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(totals(r)["skipped"], 5);
  EXPECT_EQ(totals(r)["done"], 0);
  for (const std::string& id : kCorpusIds)
    EXPECT_EQ(fs::last_write_time(out / id / "task.json"), written[id]) << id;

  // A deleted result, a truncated one, a task interrupted before its record and a changed
  // manifest line are redone; the others are skipped.
  const std::string full = testing::file_bytes(out / "normal--masculine" / "analysis.json");
  fs::remove(out / "normal--feminine" / "analysis.json");
  testing::write_text_file(out / "normal--masculine" / "analysis.json", full.substr(0, 100));
  fs::remove(out / "feminine--masculine" / "task.json");
  const std::string text = task_line("normal--feminine", {kWalkNormal, kWalkFeminine}) +
                           task_line("normal--masculine", {kWalkNormal, kWalkMasculine}) +
                           task_line("feminine--masculine", {kWalkFeminine, kWalkMasculine}) +
                           task_line("wave020--wave021", {wave(20), wave(21)}) +
                           task_line("wave022--wave023", {wave(22), wave(23)}, {"--segments", "6"});
  testing::write_text_file(dir / "m.jsonl", text);
  r = batch(dir / "m.jsonl", out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(totals(r)["done"], 4);
  EXPECT_EQ(totals(r)["skipped"], 1);
  EXPECT_EQ(fs::last_write_time(out / "wave020--wave021" / "task.json"),
            written["wave020--wave021"]);
  EXPECT_EQ(testing::file_bytes(out / "normal--masculine" / "analysis.json"), full);
  EXPECT_TRUE(fs::exists(out / "normal--feminine" / "analysis.json"));
  EXPECT_EQ(json_file(out / "wave022--wave023" / "analysis.json")["segment_count"], 6);
  EXPECT_NE(r.err.find("wave020--wave021: finished earlier, skipped"), std::string::npos) << r.err;
}

// A manifest whose second task names a missing file (with a comma and quotes in its name, for
// the summary's quoting) and whose fourth has an unknown option.
std::string failing_manifest(const fs::path& dir) {
  const std::string missing = (dir / "missing, \"odd\".bvh").string();
  return task_line("normal--feminine", {kWalkNormal, kWalkFeminine}) +
         task_line("missing", {kWalkNormal, missing}) +
         task_line("wave020--wave021", {wave(20), wave(21)}) +
         task_line("bad-option", {wave(20), wave(21)}, {"--frobnicate"}) +
         task_line("bad-value", {wave(20), wave(21)}, {"--mirror", "2"});
}

TEST(CliBatch, AFailedTaskIsRecordedAndTheOthersRun) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("batch-fail");
  const fs::path out = dir / "out";
  testing::write_text_file(dir / "m.jsonl", failing_manifest(dir));
  CliRun r = batch(dir / "m.jsonl", out);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(totals(r)["done"], 2);
  EXPECT_EQ(totals(r)["failed"], 3);
  EXPECT_EQ(totals(r)["failed_ids"], nlohmann::json({"missing", "bad-option", "bad-value"}));
  const auto missing = json_file(out / "missing" / "task.json");
  EXPECT_EQ(missing["status"], "failed");
  EXPECT_EQ(missing["line"], 2);
  EXPECT_NE(missing["error"].get<std::string>().find("missing, \"odd\".bvh: cannot open file"),
            std::string::npos)
      << missing["error"];
  EXPECT_FALSE(fs::exists(out / "missing" / "analysis.json"));
  const std::string manifest = (dir / "m.jsonl").string();
  EXPECT_EQ(json_file(out / "bad-option" / "task.json")["error"],
            manifest + ":4: unknown option '--frobnicate'");
  EXPECT_EQ(json_file(out / "bad-value" / "task.json")["error"],
            manifest + ":5: --mirror needs a performer index from 0 to 1, got '2'");
  EXPECT_TRUE(fs::exists(out / "wave020--wave021" / "analysis.json"));
  // Failed tasks are tried again, finished ones are not.
  r = batch(dir / "m.jsonl", out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(totals(r)["skipped"], 2);
  EXPECT_EQ(totals(r)["failed"], 3);
}

TEST(CliBatch, ShardsTogetherEqualAFullRun) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("batch-shards");
  testing::write_text_file(dir / "m.jsonl", corpus_manifest());
  ASSERT_EQ(batch(dir / "m.jsonl", dir / "full").exit_code, 0);
  CliRun r = batch(dir / "m.jsonl", dir / "sharded", " --shard 0/2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(totals(r)["selected"], 3);  // tasks 0, 2 and 4
  EXPECT_TRUE(fs::exists(dir / "sharded" / "feminine--masculine" / "task.json"));
  EXPECT_FALSE(fs::exists(dir / "sharded" / "normal--masculine"));
  r = batch(dir / "m.jsonl", dir / "sharded", " --shard 1/2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(totals(r)["selected"], 2);
  EXPECT_EQ(totals(r)["done"], 2);
  for (const std::string& id : kCorpusIds)
    EXPECT_EQ(testing::file_bytes(dir / "sharded" / id / "analysis.json"),
              testing::file_bytes(dir / "full" / id / "analysis.json"))
        << id;
  const CliRun full = cli("batch-summary " + quoted(dir / "full"));
  const CliRun sharded = cli("batch-summary " + quoted(dir / "sharded"));
  ASSERT_EQ(full.exit_code, 0) << full.err;
  // The same table but for the elapsed times (the last column).
  auto without_times = [](const std::string& csv) {
    auto rows = parse_csv(csv, "summary.csv");
    EXPECT_TRUE(rows.ok());
    for (CsvRow& row : *rows) row.pop_back();
    return *rows;
  };
  EXPECT_EQ(without_times(full.out), without_times(sharded.out));
}

TEST(CliBatch, TaskRunsExactlyOneAndRefusesAnIndexBeyondTheEnd) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("batch-task");
  testing::write_text_file(dir / "m.jsonl", corpus_manifest());
  CliRun r = batch(dir / "m.jsonl", dir / "out", " --task 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(totals(r)["selected"], 1);
  EXPECT_EQ(totals(r)["done"], 1);
  EXPECT_TRUE(fs::exists(dir / "out" / "wave020--wave021" / "analysis.json"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()), 1);
  r = batch(dir / "m.jsonl", dir / "out", " --task 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--task 5 is beyond the end: " + (dir / "m.jsonl").string() +
                       " has 5 tasks (indices 0 to 4)"),
            std::string::npos)
      << r.err;
  for (const char* bad : {" --task -1", " --task x", " --shard 2/2", " --shard 1", " --shard 0/0",
                          " --task 0 --shard 0/2"})
    EXPECT_EQ(batch(dir / "m.jsonl", dir / "out", bad).exit_code, 2) << bad;
}

TEST(CliBatch, BadManifestNamesItsLineAndRunsNothing) {
  const fs::path dir = testing::temp_dir("batch-bad-manifest");
  testing::write_text_file(dir / "m.jsonl",
                           task_line("a", {"a.bvh", "b.bvh"}) + "{\"id\": \"b\", \"inputs\": [}\n");
  const CliRun r = batch(dir / "m.jsonl", dir / "out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((dir / "m.jsonl").string() + ":2: not one JSON object"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "a"));
}

TEST(CliBatch, BlendTaskEqualsBlend) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("batch-blend");
  BatchTask t;
  t.id = "mix";
  t.command = "blend";
  t.inputs = {kWalkNormal, kWalkFeminine};
  t.args = {"--stop-time", "0.25", "--style", "0.75"};
  testing::write_text_file(dir / "m.jsonl", manifest_line(t));
  const CliRun r = batch(dir / "m.jsonl", dir / "out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path alone = dir / "alone.bvh";
  const CliRun b = cli("blend " + quoted(kWalkNormal) + " " + quoted(kWalkFeminine) +
                       " --stop-time 0.25 --style 0.75 -o " + quoted(alone));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(testing::file_bytes(dir / "out" / "mix" / "blend.bvh"), testing::file_bytes(alone));
  auto summary = json_file(dir / "out" / "mix" / "blend.json");
  auto expected = nlohmann::json::parse(b.out);
  EXPECT_EQ(summary["output"], (dir / "out" / "mix" / "blend.bvh").string());
  for (auto* j : {&summary, &expected}) {
    j->erase("output");
    j->erase("synthesis_ms");
    (*j)["contacts"].erase("cleanup_ms");
  }
  EXPECT_EQ(summary, expected);
  const auto record = json_file(dir / "out" / "mix" / "task.json");
  EXPECT_EQ(record["figures"]["contacts"]["sliding_cm_per_s"],
            expected["contacts"]["cleaned_blend"]["sliding_cm_per_s"]);
  // The batch chooses the outputs.
  t.args = {"-o", "elsewhere.bvh"};
  testing::write_text_file(dir / "m2.jsonl", manifest_line(t));
  const CliRun refused = batch(dir / "m2.jsonl", dir / "out2");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_EQ(json_file(dir / "out2" / "mix" / "task.json")["error"],
            (dir / "m2.jsonl").string() +
                ":1: \"args\" may not hold -o: the batch chooses the task's outputs");
}

TEST(CliBatch, SummaryHasOneRowPerTaskAndReadsBack) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("batch-summary");
  testing::write_text_file(dir / "m.jsonl", failing_manifest(dir));
  ASSERT_EQ(batch(dir / "m.jsonl", dir / "out").exit_code, 1);
  const CliRun r = cli("batch-summary " + quoted(dir / "out") + " -o " + quoted(dir / "t.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = testing::file_bytes(dir / "t.csv");
  // The missing file's name, with its comma and doubled quotes, inside one quoted field.
  EXPECT_NE(text.find("missing, \"\"odd\"\".bvh"), std::string::npos) << text;
  auto rows = parse_csv(text, "t.csv");
  ASSERT_TRUE(rows.ok()) << rows.error().what();
  ASSERT_EQ(rows->size(), 1u + 5u);
  const CsvRow columns = {"index",
                          "id",
                          "line",
                          "command",
                          "status",
                          "error",
                          "inputs",
                          "segment_count",
                          "dtw_cost",
                          "segment_durations_s",
                          "style_rms_deg",
                          "blend_sliding_cm_per_s",
                          "blend_penetration_max_cm",
                          "blend_contacts",
                          "warnings",
                          "elapsed_s"};
  EXPECT_EQ((*rows)[0], columns);
  std::map<std::string, std::string> row;  // of the missing file's task
  std::vector<std::string> ids;
  for (size_t i = 1; i < rows->size(); ++i) {
    ASSERT_EQ((*rows)[i].size(), columns.size());
    EXPECT_EQ((*rows)[i][0], std::to_string(i - 1));
    ids.push_back((*rows)[i][1]);
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"normal--feminine", "missing", "wave020--wave021",
                                           "bad-option", "bad-value"}));
  for (size_t c = 0; c < columns.size(); ++c) row[columns[c]] = (*rows)[2][c];
  EXPECT_EQ(row["status"], "failed");
  EXPECT_EQ(row["line"], "2");
  EXPECT_NE(row["error"].find("missing, \"odd\".bvh: cannot open file"), std::string::npos);
  EXPECT_EQ(row["segment_count"], "");
  const CsvRow& ok = (*rows)[1];
  EXPECT_EQ(ok[4], "ok");
  EXPECT_EQ(ok[6], kWalkNormal + ";" + kWalkFeminine);
  const int segments = std::stoi(ok[7]);
  EXPECT_GE(segments, 2);
  EXPECT_GT(std::stod(ok[8]), 0.0);
  // Two performers, `segments` durations each.
  EXPECT_EQ(std::count(ok[9].begin(), ok[9].end(), '|'), 1);
  EXPECT_EQ(std::count(ok[9].begin(), ok[9].end(), ';'), 2 * (segments - 1));
  EXPECT_EQ(std::count(ok[10].begin(), ok[10].end(), ';'), 2 * (segments - 1));
  EXPECT_EQ(ok[11], "");  // no blend
  EXPECT_GT(std::stod(ok[15]), 0.0);
}

TEST(CliManifest, DesignsGiveTheExpectedPairCounts) {
  REQUIRE_CAPTURES();
  const fs::path dir = testing::temp_dir("manifest-designs");
  auto lines = [&](const std::string& args) {
    const CliRun r = cli("manifest -o " + quoted(dir / "m.jsonl") + " " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    auto tasks = load_manifest((dir / "m.jsonl").string());
    EXPECT_TRUE(tasks.ok());
    return tasks.ok() ? *tasks : std::vector<BatchTask>{};
  };
  const auto waves = lines("pairs " + quoted(kWaves));
  EXPECT_EQ(waves.size(), 55u);
  for (const BatchTask& t : waves) {
    EXPECT_EQ(t.command, "analyse");
    EXPECT_TRUE(fs::path(t.inputs[0]).is_absolute());
    EXPECT_TRUE(fs::exists(t.inputs[0]));
  }
  // The walks' folder holds the three walks (its subfolder is not listed).
  EXPECT_EQ(lines("pairs " + quoted(kWalks)).size(), 3u);
  const auto groups =
      lines("groups --pattern 'dataset-2_([a-z-]+)_' " + quoted(kWalks) + " " + quoted(kWaves));
  EXPECT_EQ(groups.size(), 3u + 55u);
  const auto against = lines("reference " + quoted(wave(23)) + " " + quoted(kWaves));
  ASSERT_EQ(against.size(), 10u);
  for (const BatchTask& t : against) EXPECT_TRUE(fs::equivalent(t.inputs[0], wave(23)));
  const auto blends = lines("pairs " + quoted(kWalkNormal) + " " + quoted(kWalkFeminine) +
                            " --command blend --output mix.glb -- --mirror 1 --style 0.5");
  ASSERT_EQ(blends.size(), 1u);
  EXPECT_EQ(blends[0].command, "blend");
  EXPECT_EQ(blends[0].output, "mix.glb");
  EXPECT_EQ(blends[0].args, (std::vector<std::string>{"--mirror", "1", "--style", "0.5"}));
}

TEST(CliManifest, RefusesBadDesignsAndOptions) {
  REQUIRE_CAPTURES();
  const std::string walks = quoted(kWalks);
  const std::pair<std::string, std::string> cases[] = {
      {"", "manifest needs a design"},
      {"triples " + walks, "unknown design 'triples'"},
      {"groups " + walks, "groups needs --pattern REGEX"},
      {"pairs --pattern x " + walks, "--pattern is for the groups design"},
      {"groups --pattern '(' " + walks, "'(' is not a regular expression"},
      {"reference " + walks, "reference needs a file REF"},
      {"pairs /nonexistent/folder", "/nonexistent/folder: no such file or folder"},
      {"pairs " + walks + " --command render", "--command must be analyse or blend"},
      {"pairs " + walks + " --output x.bvh", "--output needs --command blend"},
      {"pairs " + walks + " -- --frobnicate", "unknown option '--frobnicate'"},
      {"pairs " + walks + " -- -o x.json", "the task args may not hold -o"},
      {"pairs " + walks + " -- --style 0.5", "unknown option '--style'"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun r = cli("manifest " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace kosei

// kosei-cli batch: runs the tasks of a manifest (core/session/batch_manifest.h) one after another
// in this process, each into its folder under OUTDIR (batch_task.h); finished tasks are skipped,
// failed ones recorded without stopping the others. --task I runs one task (a Slurm array's
// SLURM_ARRAY_TASK_ID), --shard I/N every task whose index % N == I.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/batch_task.h"
#include "cli/commands.h"

namespace kosei::cli {

namespace {

const std::string kUsage =
    "usage: kosei-cli batch MANIFEST -o OUTDIR [--task I | --shard I/N]\n"
    "  MANIFEST               JSON lines, one task a line: {\"id\", \"command\" (analyse or\n"
    "                         blend), \"inputs\", \"args\" (the command's options), \"output\"}\n"
    "  -o OUTDIR              results in OUTDIR/<id>/ (analysis.json, or the blend and\n"
    "                         blend.json; task.json, the task's record, written last)\n"
    "  --task I               run only task I (counting from 0): for a Slurm job array,\n"
    "                         --array=0-<tasks - 1> and --task $SLURM_ARRAY_TASK_ID\n"
    "  --shard I/N            run the tasks whose index % N == I\n"
    "Finished tasks (same manifest line, results intact) are skipped; a failed task is\n"
    "recorded and the others run. Prints a JSON count of the tasks done, skipped and failed;\n"
    "exit code 1 when any failed.\n";

// Which tasks to run: every task, one, or one shard.
struct Selection {
  int task = -1;   // --task; -1: none
  int shard = 0;   // --shard I/N: I
  int shards = 1;  // N
};

std::optional<Selection> read_selection(const Args& args, std::string& error) {
  Selection s;
  if (args.has("--task") && args.has("--shard")) {
    error = "give --task or --shard, not both";
    return std::nullopt;
  }
  if (auto t = args.value("--task")) {
    auto i = parse_int(*t);
    if (!i || *i < 0) {
      error = "--task needs a task index >= 0, got '" + *t + "'";
      return std::nullopt;
    }
    s.task = *i;
  }
  if (auto v = args.value("--shard")) {
    const size_t slash = v->find('/');
    auto i = parse_int(v->substr(0, slash));
    auto n = slash == std::string::npos ? std::nullopt : parse_int(v->substr(slash + 1));
    if (!i || !n || *n < 1 || *i < 0 || *i >= *n) {
      error = "--shard needs I/N with 0 <= I < N, got '" + *v + "'";
      return std::nullopt;
    }
    s.shard = *i;
    s.shards = *n;
  }
  return s;
}

bool selected(const BatchTask& task, const Selection& s) {
  if (s.task >= 0) return task.index == s.task;
  return task.index % s.shards == s.shard;
}

// What a batch did, printed as JSON at the end.
struct Totals {
  int tasks = 0;
  int selected = 0;
  int done = 0;
  int skipped = 0;
  int failed = 0;
  std::vector<std::string> failed_ids;
};

// Runs one task and reports it on stderr, counting it in `totals`.
void run_and_report(const BatchTask& task, const std::string& manifest, const std::string& outdir,
                    Totals& totals) {
  const TaskRun run = run_batch_task(task, manifest, outdir);
  ++totals.selected;
  std::cerr << "[" << task.index + 1 << "/" << totals.tasks << "] " << task.id << ": ";
  if (run.status == TaskStatus::kSkipped) {
    std::cerr << "finished earlier, skipped\n";
    ++totals.skipped;
  } else if (run.status == TaskStatus::kDone) {
    std::cerr << "done (" << run.elapsed_s << " s)\n";
    ++totals.done;
  } else {
    std::cerr << "FAILED: " << run.error << "\n";
    ++totals.failed;
    totals.failed_ids.push_back(task.id);
  }
}

std::string totals_json(const Totals& t) {
  nlohmann::ordered_json j;
  j["tasks"] = t.tasks;
  j["selected"] = t.selected;
  j["done"] = t.done;
  j["skipped"] = t.skipped;
  j["failed"] = t.failed;
  j["failed_ids"] = t.failed_ids;
  return j.dump();
}

}  // namespace

int run_batch(const std::vector<std::string>& raw) {
  std::string error;
  auto args = parse_args(raw, {{"-o", "--task", "--shard"}, {}}, error);
  if (!args) return usage_error(error, kUsage);
  if (args->positional.size() != 1) return usage_error("batch needs one manifest", kUsage);
  const auto outdir = args->value("-o");
  if (!outdir) return usage_error("batch needs an output folder: -o OUTDIR", kUsage);
  auto selection = read_selection(*args, error);
  if (!selection) return usage_error(error, kUsage);

  const std::string& manifest = args->positional[0];
  auto tasks = load_manifest(manifest);
  if (!tasks) return fail(tasks.error().what());
  const int count = static_cast<int>(tasks->size());
  if (selection->task >= count) {
    std::string range = count > 0 ? " (indices 0 to " + std::to_string(count - 1) + ")" : "";
    return usage_error("--task " + std::to_string(selection->task) + " is beyond the end: " +
                           manifest + " has " + std::to_string(count) + " tasks" + range,
                       kUsage);
  }
  std::error_code ec;
  std::filesystem::create_directories(*outdir, ec);
  if (ec) return fail(*outdir + ": cannot create folder: " + ec.message());

  Totals totals;
  totals.tasks = count;
  for (const BatchTask& task : *tasks)
    if (selected(task, *selection)) run_and_report(task, manifest, *outdir, totals);
  std::cout << totals_json(totals) << "\n";
  return totals.failed > 0 ? 1 : 0;
}

}  // namespace kosei::cli

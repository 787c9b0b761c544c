#include "cli/batch_task.h"

#include <chrono>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "cli/analyse_command.h"
#include "cli/blend_command.h"
#include "core/analysis/style_magnitude.h"
#include "core/base/file_io.h"
#include "core/base/math.h"

namespace kosei::cli {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr int kRecordVersion = 1;

// What a task produced: its output files (names in its folder) and its figures.
struct TaskResult {
  std::vector<std::string> outputs;
  Json figures;
};

// The figures of the record (see batch_task.h) from the analysis.
Json analysis_figures(const Analysis& a) {
  Json f;
  f["segment_count"] = a.body.boundaries.segment_count();
  f["fps"] = a.fps;
  Json costs = Json::array();
  for (size_t k = 0; k < a.alignments.size(); ++k)
    if (static_cast<int>(k) != a.reference) costs.push_back(a.alignments[k].cost);
  f["dtw_costs"] = costs;
  // Per segment of the common segmentation (stop_frames: one per boundary, repeats kept), so that
  // entry s of every performer is the same segment.
  Json performers = Json::array();
  for (size_t k = 0; k < a.performers.size() && k < a.body.stop_frames.size(); ++k) {
    const std::vector<int>& stops = a.body.stop_frames[k];
    std::vector<double> durations;
    for (size_t s = 0; s + 1 < stops.size(); ++s)
      durations.push_back((stops[s + 1] - stops[s]) / a.fps);
    std::vector<double> style = segment_style_rms(a.performers[k].decomposition, stops);
    for (double& v : style) v = rad_to_deg(v);
    performers.push_back({{"file", a.performers[k].name},
                          {"segment_durations_s", durations},
                          {"style_rms_deg", style}});
  }
  f["performers"] = performers;
  f["warnings"] = a.warnings;
  return f;
}

// The names of the files a task writes in its folder (its record aside).
std::vector<std::string> output_names(const BatchTask& task) {
  if (task.command == "analyse") return {"analysis.json"};
  return {task.output.empty() ? "blend.bvh" : task.output, "blend.json"};
}

// The task's command line: its inputs, its args, then `extra`. Errors name the manifest line.
Result<Args> task_args(const BatchTask& task, const ArgSpec& spec, const std::string& manifest,
                       const std::vector<std::string>& extra) {
  for (const std::string& a : task.args)
    if (a == "-o" || a == "--save-session")
      return Error{manifest, task.line,
                   "\"args\" may not hold " + a + ": the batch chooses the task's outputs"};
  std::vector<std::string> argv = task.inputs;
  argv.insert(argv.end(), task.args.begin(), task.args.end());
  argv.insert(argv.end(), extra.begin(), extra.end());
  std::string message;
  auto args = parse_args(argv, spec, message);
  if (!args) return Error{manifest, task.line, message};
  return std::move(*args);
}

Result<TaskResult> run_analyse_task(const BatchTask& task, const std::string& manifest,
                                    const fs::path& folder) {
  auto args = task_args(task, analyse_arg_spec(), manifest, {});
  if (!args) return args.error();
  std::string message;
  auto request = analyse_request(*args, message);
  if (!request) return Error{manifest, task.line, message};
  const std::string path = (folder / "analysis.json").string();
  for (const std::string& in : request->files)
    if (same_file(in, path)) return Error{path, 0, "refusing to overwrite an input file"};
  auto outcome = run_analyse_request(*request);
  if (!outcome) return outcome.error();
  if (Status s = write_file_atomic(path, outcome->text); !s) return s.error();
  return TaskResult{{"analysis.json"}, analysis_figures(outcome->analysis)};
}

Result<TaskResult> run_blend_task(const BatchTask& task, const std::string& manifest,
                                  const fs::path& folder) {
  const std::vector<std::string> names = output_names(task);
  auto args = task_args(task, blend_arg_spec(), manifest, {"-o", (folder / names[0]).string()});
  if (!args) return args.error();
  BlendRequestError e;
  auto request = blend_request(*args, e);
  if (!request) return e.usage ? Error{manifest, task.line, e.message} : Error{"", 0, e.message};
  auto outcome = run_blend_request(*request);
  if (!outcome) return outcome.error();
  const std::string summary_path = (folder / names[1]).string();
  if (Status s = write_file_atomic(summary_path, outcome->summary.dump(2) + "\n"); !s)
    return s.error();
  Json figures = analysis_figures(outcome->analysis);
  const Json& contacts = outcome->summary["contacts"];
  figures["contacts"] = {{"sliding_cm_per_s", contacts["cleaned_blend"]["sliding_cm_per_s"]},
                         {"penetration_max_cm", contacts["cleaned_blend"]["penetration_max_cm"]},
                         {"left_contacts", contacts["left_contacts"]},
                         {"right_contacts", contacts["right_contacts"]}};
  return TaskResult{names, std::move(figures)};
}

// Runs the task's command; an exception (out of memory, a bug) becomes the task's error, so that
// one task never stops the batch.
Result<TaskResult> run_task_command(const BatchTask& task, const std::string& manifest,
                                    const fs::path& folder) {
  try {
    return task.command == "blend" ? run_blend_task(task, manifest, folder)
                                   : run_analyse_task(task, manifest, folder);
  } catch (const std::exception& e) {
    return Error{manifest, task.line, std::string("internal error: ") + e.what()};
  }
}

// True when `path` is one of the task's inputs.
bool names_input(const BatchTask& task, const fs::path& path) {
  for (const std::string& in : task.inputs)
    if (same_file(in, path.string())) return true;
  return false;
}

// The record's entries that identify the task.
Json record_head(const BatchTask& task, const std::string& manifest) {
  Json j;
  j["kosei_batch_task"] = kRecordVersion;
  j["index"] = task.index;
  j["id"] = task.id;
  j["manifest"] = manifest;
  j["line"] = task.line;
  j["hash"] = task.hash;
  j["command"] = task.command;
  j["inputs"] = task.inputs;
  j["args"] = task.args;
  return j;
}

// The outputs with their sizes, as the record lists them.
Json outputs_json(const std::vector<std::string>& names, const fs::path& folder) {
  Json out = Json::array();
  for (const std::string& name : names) {
    std::error_code ec;
    const auto bytes = fs::file_size(folder / name, ec);
    out.push_back({{"name", name}, {"bytes", ec ? 0 : bytes}});
  }
  return out;
}

// True when the record `j` says the task with `hash` finished and its outputs are all there.
bool record_finished(const nlohmann::json& j, const std::string& hash, const fs::path& folder) {
  if (!j.is_object() || j.value("kosei_batch_task", 0) != kRecordVersion ||
      j.value("status", "") != "ok" || j.value("hash", "") != hash)
    return false;
  const auto outputs = j.find("outputs");
  if (outputs == j.end() || !outputs->is_array()) return false;
  for (const auto& o : *outputs) {
    std::error_code ec;
    const auto bytes = fs::file_size(folder / o.at("name").get<std::string>(), ec);
    if (ec || bytes != o.at("bytes").get<std::uintmax_t>()) return false;
  }
  return true;
}

}  // namespace

std::string task_folder(const BatchTask& task, const std::string& outdir) {
  return (fs::path(outdir) / task.id).string();
}

bool task_finished(const BatchTask& task, const std::string& outdir) {
  const fs::path folder = task_folder(task, outdir);
  auto text = read_text_file((folder / kTaskRecordName).string());
  if (!text) return false;
  try {
    return record_finished(nlohmann::json::parse(*text), task.hash, folder);
  } catch (const nlohmann::json::exception&) {
    return false;  // an unreadable record is no record: the task runs again
  }
}

TaskRun run_batch_task(const BatchTask& task, const std::string& manifest,
                       const std::string& outdir) {
  if (task_finished(task, outdir)) return {TaskStatus::kSkipped, "", 0.0};
  const fs::path folder = task_folder(task, outdir);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return {TaskStatus::kFailed, folder.string() + ": cannot create folder: " + ec.message()};
  fs::remove(folder / kTaskRecordName, ec);  // a task without a record is not finished

  const auto start = std::chrono::steady_clock::now();
  Result<TaskResult> result = run_task_command(task, manifest, folder);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Json record = record_head(task, manifest);
  record["status"] = result ? "ok" : "failed";
  if (!result) {
    record["error"] = result.error().what();
    // No results of an earlier run are left beside a failed record (nor is an input removed).
    for (const std::string& name : output_names(task))
      if (!names_input(task, folder / name)) fs::remove(folder / name, ec);
  }
  record["outputs"] = outputs_json(result ? result->outputs : std::vector<std::string>{}, folder);
  record["elapsed_s"] = elapsed;
  if (result) record["figures"] = result->figures;
  const std::string record_path = (folder / kTaskRecordName).string();
  if (Status s = write_file_atomic(record_path, record.dump(1) + "\n"); !s)
    return {TaskStatus::kFailed, s.error().what(), elapsed};
  if (!result) return {TaskStatus::kFailed, result.error().what(), elapsed};
  return {TaskStatus::kDone, "", elapsed};
}

}  // namespace kosei::cli

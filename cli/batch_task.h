// One task of a batch manifest (core/session/batch_manifest.h) run into its own folder,
// OUTDIR/<id>/, by the same functions `kosei-cli analyse` and `kosei-cli blend` run
// (analyse_command.h, blend_command.h), with the task's inputs and args as their command line:
//
//   analysis.json  analyse: the text `kosei-cli analyse INPUTS ARGS -o analysis.json` writes
//   blend.bvh      blend: the blend (or the task's "output" name), and
//   blend.json     the summary `kosei-cli blend INPUTS ARGS -o OUTDIR/<id>/blend.bvh` prints
//   task.json      the task's record, written last
//
// Every file is written atomically (temporary file + rename), the record after the results, so a
// task whose record is missing was never run or was interrupted. The record (JSON):
//   {"kosei_batch_task": 1, "index", "id", "manifest", "line", "hash" (of the manifest line),
//    "command", "inputs", "args", "status": "ok" or "failed", "error" (failed: "FILE:LINE: ..."),
//    "outputs": [{"name", "bytes"}], "elapsed_s",
//    "figures" (ok): {"segment_count", "fps", "dtw_costs" (one per performer but the reference,
//      in performer order), "performers": [{"file", "segment_durations_s", "style_rms_deg"
//      (segment_style_rms(), in degrees)}] (segment_count entries each: the performer's part of
//      every segment of the common segmentation, 0 s where two boundaries meet one frame),
//      "warnings", "contacts" (blend: the cleaned blend's "sliding_cm_per_s",
//      "penetration_max_cm", "left_contacts", "right_contacts")}}
// A task is finished when its record says "ok" for the same hash and every output it lists has the
// size recorded; running it again skips it. A changed manifest line (another hash), a failed task,
// and a missing or truncated output make it run again; inputs changed on disk do not (delete the
// task's folder to redo it).
//
// Errors in the task's args (an unknown option, a bad value, "-o" or "--save-session", which the
// batch does not allow: it chooses the outputs) name the manifest and line ("M.jsonl:4: ...");
// errors in the inputs are their own ("walk.bvh:12: ...", "x.bvh: cannot open file: ...").
#pragma once

#include <string>

#include "core/session/batch_manifest.h"

namespace kosei::cli {

// The file name of a task's record in its folder.
inline constexpr const char* kTaskRecordName = "task.json";

enum class TaskStatus { kDone, kSkipped, kFailed };

struct TaskRun {
  TaskStatus status = TaskStatus::kFailed;
  std::string error;       // kFailed: the error recorded
  double elapsed_s = 0.0;  // kDone, kFailed: the time the task took
};

// The folder of `task` under `outdir`.
std::string task_folder(const BatchTask& task, const std::string& outdir);

// True when `task` is finished in `outdir` (see above).
bool task_finished(const BatchTask& task, const std::string& outdir);

// Runs `task` of the manifest at `manifest_path` into task_folder(task, outdir), unless it is
// finished (kSkipped). A failure is recorded in the task's record and returned (kFailed), never
// thrown; only a record that cannot be written is not recorded (its error is returned).
TaskRun run_batch_task(const BatchTask& task, const std::string& manifest_path,
                       const std::string& outdir);

}  // namespace kosei::cli

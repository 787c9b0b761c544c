// Batch manifests: the tasks `kosei-cli batch` runs, one JSON object per line (JSON lines).
//
//   {"id": "normal_001--feminine_001", "command": "analyse",
//    "inputs": ["walk_normal_001.bvh", "walk_feminine_001.bvh"], "args": ["--segments", "8"]}
//
// (one line in the file). Keys:
//   id       required; names the task's folder under the batch's output folder: letters, digits,
//            '.', '_' and '-', not starting with '.', at most 200 characters, unique in the file
//   command  "analyse" (default) or "blend"
//   inputs   the motion files, in performer order; relative paths are relative to the manifest's
//            folder, absolute ones are used as written
//   args     optional: further kosei-cli arguments of the command, exactly as on its command line
//            (analysis options, and for blend its ratios: "--stop-time", "0.25", ...); paths in
//            them are used as the command line would use them (relative to the working folder)
//   output   blend only, optional: the blend's file name in the task's folder (.bvh, .glb or
//            .gltf; default "blend.bvh")
// Blank lines are not tasks. Tasks are counted from 0 in file order (what --task and --shard of
// `kosei-cli batch` count); `hash` identifies a line's content (its keys and values, not their
// order or spacing), so a changed line is a different task.
//
// Errors name the manifest and line ("M.jsonl:7: ..."): JSON syntax, a line that is not an object,
// unknown keys, missing or mistyped entries, a bad or repeated id, a bad output name.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace kosei {

struct BatchTask {
  int index = 0;  // among the manifest's tasks, from 0
  int line = 0;   // 1-based line in the manifest (0 for a task not read from a file)
  std::string id;
  std::string command = "analyse";  // "analyse" or "blend"
  std::vector<std::string> inputs;  // as written (manifest_line) or resolved (parse_manifest)
  std::vector<std::string> args;
  std::string output;  // blend only; empty: "blend.bvh"
  std::string hash;    // 16 hex digits of the line's content (parse_manifest)
};

// True when `id` may name a task (see the format above).
bool valid_task_id(const std::string& id);

// True when `name` may be a blend task's "output": a valid_task_id() ending in .bvh, .glb or .gltf.
bool valid_output_name(const std::string& name);

// Reads manifest `text` of the file `path` (named in errors; relative inputs are resolved against
// its folder).
Result<std::vector<BatchTask>> parse_manifest(std::string_view text, const std::string& path);

// Reads the manifest file at `path`.
Result<std::vector<BatchTask>> load_manifest(const std::string& path);

// The manifest line of `task` (id, command, inputs as they are, args when any, output when set),
// ending with "\n". parse_manifest() of it gives the task back.
std::string manifest_line(const BatchTask& task);

}  // namespace kosei

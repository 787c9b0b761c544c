// kosei-cli manifest: writes a batch manifest (core/session/batch_manifest.h) for one of the
// corpus designs of core/session/corpus_design.h, over files and the motion files of folders.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/analyse_command.h"
#include "cli/args.h"
#include "cli/blend_command.h"
#include "cli/commands.h"
#include "core/base/file_io.h"
#include "core/formats/motion_io.h"
#include "core/session/corpus_design.h"

namespace kosei::cli {

namespace {

namespace fs = std::filesystem;

const std::string kUsage =
    "usage: kosei-cli manifest DESIGN FILES|FOLDERS... [options] [-- ARGS...]\n"
    "designs:\n"
    "  pairs                  every pair of the files: n (n - 1) / 2 tasks\n"
    "  groups --pattern RE    every pair within a group: files whose names give the same\n"
    "                         text for the regular expression RE (ECMAScript, searched in the\n"
    "                         name): its first capture group, or the whole match\n"
    "  reference REF          REF against every other file: n - 1 tasks\n"
    "  A folder stands for its .bvh, .glb and .gltf files (not its subfolders), by name;\n"
    "  inputs are written as absolute paths.\n"
    "options:\n"
    "  -o M.jsonl             write the manifest to M.jsonl (default: stdout)\n"
    "  --command C            analyse (default) or blend\n"
    "  --output NAME          blend: the blend's file name in each task's folder (.bvh, .glb\n"
    "                         or .gltf; default blend.bvh)\n"
    "  -- ARGS...             every task's args: the command's options, e.g.\n"
    "                         -- --mirror 1 --segments 8\n";

// Sets `error` and returns nullopt, for the checks below.
std::nullopt_t refuse(std::string& error, std::string message) {
  error = std::move(message);
  return std::nullopt;
}

bool is_motion_file(const fs::path& p) {
  const std::string ext = file_extension(p.string());
  return ext == ".bvh" || ext == ".glb" || ext == ".gltf";
}

// The files named, a folder replaced by its motion files sorted by name, all made absolute.
Result<std::vector<std::string>> expand_inputs(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& name : names) {
    std::error_code ec;
    if (!fs::is_directory(name, ec)) {
      if (!fs::exists(name, ec)) return Error{name, 0, "no such file or folder"};
      out.push_back(fs::absolute(name).lexically_normal().string());
      continue;
    }
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(name, ec))
      if (entry.is_regular_file() && is_motion_file(entry.path()))
        files.push_back(fs::absolute(entry.path()).lexically_normal().string());
    if (ec) return Error{name, 0, "cannot list folder: " + ec.message()};
    std::sort(files.begin(), files.end());
    out.insert(out.end(), files.begin(), files.end());
  }
  return out;
}

// Checks --command and --output.
bool check_task_settings(const std::string& command, const std::string& output,
                         std::string& error) {
  if (command != "analyse" && command != "blend") {
    error = "--command must be analyse or blend, got '" + command + "'";
    return false;
  }
  if (!output.empty() && (command != "blend" || !valid_output_name(output))) {
    error = "--output needs --command blend and a file name ending in .bvh, .glb or .gltf, got '" +
            output + "'";
    return false;
  }
  return true;
}

// Checks the task args against the command's options, as the batch will read them.
bool check_task_args(const std::string& command, const std::vector<std::string>& task_args,
                     std::string& error) {
  for (const std::string& a : task_args)
    if (a == "-o" || a == "--save-session") {
      error = "the task args may not hold " + a + ": the batch chooses the outputs";
      return false;
    }
  auto parsed =
      parse_args(task_args, command == "blend" ? blend_arg_spec() : analyse_arg_spec(), error);
  if (parsed && !parsed->positional.empty()) {
    error = "the task args hold a file, '" + parsed->positional[0] + "': give files before --";
    return false;
  }
  return parsed.has_value();
}

// The design's tasks over `files` (after the design name); usage errors set `error`.
std::optional<std::vector<BatchTask>> design_tasks(const std::string& design, const Args& args,
                                                   std::string& error) {
  if (design != "pairs" && design != "groups" && design != "reference")
    return refuse(error, "unknown design '" + design + "' (pairs, groups or reference)");
  std::vector<std::string> names = args.positional;
  names.erase(names.begin());  // the design
  std::error_code ec;
  if (design == "reference" && (names.empty() || fs::is_directory(names[0], ec)))
    return refuse(error, "reference needs a file REF, then the files or folders");
  auto files = expand_inputs(names);
  if (!files) return refuse(error, files.error().what());
  if (design != "groups" && args.has("--pattern"))
    return refuse(error, "--pattern is for the groups design");
  if (design == "pairs") return all_pairs(*files);
  if (design == "reference") return against_reference(files->front(), *files);
  const auto pattern = args.value("--pattern");
  if (!pattern) return refuse(error, "groups needs --pattern REGEX");
  auto tasks = pairs_within_groups(*files, *pattern);
  if (!tasks) return refuse(error, tasks.error().what());
  return std::move(*tasks);
}

}  // namespace

int run_manifest(const std::vector<std::string>& raw) {
  const auto dashes = std::find(raw.begin(), raw.end(), "--");
  const std::vector<std::string> own(raw.begin(), dashes);
  const std::vector<std::string> task_args(dashes == raw.end() ? dashes : dashes + 1, raw.end());
  std::string error;
  auto args = parse_args(own, {{"-o", "--command", "--output", "--pattern"}, {}}, error);
  if (!args) return usage_error(error, kUsage);
  if (args->positional.empty()) return usage_error("manifest needs a design", kUsage);
  std::string command = args->value("--command").value_or("analyse");
  if (command == "analyze") command = "analyse";  // the American spelling, accepted
  const std::string output = args->value("--output").value_or("");
  if (!check_task_settings(command, output, error) || !check_task_args(command, task_args, error))
    return usage_error(error, kUsage);
  auto tasks = design_tasks(args->positional[0], *args, error);
  if (!tasks) return usage_error(error, kUsage);

  std::string text;
  for (BatchTask& t : *tasks) {
    t.command = command;
    t.args = task_args;
    t.output = output;
    text += manifest_line(t);
  }
  const auto out = args->value("-o");
  if (!out) {
    std::cout << text;
    return 0;
  }
  for (const BatchTask& t : *tasks)
    for (const std::string& in : t.inputs)
      if (same_file(in, *out)) return fail(*out + ": refusing to overwrite an input file");
  if (Status s = write_file_atomic(*out, text); !s) return fail(s.error().what());
  std::cerr << "wrote " << *out << " (" << tasks->size() << " tasks)\n";
  return 0;
}

}  // namespace kosei::cli

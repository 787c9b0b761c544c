#include "core/session/batch_manifest.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "core/base/file_io.h"
#include "core/base/json_error.h"

namespace kosei {

namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxIdLength = 200;

// 64-bit FNV-1a: a stable fingerprint (not a security measure) of a line's canonical text.
std::string fnv1a_hex(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

// Reads `key` of `object` as an array of strings into `out`; an error message otherwise.
std::string read_strings(const nlohmann::json& object, const char* key,
                         std::vector<std::string>& out) {
  const auto it = object.find(key);
  if (it == object.end()) return "";
  if (!it->is_array()) return std::string("\"") + key + "\" must be an array of strings";
  for (const auto& v : *it) {
    if (!v.is_string()) return std::string("\"") + key + "\" must be an array of strings";
    out.push_back(v.get<std::string>());
  }
  return "";
}

// Reads `key` of `object` as a string into `out` when present; an error message otherwise.
std::string read_string(const nlohmann::json& object, const char* key, std::string& out) {
  const auto it = object.find(key);
  if (it == object.end()) return "";
  if (!it->is_string()) return std::string("\"") + key + "\" must be a string";
  out = it->get<std::string>();
  return "";
}

// The task of one parsed line, or an error message.
std::string task_from_json(const nlohmann::json& j, BatchTask& task) {
  if (!j.is_object()) return "a task must be a JSON object";
  for (const auto& [key, value] : j.items())
    if (key != "id" && key != "command" && key != "inputs" && key != "args" && key != "output")
      return "unknown key \"" + key + "\"";
  if (!j.contains("id")) return "a task needs an \"id\"";
  if (!j.contains("inputs")) return "a task needs \"inputs\"";
  for (const std::string& e :
       {read_string(j, "id", task.id), read_string(j, "command", task.command),
        read_strings(j, "inputs", task.inputs), read_strings(j, "args", task.args),
        read_string(j, "output", task.output)})
    if (!e.empty()) return e;
  if (!valid_task_id(task.id))
    return "bad id \"" + task.id +
           "\": letters, digits, '.', '_' and '-', not starting with '.', at most 200 characters";
  if (task.command == "analyze") task.command = "analyse";  // the American spelling, accepted
  if (task.command != "analyse" && task.command != "blend")
    return "\"command\" must be \"analyse\" or \"blend\", got \"" + task.command + "\"";
  if (j.contains("output") && task.command != "blend") return "\"output\" is for blend tasks";
  if (j.contains("output") && !valid_output_name(task.output))
    return "bad output \"" + task.output + "\": a file name ending in .bvh, .glb or .gltf";
  return "";
}

std::string resolved(const std::string& input, const fs::path& folder) {
  const fs::path p(input);
  return p.is_absolute() || folder.empty() ? input : (folder / p).string();
}

}  // namespace

bool valid_task_id(const std::string& id) {
  if (id.empty() || id.size() > kMaxIdLength || id.front() == '.') return false;
  for (unsigned char c : id)
    if (!std::isalnum(c) && c != '.' && c != '_' && c != '-') return false;
  return true;
}

bool valid_output_name(const std::string& name) {
  const std::string ext = fs::path(name).extension().string();
  return valid_task_id(name) && (ext == ".bvh" || ext == ".glb" || ext == ".gltf");
}

Result<std::vector<BatchTask>> parse_manifest(std::string_view text, const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  std::vector<BatchTask> tasks;
  std::set<std::string> ids;
  int line = 0;
  for (size_t start = 0; start < text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view content = text.substr(start, end - start);
    start = end + 1;
    ++line;
    if (content.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(content);
    } catch (const nlohmann::json::parse_error& e) {
      return Error{path, line,
                   "not one JSON object (one task a line): " + json_error_message(e.what())};
    }
    BatchTask task;
    if (std::string e = task_from_json(j, task); !e.empty()) return Error{path, line, e};
    if (!ids.insert(task.id).second)
      return Error{path, line, "id \"" + task.id + "\" is used by an earlier task"};
    task.index = static_cast<int>(tasks.size());
    task.line = line;
    task.hash = fnv1a_hex(j.dump());  // nlohmann::json sorts keys: key order does not count
    for (std::string& input : task.inputs) input = resolved(input, folder);
    tasks.push_back(std::move(task));
  }
  return tasks;
}

Result<std::vector<BatchTask>> load_manifest(const std::string& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  return parse_manifest(*text, path);
}

std::string manifest_line(const BatchTask& task) {
  nlohmann::ordered_json j;
  j["id"] = task.id;
  j["command"] = task.command;
  j["inputs"] = task.inputs;
  if (!task.args.empty()) j["args"] = task.args;
  if (!task.output.empty()) j["output"] = task.output;
  return j.dump() + "\n";
}

}  // namespace kosei

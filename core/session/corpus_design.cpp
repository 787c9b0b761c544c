#include "core/session/corpus_design.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <set>

// GCC 12's <regex> trips -Wmaybe-uninitialized inside libstdc++ (std::function moved in
// _NFA::_M_insert_subexpr_end) when built with -fsanitize=address,undefined: a false positive in
// the library's code, silenced for that header only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <regex>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "core/base/file_io.h"

namespace kosei {

namespace {

namespace fs = std::filesystem;

// `text` with every character an id may not hold replaced by '_'.
std::string id_safe(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '.' && c != '_' && c != '-') c = '_';
  }
  if (!out.empty() && out.front() == '.') out.front() = '_';
  return out;
}

std::string stem(const std::string& path) {
  return fs::path(path).stem().string();
}

// Hands out unique ids: a repeated one gets "-2", "-3", ... appended.
struct IdMaker {
  std::set<std::string> used;

  std::string operator()(const std::string& wanted) {
    std::string id = wanted.substr(0, 190);
    for (int n = 2; !used.insert(id).second; ++n)
      id = wanted.substr(0, 190) + "-" + std::to_string(n);
    return id;
  }
};

BatchTask pair_task(const std::string& a, const std::string& b, const std::string& prefix,
                    IdMaker& ids) {
  BatchTask t;
  t.id = ids(id_safe(prefix + stem(a) + "--" + stem(b)));
  t.inputs = {a, b};
  return t;
}

void append_pairs(const std::vector<std::string>& files, const std::string& prefix, IdMaker& ids,
                  std::vector<BatchTask>& out) {
  for (size_t i = 0; i < files.size(); ++i)
    for (size_t j = i + 1; j < files.size(); ++j)
      out.push_back(pair_task(files[i], files[j], prefix, ids));
}

void number_tasks(std::vector<BatchTask>& tasks) {
  for (size_t i = 0; i < tasks.size(); ++i) tasks[i].index = static_cast<int>(i);
}

}  // namespace

std::vector<BatchTask> all_pairs(const std::vector<std::string>& files) {
  IdMaker ids;
  std::vector<BatchTask> out;
  append_pairs(files, "", ids, out);
  number_tasks(out);
  return out;
}

Result<std::vector<BatchTask>> pairs_within_groups(const std::vector<std::string>& files,
                                                   const std::string& pattern) {
  std::regex re;
  try {
    re = std::regex(pattern, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    return Error{"", 0, "'" + pattern + "' is not a regular expression: " + e.what()};
  }
  std::vector<std::string> keys;  // in order of their first file
  std::map<std::string, std::vector<std::string>> groups;
  for (const std::string& f : files) {
    const std::string name = fs::path(f).filename().string();
    std::smatch m;
    if (!std::regex_search(name, m, re)) continue;
    const std::string key = m.size() > 1 ? m[1].str() : m[0].str();
    if (!groups.count(key)) keys.push_back(key);
    groups[key].push_back(f);
  }
  IdMaker ids;
  std::vector<BatchTask> out;
  for (const std::string& key : keys) append_pairs(groups[key], key + "__", ids, out);
  number_tasks(out);
  return out;
}

std::vector<BatchTask> against_reference(const std::string& reference,
                                         const std::vector<std::string>& files) {
  IdMaker ids;
  std::vector<BatchTask> out;
  for (const std::string& f : files)
    if (f != reference && !same_file(f, reference)) out.push_back(pair_task(reference, f, "", ids));
  number_tasks(out);
  return out;
}

}  // namespace kosei

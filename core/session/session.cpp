#include "core/session/session.h"

#include "core/base/json_error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "core/base/file_io.h"
#include "core/base/json_lines.h"
#include "core/formats/motion_io.h"

namespace kosei {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr const char* kListKeys[] = {"stop_time", "stop_pose", "style"};

// --- Paths ---

fs::path session_folder(const std::string& session_path) {
  return fs::absolute(fs::path(session_path)).lexically_normal().parent_path();
}

// `path` (absolute, or relative to the working directory) relative to `folder` when it lies in
// that folder or below it, otherwise absolute.
std::string relative_to(const std::string& path, const fs::path& folder) {
  const fs::path absolute = fs::absolute(fs::path(path)).lexically_normal();
  const fs::path relative = absolute.lexically_relative(folder);
  const bool inside = !relative.empty() && *relative.begin() != "..";
  return (inside ? relative : absolute).generic_string();
}

std::string resolved(const std::string& path, const fs::path& folder) {
  const fs::path p(path);
  return (p.is_absolute() ? p : folder / p).lexically_normal().string();
}

// --- Writing ---

OrderedJson list_json(const ListRatios& l, int performers) {
  OrderedJson out = OrderedJson::object();
  const std::vector<double>* aspects[] = {&l.stop_time, &l.stop_pose, &l.style};
  for (int a = 0; a < 3; ++a) {
    OrderedJson entries = OrderedJson::array();
    const int count = static_cast<int>(aspects[a]->size()) / performers;
    for (int e = 0; e < count; ++e) {
      const std::span<const double> w = entry_weights(*aspects[a], e, performers);
      entries.push_back(OrderedJson(std::vector<double>(w.begin(), w.end())));
    }
    out[kListKeys[a]] = std::move(entries);
  }
  return out;
}

OrderedJson analysis_json(const Session& s, const fs::path& folder) {
  const AnalysisOptions& o = s.options;
  OrderedJson j;
  j["reference"] = o.reference;
  j["reference_skeleton"] = s.reference_skeleton_path.empty()
                                ? OrderedJson(nullptr)
                                : OrderedJson(relative_to(s.reference_skeleton_path, folder));
  const auto names = [](const std::vector<BodyPart>& parts) {
    OrderedJson out = OrderedJson::array();
    for (BodyPart p : parts) out.push_back(body_part_name(p));
    return out;
  };
  j["effectors"] = names(o.effectors);
  j["alignment_effectors"] = names(o.alignment_effectors);
  j["per_part"] = o.per_part;
  j["alpha"] = o.dtw.alpha;
  j["beta"] = o.dtw.beta;
  j["band"] = o.dtw.band;
  j["segments"] =
      o.mixture.components == 0 ? OrderedJson("auto") : OrderedJson(o.mixture.components);
  j["smoothing_s"] = o.velocity.smoothing_s;
  return j;
}

OrderedJson blend_json(const BlendRatios& r) {
  OrderedJson j;
  j["style_gain"] = r.style_gain;
  j["body"] = list_json(r.body, r.performers);
  if (!r.limbs.empty()) {
    OrderedJson limbs;
    for (size_t l = 0; l < r.limbs.size() && l < kLimbParts.size(); ++l)
      limbs[body_part_name(kLimbParts[l])] = list_json(r.limbs[l], r.performers);
    j["limbs"] = std::move(limbs);
  }
  return j;
}

// Puts every array that holds only numbers on one line ("[\n  1,\n  0\n]" -> "[1, 0]"), so that
// the ratios read as one line per boundary. Strings are skipped over.
std::string compact_number_arrays(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {  // copy a string, escapes included
      const size_t start = i++;
      while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      out.append(text, start, i - start + 1);
      continue;
    }
    if (c == '[') {
      const size_t end = text.find_first_of("[]{}\"", i + 1);
      if (end != std::string::npos && text[end] == ']') {
        std::string inner;
        for (size_t k = i + 1; k < end; ++k)
          if (!std::isspace(static_cast<unsigned char>(text[k])))
            inner += text[k] == ',' ? std::string(", ") : std::string(1, text[k]);
        out += "[" + inner + "]";
        i = end;
        continue;
      }
    }
    out += c;
  }
  return out;
}

// --- Reading: values ---

// Thrown inside parse_session() only (never across the API), to keep the readers short.
struct ReadError {
  Error error;
};

class Reader {
 public:
  Reader(std::string file, std::map<std::string, int> lines)
      : file_(std::move(file)), lines_(std::move(lines)) {}

  // An error at `pointer` (its line, or its nearest ancestor's).
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw ReadError{Error{file_, json_line_of(lines_, pointer), message}};
  }

  const Json& object(const Json& j, const std::string& p,
                     std::initializer_list<const char*> allowed) const {
    if (!j.is_object()) fail(p, where(p) + " must be an object");
    for (const auto& item : j.items()) {
      const std::string& key = item.key();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
        fail(p + "/" + key, "unknown key '" + key + "' in " + where(p));
    }
    return j;
  }
  const Json& member(const Json& j, const std::string& p, const char* key) const {
    if (!j.contains(key)) fail(p, "missing '" + std::string(key) + "' in " + where(p));
    return j[key];
  }
  const Json& array(const Json& j, const std::string& p) const {
    if (!j.is_array()) fail(p, where(p) + " must be an array");
    return j;
  }
  double number(const Json& j, const std::string& p) const {
    if (!j.is_number()) fail(p, where(p) + " must be a number");
    return j.get<double>();
  }
  int integer(const Json& j, const std::string& p) const {
    if (!j.is_number_integer()) fail(p, where(p) + " must be a whole number");
    return j.get<int>();
  }
  bool boolean(const Json& j, const std::string& p) const {
    if (!j.is_boolean()) fail(p, where(p) + " must be true or false");
    return j.get<bool>();
  }
  std::string text(const Json& j, const std::string& p) const {
    if (!j.is_string()) fail(p, where(p) + " must be a string");
    return j.get<std::string>();
  }

 private:
  static std::string where(const std::string& p) {
    return p.empty() ? "the session" : "'" + p + "'";
  }
  std::string file_;
  std::map<std::string, int> lines_;
};

void read_inputs(const Reader& r, const Json& j, const fs::path& folder, Session& s) {
  const std::string p = "/inputs";
  r.array(j, p);
  if (j.size() < 2) r.fail(p, "a session needs at least two inputs");
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string pi = p + "/" + std::to_string(i);
    r.object(j[i], pi, {"path", "mirrored"});
    s.inputs.push_back(resolved(r.text(r.member(j[i], pi, "path"), pi + "/path"), folder));
    if (j[i].contains("mirrored") && r.boolean(j[i]["mirrored"], pi + "/mirrored"))
      s.options.mirrored.push_back(static_cast<int>(i));
  }
}

void read_effectors(const Reader& r, const Json& j, const std::string& p,
                    std::vector<BodyPart>& out) {
  r.array(j, p);
  out.clear();
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string pi = p + "/" + std::to_string(i);
    const std::string name = r.text(j[i], pi);
    BodyPart part{};
    if (!parse_body_part(name, part) ||
        std::find(kLimbParts.begin(), kLimbParts.end(), part) == kLimbParts.end())
      r.fail(pi, "unknown effector '" + name +
                     "' (expected left_hand, right_hand, left_foot or right_foot)");
    out.push_back(part);
  }
}

void read_analysis(const Reader& r, const Json& j, const fs::path& folder, Session& s) {
  const std::string p = "/analysis";
  r.object(j, p,
           {"reference", "reference_skeleton", "effectors", "alignment_effectors", "per_part",
            "alpha", "beta", "band", "segments", "smoothing_s"});
  AnalysisOptions& o = s.options;
  const int count = static_cast<int>(s.inputs.size());
  if (j.contains("reference")) {
    o.reference = r.integer(j["reference"], p + "/reference");
    if (o.reference < 0 || o.reference >= count)
      r.fail(p + "/reference", "reference " + std::to_string(o.reference) +
                                   " is not an input (0 to " + std::to_string(count - 1) + ")");
  }
  if (j.contains("reference_skeleton") && !j["reference_skeleton"].is_null())
    s.reference_skeleton_path =
        resolved(r.text(j["reference_skeleton"], p + "/reference_skeleton"), folder);
  if (j.contains("effectors")) read_effectors(r, j["effectors"], p + "/effectors", o.effectors);
  if (j.contains("alignment_effectors"))
    read_effectors(r, j["alignment_effectors"], p + "/alignment_effectors", o.alignment_effectors);
  if (j.contains("per_part")) o.per_part = r.boolean(j["per_part"], p + "/per_part");
  if (j.contains("alpha")) o.dtw.alpha = r.number(j["alpha"], p + "/alpha");
  if (!(o.dtw.alpha >= 0.0 && o.dtw.alpha < 1.0)) r.fail(p + "/alpha", "alpha must lie in [0, 1)");
  if (j.contains("beta")) o.dtw.beta = r.number(j["beta"], p + "/beta");
  if (!(o.dtw.beta >= 0.0)) r.fail(p + "/beta", "beta must be >= 0");
  if (j.contains("band")) o.dtw.band = r.integer(j["band"], p + "/band");
  if (o.dtw.band < -1) r.fail(p + "/band", "band must be -1 (automatic), 0 (full) or a width");
  if (j.contains("segments")) {
    const Json& v = j["segments"];
    if (v.is_string() && v.get<std::string>() == "auto")
      o.mixture.components = 0;
    else if (!v.is_number_integer() || v.get<int>() < 1)
      r.fail(p + "/segments", "segments must be \"auto\" or a number of Gaussians >= 1");
    else
      o.mixture.components = v.get<int>();
  }
  if (j.contains("smoothing_s"))
    o.velocity.smoothing_s = r.number(j["smoothing_s"], p + "/smoothing_s");
  if (!(o.velocity.smoothing_s >= 0.0)) r.fail(p + "/smoothing_s", "smoothing_s must be >= 0");
}

std::vector<double> read_weights(const Reader& r, const Json& j, const std::string& p, int k) {
  r.array(j, p);
  std::vector<double> out;
  for (size_t e = 0; e < j.size(); ++e) {
    const std::string pe = p + "/" + std::to_string(e);
    r.array(j[e], pe);
    if (static_cast<int>(j[e].size()) != k)
      r.fail(pe, "'" + pe + "' must hold " + std::to_string(k) + " weights, one per input");
    for (size_t i = 0; i < j[e].size(); ++i)
      out.push_back(r.number(j[e][i], pe + "/" + std::to_string(i)));
  }
  return out;
}

ListRatios read_list(const Reader& r, const Json& j, const std::string& p, int k) {
  r.object(j, p, {"stop_time", "stop_pose", "style"});
  ListRatios l;
  l.stop_time = read_weights(r, r.member(j, p, "stop_time"), p + "/stop_time", k);
  l.stop_pose = read_weights(r, r.member(j, p, "stop_pose"), p + "/stop_pose", k);
  l.style = read_weights(r, r.member(j, p, "style"), p + "/style", k);
  if (l.stop_time.size() != l.stop_pose.size() || l.stop_time.size() != l.style.size() + k)
    r.fail(p, "'" + p + "' needs one stop_time and stop_pose per boundary and one style per " +
                  "segment (boundaries = segments + 1)");
  return l;
}

BlendRatios read_blend(const Reader& r, const Json& j, int k) {
  const std::string p = "/blend";
  r.object(j, p, {"style_gain", "body", "limbs"});
  BlendRatios out;
  out.performers = k;
  if (j.contains("style_gain")) out.style_gain = r.number(j["style_gain"], p + "/style_gain");
  out.body = read_list(r, r.member(j, p, "body"), p + "/body", k);
  if (j.contains("limbs")) {
    const std::string pl = p + "/limbs";
    r.object(j["limbs"], pl, {"left_hand", "right_hand", "left_foot", "right_foot"});
    for (BodyPart part : kLimbParts) {
      const char* name = body_part_name(part);
      out.limbs.push_back(read_list(r, r.member(j["limbs"], pl, name), pl + "/" + name, k));
    }
  }
  if (std::string problem = problem_of(validate_ratios(out, ratio_shape_of(out))); !problem.empty())
    r.fail(p, problem);
  return out;
}

Session read_session(const Reader& r, const Json& j, const fs::path& folder) {
  if (!j.is_object() || !j.contains("kosei_session"))
    r.fail("", "not a kosei session (no \"kosei_session\" version number)");
  const Json& version = j["kosei_session"];
  if (!version.is_number_integer() || version.get<int>() != kSessionVersion)
    r.fail("/kosei_session", "unsupported session version " + version.dump() +
                                 " (this kosei reads version " + std::to_string(kSessionVersion) +
                                 ")");
  r.object(j, "", {"kosei_session", "inputs", "analysis", "blend", "contact_cleanup"});
  Session s;
  read_inputs(r, r.member(j, "", "inputs"), folder, s);
  if (j.contains("analysis")) read_analysis(r, j["analysis"], folder, s);
  if (j.contains("blend")) s.ratios = read_blend(r, j["blend"], static_cast<int>(s.inputs.size()));
  if (j.contains("contact_cleanup"))
    s.contact_cleanup = r.boolean(j["contact_cleanup"], "/contact_cleanup");
  return s;
}

}  // namespace

bool same_settings(const AnalysisOptions& a, const AnalysisOptions& b) {
  std::vector<int> ma = a.mirrored, mb = b.mirrored;
  std::sort(ma.begin(), ma.end());
  std::sort(mb.begin(), mb.end());
  ma.erase(std::unique(ma.begin(), ma.end()), ma.end());
  mb.erase(std::unique(mb.begin(), mb.end()), mb.end());
  return a.reference == b.reference && ma == mb && a.effectors == b.effectors &&
         a.alignment_effectors == b.alignment_effectors && a.per_part == b.per_part &&
         a.dtw.alpha == b.dtw.alpha && a.dtw.beta == b.dtw.beta && a.dtw.band == b.dtw.band &&
         a.mixture.components == b.mixture.components &&
         a.velocity.smoothing_s == b.velocity.smoothing_s;
}

std::string session_text(const Session& s, const std::string& session_path) {
  const fs::path folder = session_folder(session_path);
  OrderedJson j;
  j["kosei_session"] = kSessionVersion;
  OrderedJson inputs = OrderedJson::array();
  for (size_t i = 0; i < s.inputs.size(); ++i) {
    const bool mirrored = std::find(s.options.mirrored.begin(), s.options.mirrored.end(),
                                    static_cast<int>(i)) != s.options.mirrored.end();
    inputs.push_back({{"path", relative_to(s.inputs[i], folder)}, {"mirrored", mirrored}});
  }
  j["inputs"] = std::move(inputs);
  j["analysis"] = analysis_json(s, folder);
  if (s.ratios) j["blend"] = blend_json(*s.ratios);
  j["contact_cleanup"] = s.contact_cleanup;
  return compact_number_arrays(j.dump(2)) + "\n";
}

Result<Session> parse_session(std::string_view text, const std::string& session_path) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    return Error{session_path, json_line_at(text, e.byte),
                 "invalid JSON: " + json_error_message(e.what())};
  }
  const Reader reader(session_path, json_value_lines(text));
  try {
    return read_session(reader, j, session_folder(session_path));
  } catch (const ReadError& e) {
    return e.error;
  }
}

Status save_session(const Session& session, const std::string& path) {
  return write_file_atomic(path, session_text(session, path));
}

Result<Session> load_session(const std::string& path) {
  Result<std::string> text = read_text_file(path, size_t{64} << 20);
  if (!text) return text.error();
  return parse_session(*text, path);
}

Result<AnalysisOptions> session_analysis_options(const Session& session) {
  AnalysisOptions o = session.options;
  if (!session.reference_skeleton_path.empty()) {
    Result<Motion> m = load_motion(session.reference_skeleton_path);
    if (!m) return m.error();
    o.reference_skeleton = m->skeleton;
  }
  return o;
}

}  // namespace kosei

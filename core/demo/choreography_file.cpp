#include "core/demo/choreography_file.h"

#include <algorithm>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>

#include "core/base/file_io.h"
#include "core/base/json_error.h"
#include "core/base/json_lines.h"

namespace kosei {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "kosei-demo-choreography";
constexpr int kVersion = 1;

// Thrown inside parse_demo_choreography() only (never across the API), to keep the readers short.
struct ReadError {
  Error error;
};

// Reads values of the parsed document, failing with the line of the value concerned.
class Reader {
 public:
  Reader(const std::string& file, std::map<std::string, int> lines)
      : file_(file), lines_(std::move(lines)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw ReadError{Error{file_, json_line_of(lines_, pointer), message}};
  }

  // `j` must be an object with every key of `required`, and no key outside `required` and
  // `optional`.
  void object(const Json& j, const std::string& p, std::initializer_list<const char*> required,
              std::initializer_list<const char*> optional = {}) const {
    if (!j.is_object()) fail(p, where(p) + " must be an object");
    const auto listed = [](std::initializer_list<const char*> names, const std::string& key) {
      return std::any_of(names.begin(), names.end(), [&](const char* n) { return key == n; });
    };
    for (const auto& item : j.items())
      if (!listed(required, item.key()) && !listed(optional, item.key()))
        fail(p + "/" + item.key(), "unknown key '" + item.key() + "' in " + where(p));
    for (const char* key : required)
      if (!j.contains(key)) fail(p, "missing '" + std::string(key) + "' in " + where(p));
  }
  double number(const Json& j, const std::string& p, const char* key) const {
    const Json& v = j.at(key);
    if (!v.is_number()) fail(p + "/" + key, "'" + p + "/" + key + "' must be a number");
    return v.get<double>();
  }
  std::string text(const Json& j, const std::string& p, const char* key) const {
    const Json& v = j.at(key);
    if (!v.is_string()) fail(p + "/" + key, "'" + p + "/" + key + "' must be a string");
    return v.get<std::string>();
  }

 private:
  static std::string where(const std::string& p) {
    return p.empty() ? "the choreography" : "'" + p + "'";
  }
  const std::string& file_;
  std::map<std::string, int> lines_;
};

DemoFootKey read_foot(const Reader& r, const Json& j, const std::string& p) {
  r.object(j, p, {"x", "z", "yaw"});
  return {r.number(j, p, "x"), r.number(j, p, "z"), r.number(j, p, "yaw")};
}

DemoArmKey read_arm(const Reader& r, const Json& j, const std::string& p) {
  r.object(
      j, p,
      {"clavicle_up", "clavicle_forward", "swing_forward", "raise", "twist", "elbow", "wrist"});
  return {r.number(j, p, "clavicle_up"),   r.number(j, p, "clavicle_forward"),
          r.number(j, p, "swing_forward"), r.number(j, p, "raise"),
          r.number(j, p, "twist"),         r.number(j, p, "elbow"),
          r.number(j, p, "wrist")};
}

void read_pelvis(const Reader& r, const Json& j, const std::string& p, DemoKeyPose& k) {
  r.object(j, p, {"weight_left", "drop", "yaw", "pitch", "roll"});
  k.weight_left = r.number(j, p, "weight_left");
  if (!(k.weight_left >= 0.0 && k.weight_left <= 1.0))
    r.fail(p + "/weight_left", "weight_left must be between 0 and 1");
  k.drop = r.number(j, p, "drop");
  k.yaw = r.number(j, p, "yaw");
  k.pitch = r.number(j, p, "pitch");
  k.roll = r.number(j, p, "roll");
}

void read_torso(const Reader& r, const Json& j, const std::string& p, DemoKeyPose& k) {
  r.object(j, p, {"bend", "side", "twist", "head_pitch", "head_yaw", "head_roll"});
  k.spine_bend = r.number(j, p, "bend");
  k.spine_side = r.number(j, p, "side");
  k.spine_twist = r.number(j, p, "twist");
  k.head_pitch = r.number(j, p, "head_pitch");
  k.head_yaw = r.number(j, p, "head_yaw");
  k.head_roll = r.number(j, p, "head_roll");
}

DemoKeyPose read_key(const Reader& r, const Json& j, const std::string& p) {
  r.object(j, p,
           {"time", "hold", "left_foot", "right_foot", "pelvis", "torso", "left_arm", "right_arm"},
           {"note"});
  if (j.contains("note")) r.text(j, p, "note");
  DemoKeyPose k;
  k.time = r.number(j, p, "time");
  k.hold = r.number(j, p, "hold");
  if (k.hold < 0.0) r.fail(p + "/hold", "hold must not be negative");
  k.left_foot = read_foot(r, j["left_foot"], p + "/left_foot");
  k.right_foot = read_foot(r, j["right_foot"], p + "/right_foot");
  read_pelvis(r, j["pelvis"], p + "/pelvis", k);
  read_torso(r, j["torso"], p + "/torso", k);
  k.left_arm = read_arm(r, j["left_arm"], p + "/left_arm");
  k.right_arm = read_arm(r, j["right_arm"], p + "/right_arm");
  return k;
}

// The times and holds the timeline needs (timeline.h): from 0, increasing, rests not overlapping.
void check_timing(const Reader& r, const std::vector<DemoKeyPose>& keys) {
  const auto at = [](size_t k, const char* field) {
    return "/keys/" + std::to_string(k) + "/" + field;
  };
  if (keys.front().time != 0.0) r.fail(at(0, "time"), "the first key's time must be 0");
  const size_t last = keys.size() - 1;
  for (size_t k = 1; k < keys.size(); ++k)
    if (!(keys[k].time > keys[k - 1].time))
      r.fail(at(k, "time"), "times must increase (key " + std::to_string(k) +
                                " is not later than key " + std::to_string(k - 1) + ")");
  if (keys[last].time > kMaxDemoChoreographySeconds)
    r.fail(at(last, "time"), "the choreography may last at most " +
                                 std::to_string(static_cast<int>(kMaxDemoChoreographySeconds)) +
                                 " s");
  for (size_t k = 0; k < last; ++k) {
    const double leaves = k == 0 ? keys[k].hold : keys[k].time + 0.5 * keys[k].hold;
    const double arrives = k + 1 == last ? keys[last].time - keys[last].hold
                                         : keys[k + 1].time - 0.5 * keys[k + 1].hold;
    if (!(leaves < arrives))
      r.fail(at(k + 1, "hold"), "the holds of keys " + std::to_string(k) + " and " +
                                    std::to_string(k + 1) + " overlap (no time left to move)");
  }
}

std::vector<DemoKeyPose> read_choreography(const Reader& r, const Json& j) {
  r.object(j, "", {"format", "version", "keys"}, {"about"});
  if (r.text(j, "", "format") != kFormat)
    r.fail("/format", "format must be \"" + std::string(kFormat) + "\"");
  if (!j["version"].is_number_integer() || j["version"].get<int>() != kVersion)
    r.fail("/version",
           "unsupported version (this kosei reads version " + std::to_string(kVersion) + ")");
  if (j.contains("about")) r.text(j, "", "about");
  const Json& keys = j["keys"];
  if (!keys.is_array()) r.fail("/keys", "'/keys' must be an array");
  if (keys.size() < 2) r.fail("/keys", "a choreography needs at least two keys");
  std::vector<DemoKeyPose> out;
  for (size_t k = 0; k < keys.size(); ++k)
    out.push_back(read_key(r, keys[k], "/keys/" + std::to_string(k)));
  check_timing(r, out);
  return out;
}

}  // namespace

Result<std::vector<DemoKeyPose>> parse_demo_choreography(std::string_view text,
                                                         const std::string& file) {
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    return Error{file, json_line_at(text, e.byte), "invalid JSON: " + json_error_message(e.what())};
  }
  try {
    return read_choreography(Reader(file, json_value_lines(text)), j);
  } catch (const ReadError& e) {
    return e.error;
  }
}

Result<std::vector<DemoKeyPose>> read_demo_choreography(const std::string& path) {
  const Result<std::string> text = read_text_file(path, size_t{16} << 20);
  if (!text) return text.error();
  return parse_demo_choreography(*text, path);
}

}  // namespace kosei

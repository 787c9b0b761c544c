#include "app/script/script.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/analysis/analysis.h"
#include "core/base/file_io.h"
#include "core/model/body_map.h"
#include "core/synthesis/blend_ratios.h"

namespace kosei {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Argument kinds, one character each in CommandSpec::args:
//   P one or more paths    F one path          I index >= 0        N count >= 1
//   L optional LIST >= 0   b on|off            a ASPECT            e effector name or per_part
//   g N >= 1 or auto       v side_by_side|overlay
//   r a ratio within [kMinBlendWeight, kMaxBlendWeight]   x a number within [lo, hi]
struct CommandSpec {
  const char* name;
  ScriptOp op;
  const char* args;
  const char* usage;
  double lo = -kInf, hi = kInf;  // bounds of an 'x' argument
};

const CommandSpec kCommands[] = {
    {"load", ScriptOp::Load, "P", "load FILE..."},
    {"add", ScriptOp::Add, "P", "add FILE..."},
    {"session", ScriptOp::Session, "F", "session FILE"},
    {"mirror", ScriptOp::Mirror, "Ib", "mirror I on|off"},
    {"option effector", ScriptOp::OptionEffector, "e", "option effector NAME|per_part"},
    {"option alpha", ScriptOp::OptionAlpha, "x", "option alpha X", 0.0, 0.99},
    {"option beta", ScriptOp::OptionBeta, "x", "option beta X", 0.0, kInf},
    {"option gaussians", ScriptOp::OptionGaussians, "g", "option gaussians N|auto"},
    {"option smoothing_ms", ScriptOp::OptionSmoothing, "x", "option smoothing_ms X", 0.0, kInf},
    {"option reference", ScriptOp::OptionReference, "I", "option reference I"},
    {"wait", ScriptOp::Wait, "", "wait"},
    {"set", ScriptOp::Set, "aIrL", "set ASPECT ENTRY VALUE [LIST]"},
    {"master", ScriptOp::Master, "ar", "master ASPECT VALUE"},
    {"gain", ScriptOp::Gain, "x", "gain VALUE", kMinStyleGain, kMaxStyleGain},
    {"reset", ScriptOp::Reset, "", "reset"},
    {"undo", ScriptOp::Undo, "", "undo"},
    {"redo", ScriptOp::Redo, "", "redo"},
    {"seek", ScriptOp::Seek, "x", "seek SECONDS", 0.0, kInf},
    {"frame", ScriptOp::Frame, "I", "frame N"},
    {"play", ScriptOp::Play, "", "play"},
    {"pause", ScriptOp::Pause, "", "pause"},
    {"speed", ScriptOp::Speed, "x", "speed X", 0.05, 4.0},
    {"view", ScriptOp::View, "v", "view side_by_side|overlay"},
    {"ghost", ScriptOp::Ghost, "b", "ghost on|off"},
    {"blend", ScriptOp::Blend, "b", "blend on|off"},
    {"aligned", ScriptOp::Aligned, "b", "aligned on|off"},
    {"graphs", ScriptOp::Graphs, "b", "graphs on|off"},
    {"panel", ScriptOp::Panel, "b", "panel on|off"},
    {"sliders", ScriptOp::Sliders, "b", "sliders on|off"},
    {"follow", ScriptOp::Follow, "b", "follow on|off"},
    {"help", ScriptOp::Help, "b", "help on|off"},
    {"files", ScriptOp::Files, "b", "files on|off"},
    {"contacts", ScriptOp::Contacts, "b", "contacts on|off"},
    {"contact_cleanup", ScriptOp::ContactCleanup, "b", "contact_cleanup on|off"},
    {"frame_all", ScriptOp::FrameAll, "", "frame_all"},
    {"render", ScriptOp::Render, "N", "render N"},
    {"screenshot", ScriptOp::Screenshot, "F", "screenshot FILE"},
    {"export", ScriptOp::Export, "F", "export FILE"},
    {"save_session", ScriptOp::SaveSession, "F", "save_session FILE"},
    {"save_graphs", ScriptOp::SaveGraphs, "F", "save_graphs FILE"},
    {"expect_ready", ScriptOp::ExpectReady, "", "expect_ready"},
    {"measure_slider", ScriptOp::MeasureSlider, "aIrrNL",
     "measure_slider ASPECT ENTRY FROM TO STEPS [LIST]"},
};

const CommandSpec* find_command(const std::string& name) {
  for (const CommandSpec& spec : kCommands)
    if (name == spec.name) return &spec;
  return nullptr;
}

// Splits a line into arguments: whitespace separates, double quotes group (and are removed), a
// `#` outside quotes ends the line. Returns false on an unterminated quote.
bool split_line(const std::string& line, std::vector<std::string>& out) {
  size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      break;
    } else if (c == '"') {
      const size_t end = line.find('"', i + 1);
      if (end == std::string::npos) return false;
      out.push_back(line.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      size_t end = i;
      while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r' &&
             line[end] != '#' && line[end] != '"')
        ++end;
      out.push_back(line.substr(i, end - i));
      i = end;
    }
  }
  return true;
}

bool parse_int(const std::string& text, int& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && ptr == end;
}

bool parse_number(const std::string& text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && ptr == end && std::isfinite(out);
}

std::string format_number(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

// Parses the arguments of one command into `command` following its spec.
class ArgumentParser {
 public:
  ArgumentParser(const CommandSpec& spec, ScriptCommand& command, const std::string& directory)
      : spec_(spec), command_(command), directory_(directory) {}

  // Empty on success, else the message.
  std::string parse(const std::vector<std::string>& args) {
    if (std::string count = check_count(args.size()); !count.empty()) return count;
    size_t next = 0;
    for (const char* kind = spec_.args; *kind; ++kind) {
      if (*kind == 'P') {
        while (next < args.size()) command_.paths.push_back(resolve(args[next++]));
      } else if (*kind == 'L' && next >= args.size()) {
        command_.ints.push_back(0);
      } else if (std::string error = parse_one(*kind, args[next++]); !error.empty()) {
        return error;
      }
    }
    return "";
  }

 private:
  std::string check_count(size_t given) const {
    size_t required = 0, optional = 0;
    bool variadic = false;
    for (const char* kind = spec_.args; *kind; ++kind) {
      if (*kind == 'L')
        ++optional;
      else
        ++required;
      if (*kind == 'P') variadic = true;
    }
    if (given >= required && (variadic || given <= required + optional)) return "";
    return "wrong number of arguments (" + std::to_string(given) + "), usage: " + spec_.usage;
  }

  std::string resolve(const std::string& path) const {
    const std::filesystem::path p(path);
    if (p.is_absolute() || directory_.empty()) return path;
    return (std::filesystem::path(directory_) / p).string();
  }

  std::string parse_one(char kind, const std::string& arg) {
    switch (kind) {
      case 'F':
        command_.paths.push_back(resolve(arg));
        return "";
      case 'I':
      case 'L':
        return parse_count(arg, 0);
      case 'N':
        return parse_count(arg, 1);
      case 'b':
        return parse_choice(arg, "on", "off");
      case 'v':
        return parse_choice(arg, "side_by_side", "overlay");
      case 'a':
        return parse_aspect_arg(arg);
      case 'e':
        return parse_effector(arg);
      case 'g':
        if (arg == "auto") {
          command_.ints.push_back(0);
          return "";
        }
        return parse_count(arg, 1, " or 'auto'");
      case 'r':
        return parse_bounded(arg, kMinBlendWeight, kMaxBlendWeight);
      default:
        return parse_bounded(arg, spec_.lo, spec_.hi);
    }
  }

  std::string parse_count(const std::string& arg, int minimum, const char* alternative = "") {
    int value = 0;
    if (!parse_int(arg, value) || value < minimum)
      return std::string("expected an integer >= ") + std::to_string(minimum) + alternative +
             ", got '" + arg + "'";
    command_.ints.push_back(value);
    return "";
  }

  std::string parse_bounded(const std::string& arg, double lo, double hi) {
    double value = 0.0;
    if (!parse_number(arg, value)) return "expected a number, got '" + arg + "'";
    if (value < lo || value > hi)
      return "value " + arg + " is outside [" + format_number(lo) + ", " + format_number(hi) + "]";
    command_.numbers.push_back(value);
    return "";
  }

  std::string parse_choice(const std::string& arg, const char* yes, const char* no) {
    if (arg != yes && arg != no)
      return std::string("expected ") + yes + " or " + no + ", got '" + arg + "'";
    command_.flag = arg == yes;
    return "";
  }

  std::string parse_aspect_arg(const std::string& arg) {
    if (parse_aspect(arg, command_.aspect)) return "";
    return "unknown aspect '" + arg + "' (expected stop_time, stop_pose or style)";
  }

  std::string parse_effector(const std::string& arg) {
    if (arg == "per_part") {
      command_.ints.push_back(-1);
      return "";
    }
    BodyPart part{};
    if (parse_body_part(arg, part)) {
      for (BodyPart limb : kLimbParts) {
        if (limb == part) {
          command_.ints.push_back(static_cast<int>(part));
          return "";
        }
      }
    }
    return "unknown effector '" + arg +
           "' (expected left_hand, right_hand, left_foot, right_foot or per_part)";
  }

  const CommandSpec& spec_;
  ScriptCommand& command_;
  const std::string& directory_;
};

// Parses one non-empty line's words into a command.
Result<ScriptCommand> parse_command(std::vector<std::string> words, const std::string& file,
                                    int line, const std::string& directory) {
  ScriptCommand command;
  command.file = file;
  command.line = line;
  const auto error = [&](const std::string& message) { return Error{file, line, message}; };
  size_t first_arg = 1;
  std::string name = words[0];
  if (name == "option") {
    if (words.size() < 2)
      return error(
          "option needs a name: effector, alpha, beta, gaussians, smoothing_ms or reference");
    name += " " + words[1];
    first_arg = 2;
  }
  const CommandSpec* spec = find_command(name);
  if (!spec) return error("unknown command '" + name + "'");
  command.op = spec->op;
  command.name = name;
  const std::vector<std::string> args(words.begin() + static_cast<std::ptrdiff_t>(first_arg),
                                      words.end());
  if (std::string message = ArgumentParser(*spec, command, directory).parse(args); !message.empty())
    return error(name + ": " + message);
  return command;
}

}  // namespace

Result<Script> parse_script(const std::string& text, const std::string& file) {
  Script script;
  script.file = file;
  const std::string directory = std::filesystem::path(file).parent_path().string();
  size_t start = 0;
  for (int line = 1; start <= text.size(); ++line) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::vector<std::string> words;
    if (!split_line(text.substr(start, end - start), words))
      return Error{file, line, "unterminated double quote"};
    start = end + 1;
    if (words.empty()) continue;
    Result<ScriptCommand> command = parse_command(std::move(words), file, line, directory);
    if (!command) return command.error();
    script.commands.push_back(std::move(command).value());
  }
  return script;
}

Result<Script> load_script(const std::string& path) {
  Result<std::string> text = read_text_file(path, size_t{1} << 24);
  if (!text) return text.error();
  return parse_script(*text, path);
}

std::string script_message(const ScriptCommand& command, const std::string& message) {
  return Error{command.file, command.line, message}.what();
}

}  // namespace kosei

#include "app/editor/options.h"

#include <charconv>

namespace kosei {

namespace {

Error option_error(const std::string& message) {
  return Error{"", 0, "kosei: " + message};
}

bool parse_int(const std::string& text, int& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && ptr == end;
}

// Parses "WxH" with both sides in [16, 8192].
bool parse_size(const std::string& text, int& width, int& height) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  if (!parse_int(text.substr(0, x), width) || !parse_int(text.substr(x + 1), height)) return false;
  return width >= 16 && height >= 16 && width <= 8192 && height <= 8192;
}

// Checks the combination of options once all are read.
Result<Options> validate(Options options) {
  const int performer_count = options.files.empty() ? 2 : static_cast<int>(options.files.size());
  for (int index : options.mirror) {
    if (index < 0 || index >= performer_count)
      return option_error("--mirror " + std::to_string(index) + " names no performer (" +
                          std::to_string(performer_count) + " loaded, indices start at 0)");
  }
  if (!options.script_file.empty()) {
    if (!options.headless) return option_error("--script needs --headless");
    if (options.frames <= 0) options.frames = 1;
    Result<Script> script = load_script(options.script_file);
    if (!script) return script.error();
    options.script = std::move(script).value();
  }
  if (options.headless && (options.screenshot.empty() || options.frames <= 0))
    return option_error("--headless needs --frames N and --screenshot OUT.png");
  return options;
}

}  // namespace

const char* usage_text() {
  return "usage: kosei [options] [FILE.bvh ...]\n"
         "Shows motion files side by side (the built-in demo pair when no file is given).\n"
         "options:\n"
         "  --mirror I          mirror performer I left/right (0 = first file); repeatable\n"
         "  --paused            start with playback paused\n"
         "  --size WxH          window or screenshot size in pixels (default 1280x720)\n"
         "  --frames N          render N frames, then exit (playback advances one frame each)\n"
         "  --screenshot F.png  write the last rendered frame to F.png\n"
         "  --headless          render offscreen without a window or X server (EGL);\n"
         "                      needs --frames and --screenshot\n"
         "  --script FILE       with --headless: run the commands in FILE after the first frame\n"
         "                      (and the analysis) and before the --frames N frames (default 1);\n"
         "                      a failing command is reported as FILE:LINE: message and makes\n"
         "                      kosei exit 1 after writing the screenshot\n"
         "  --print-assets      print the assets folder, theme and icon the viewer uses, and\n"
         "                      exit (looked up in $KOSEI_ASSETS, PREFIX/share/kosei, the\n"
         "                      source tree)\n"
         "  -h, --help          show this help\n"
         "mouse: left drag orbits, middle or shift+left drag pans, wheel zooms.\n"
         "keys: Space play/pause, Left/Right step one frame, Home go to the start,\n"
         "      Tab show/hide the scene panel, G show/hide the analysis graphs.\n"
         "script commands (one per line, # comments, \"quoted paths\", paths relative to the\n"
         "script; ASPECT is stop_time, stop_pose or style; ENTRY a boundary or segment from 0;\n"
         "LIST 0 = body, 1.. = limbs; VALUE is performer 0's weight in [-1, 2]):\n"
         "  load FILE...   add FILE...   session FILE   mirror I on|off\n"
         "  option effector NAME|per_part   option alpha X   option beta X\n"
         "  option gaussians N|auto   option smoothing_ms X   option reference I\n"
         "  wait            wait for the analysis (fails when it failed)\n"
         "  set ASPECT ENTRY VALUE [LIST]   master ASPECT VALUE   gain VALUE (0..3)\n"
         "  reset   undo   redo   (blend edits, undoable like the sliders)\n"
         "  seek SECONDS   frame N   play   pause   speed X (0.05..4)\n"
         "  view side_by_side|overlay   frame_all (fit the camera)\n"
         "  ghost|blend|aligned|graphs|panel|sliders|follow|help|files|contacts on|off\n"
         "  contact_cleanup on|off   pin the blend's feet during ground contacts (default on)\n"
         "  render N        render N frames, playback advancing one frame each\n"
         "  screenshot FILE.png   export FILE.gltf|.glb|.bvh   save_session FILE.json\n"
         "  save_graphs FILE.svg|.png   expect_ready (fails unless the blend is ready)\n"
         "  measure_slider ASPECT ENTRY FROM TO STEPS [LIST]   time slider to re-rendered frame\n";
}

Result<Options> parse_options(const std::vector<std::string>& args) {
  Options options;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const auto value = [&](const char* what) -> Result<std::string> {
      if (i + 1 >= args.size()) return option_error(arg + " needs " + what);
      return args[++i];
    };
    if (arg == "--print-assets") {
      options.print_assets = true;
    } else if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--headless") {
      options.headless = true;
    } else if (arg == "--paused") {
      options.paused = true;
    } else if (arg == "--frames") {
      auto v = value("a frame count");
      if (!v) return v.error();
      if (!parse_int(*v, options.frames) || options.frames <= 0)
        return option_error("--frames needs a positive integer, got '" + *v + "'");
    } else if (arg == "--mirror") {
      auto v = value("a performer index");
      if (!v) return v.error();
      int index = 0;
      if (!parse_int(*v, index)) return option_error("--mirror needs an index, got '" + *v + "'");
      options.mirror.push_back(index);
    } else if (arg == "--screenshot") {
      auto v = value("an output path");
      if (!v) return v.error();
      options.screenshot = *v;
    } else if (arg == "--script") {
      auto v = value("a script file");
      if (!v) return v.error();
      options.script_file = *v;
    } else if (arg == "--size") {
      auto v = value("a size WxH");
      if (!v) return v.error();
      if (!parse_size(*v, options.width, options.height))
        return option_error("--size needs WxH with both between 16 and 8192, got '" + *v + "'");
    } else if (arg.size() > 1 && arg[0] == '-') {
      return option_error("unknown option '" + arg + "'");
    } else {
      options.files.push_back(arg);
    }
  }
  if (options.help || options.print_assets) return options;
  return validate(std::move(options));
}

}  // namespace kosei

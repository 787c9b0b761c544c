// Scripts for `kosei --headless --script FILE`: the actions a user takes in the editor (load
// files, move a blend slider, seek, play, take screenshots), one command per line, parsed here
// into commands that app/editor/script_runner.h executes against the AppState with the same
// functions the UI calls. No GL, no ImGui.
//
// Syntax: one command per line; arguments separated by spaces or tabs; a `#` outside double
// quotes starts a comment; blank lines are ignored; a path may be double-quoted ("my file.bvh",
// no escapes). Relative paths are taken from the script file's directory.
//
// Commands (ASPECT: stop_time | stop_pose | style; LIST: 0 = the body's boundary list, 1.. = the
// limbs' in per-part mode; ENTRY: a 0-based boundary (stop time/pose: 0 = the start) or segment
// (style) index, where the blend panel numbers segments from 1; a ratio VALUE is performer 0's
// weight, within the extrapolating slider's [-1, 2]):
//   load FILE...                 replace the performers with these motion files
//   add FILE...                  append these motion files as performers
//   session FILE                 load a session file (inputs, options, mirroring, ratios)
//   mirror I on|off              mirror performer I left/right
//   option effector NAME|per_part  left_hand, right_hand, left_foot, right_foot, or every limb
//   option alpha X               DTW diagonal discount, 0 <= X <= 1
//   option beta X                DTW sharpness, X >= 0
//   option gaussians N|auto      mixture components (auto: chosen by BIC)
//   option smoothing_ms X        velocity smoothing sigma in milliseconds, X >= 0
//   option reference I           the reference performer
//   wait                         block until the analysis is finished and shown; fails when the
//                                analysis failed
//   set ASPECT ENTRY VALUE [LIST]  one slider (undoable; LIST defaults to 0)
//   master ASPECT VALUE          every entry of the aspect in every list (undoable)
//   gain VALUE                   the style gain, 0 <= VALUE <= 3 (undoable)
//   reset                        even ratios (undoable)
//   undo | redo                  the ratio history; fails when there is nothing to undo/redo
//   seek SECONDS                 playback time (does not change play/pause)
//   frame N                      playback time of timeline frame N (0-based)
//   play | pause                 start or stop playback
//   speed X                      playback rate, 0.05 <= X <= 4
//   view side_by_side|overlay    performers in lanes or overlaid
//   ghost|blend|aligned|graphs|panel|sliders|follow|help|files|contacts on|off  the blend's
//                                ghost, the blend actor, the originals following the blend's
//                                clock, the analysis graphs, the scene panel, the blend sliders'
//                                panel, the camera following the actors, the help window, the
//                                file window, the ground contacts (floor markers, timeline bars)
//   contact_cleanup on|off       the blend's foot clean-up (on by default): the blend shown and
//                                exported has its feet pinned during ground contacts
//   frame_all                    fit the camera to the actors in the view the panels leave (it
//                                turns follow on when they travel), at the next frame
//   render N                     render N frames, playback advancing one frame each
//   screenshot FILE              the current frame as PNG
//   export FILE                  the blend as .gltf, .glb or .bvh
//   save_session FILE            a session file (.json)
//   save_graphs FILE             the analysis graphs as .svg, or .png (cropped from the frame)
//   expect_ready                 fails unless the blend is ready (an analysis was adopted)
//   measure_slider ASPECT ENTRY FROM TO STEPS [LIST]  moves one slider from FROM to TO in STEPS
//                                steps, one rendered frame each, and prints the latency from the
//                                ratio change to the finished frame (median, p99, max) and the
//                                median re-synthesis time
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/synthesis/ratio_edit.h"

namespace kosei {

enum class ScriptOp {
  Load,
  Add,
  Session,
  Mirror,
  OptionEffector,
  OptionAlpha,
  OptionBeta,
  OptionGaussians,
  OptionSmoothing,
  OptionReference,
  Wait,
  Set,
  Master,
  Gain,
  Reset,
  Undo,
  Redo,
  Seek,
  Frame,
  Play,
  Pause,
  Speed,
  View,
  Ghost,
  Blend,
  Aligned,
  Graphs,
  Panel,
  Sliders,
  Follow,
  Help,
  Files,
  Contacts,
  ContactCleanup,
  FrameAll,
  Render,
  Screenshot,
  Export,
  SaveSession,
  SaveGraphs,
  ExpectReady,
  MeasureSlider
};

// One parsed command. Which fields are set depends on `op` (script.cpp's table):
//   paths    the FILE arguments (resolved against the script's directory)
//   ints     in order: I, N, ENTRY, STEPS, LIST (LIST filled in with 0 when omitted); for
//            OptionEffector the BodyPart (-1 = per_part), for OptionGaussians N (0 = auto)
//   numbers  in order: X, VALUE, SECONDS, FROM, TO
//   flag     on|off, and for View side_by_side (true) or overlay (false)
struct ScriptCommand {
  ScriptOp op = ScriptOp::Wait;
  std::string name;  // the command as written ("set", "option alpha"), for messages
  std::vector<std::string> paths;
  std::vector<int> ints;
  std::vector<double> numbers;
  Aspect aspect = Aspect::Style;
  bool flag = false;
  std::string file;  // the script file, for "FILE:LINE: message"
  int line = 0;      // 1-based
};

// A parsed script.
struct Script {
  std::string file;
  std::vector<ScriptCommand> commands;
};

// Parses script `text` read from `file` (whose directory relative paths are resolved against).
// Errors are "FILE:LINE: message": unknown command, wrong argument count (with the command's
// usage), a bad number or index, a value out of range, an unknown aspect, on|off expected, an
// unterminated quote.
Result<Script> parse_script(const std::string& text, const std::string& file);

// Reads and parses the script file `path`. Errors: the file's read error, or parse_script's.
Result<Script> load_script(const std::string& path);

// "FILE:LINE: message" for `command`.
std::string script_message(const ScriptCommand& command, const std::string& message);

}  // namespace kosei

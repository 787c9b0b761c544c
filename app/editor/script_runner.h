// Executing a parsed script (app/script/script.h) against the app state with the functions the UI
// uses: the blend edits go through BlendEditor (checkpoint, set_ratios, undo, redo) and
// ratio_edit.h, file actions through AppState::requests and carry_out_file_requests()
// (app_commands.h), view and playback commands set the same fields the panels set. What needs a GL
// frame (rendering, screenshots, waiting for the analysis) is asked of a ScriptHost, so that tests
// can run scripts without a GL context.
#pragma once

#include <ostream>

#include "app/editor/app_state.h"
#include "app/script/script.h"
#include "core/base/result.h"

namespace kosei {

// What a script needs from the render loop.
class ScriptHost {
 public:
  virtual ~ScriptHost() = default;
  // Blocks until the analysis runner is idle (starting an analysis of changed inputs first) and
  // publishes its result into `state`, adopting a finished analysis into state.blend.
  virtual void wait_for_analysis(AppState& state) = 0;
  // Renders one frame, first advancing playback by one timeline frame when `advance`; carries out
  // pending requests the way the viewer does each frame, including requests.screenshot and a
  // .png requests.save_graphs (read back after the frame; the outcome is a Notice). Returns the
  // frame's milliseconds from its start to the finished GPU work.
  virtual double render_frame(AppState& state, bool advance) = 0;
};

// Runs `command`. A failure returns "FILE:LINE: message" (the command's line), e.g. a blend edit
// before the blend is ready, an entry, list or performer index out of range, nothing to undo, a
// seek past the end, a file request that ended in an error Notice, a failed analysis (wait).
// measure_slider writes its report line to `log`.
Status run_command(const ScriptCommand& command, AppState& state, ScriptHost& host,
                   std::ostream& log);

// Runs every command of `script` in order and stops at the first failure, returning it.
Status run_script(const Script& script, AppState& state, ScriptHost& host, std::ostream& log);

}  // namespace kosei

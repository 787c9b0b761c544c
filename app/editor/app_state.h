// The viewer's state as plain structs: what is loaded, how it is laid out, playback, view options
// and the camera. The UI edits these; scene.cpp and playback.cpp compute from them.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/editor/blend_editor.h"
#include "app/editor/display_units.h"
#include "app/editor/file_window.h"
#include "core/analysis/dtw.h"
#include "core/model/motion.h"
#include "core/synthesis/ratio_edit.h"
#include "render/camera.h"

namespace kosei {

struct Analysis;  // core/analysis/analysis.h

struct Performer {
  std::string name;             // shown in the UI and above the performer's head
  std::string source;           // the file it came from, or "built-in demo"
  Motion original;              // as loaded
  Motion motion;                // what is shown: `original`, or its mirror image when `mirrored`
  bool mirrored = false;        // requested by the user
  bool shown_mirrored = false;  // what `motion` currently holds
  double height = 0.0;          // standing height in file units (core's skeleton_height)
  double stature = 0.0;         // vertical extent of the first frame, file units (shown in the UI)
  LengthUnit unit{"m", 1.0};    // the file's unit, guessed from the height; display is metres
  glm::vec3 colour{1.0f};       // sRGB
  bool visible = true;
  // Placement in display space after scaling to metres: a turn about the vertical axis (walkers
  // are turned to walk the same way when side by side), then a translation into the lane.
  float yaw = 0.0f;
  glm::vec3 offset{0.0f};
  std::vector<int> trail_joints;  // joints whose recent path is drawn (hands, feet)
  int head_joint = -1;            // drawn as a sphere (-1 when the body map has no head)
};

struct Playback {
  double time = 0.0;  // seconds from the start of the timeline
  bool playing = true;
  bool loop = true;
  float speed = 1.0f;  // playback rate multiplier (> 0)
};

// Where the fixed panels sit, in ImGui pixels (assets/ui/theme.json "layout"; app/ui/theme.h):
// the gap around panels, the scene panel's width on the left and the transport bar's height
// along the bottom.
struct PanelLayout {
  float margin = 12.0f;
  float panel_width = 330.0f;
  float transport_height = 64.0f;
};

struct ViewOptions {
  PanelLayout layout;
  bool show_panel = true;    // the scene panel on the left (Tab toggles)
  bool side_by_side = true;  // each performer in its own lane along X; else overlaid
  bool show_floor = true;
  bool show_shadows = true;
  bool show_trails = true;
  bool show_contacts = true;  // markers under planted feet (actor_contacts.h)
  bool show_labels = true;
  bool show_graphs = true;       // the analysis graphs along the bottom (G toggles)
  bool follow = false;           // the camera target moves with the performers (long walks)
  bool show_blend = true;        // the blend as an actor of its own (when an analysis is adopted)
  bool show_ghost = false;       // the blend's basic motion, translucent, over the blend (figure 9)
  bool show_blend_panel = true;  // the blend sliders on the right (B toggles)
  bool show_files = false;       // the file window (Ctrl+O)
  bool show_help = false;        // the shortcuts window (F1)
  // The originals follow the blend through the alignment (the blend's clock); else every actor
  // plays its own frames at its own rate.
  bool aligned = true;
  float trail_seconds = 0.8f;
  float bone_thickness = 1.0f;  // multiplier on the default bone radius
};

// Things the UI (or a script) asks for that the app carries out after the UI pass
// (app_commands.h). Empty strings and lists ask for nothing.
struct Requests {
  bool frame_camera = true;             // fit the camera to all performers (set at start)
  bool relayout = true;                 // recompute lanes (after toggling side-by-side or a unit)
  bool remirror = false;                // recompute shown motions after a mirror checkbox changed
  std::vector<std::string> open_files;  // replace the performers with these motion files
  std::vector<std::string> add_files;   // append these motion files as performers
  std::string export_blend;             // write the blend (.gltf, .glb or .bvh)
  std::string save_session;             // write a session file (.json)
  std::string load_session;             // read a session file and load what it names
  std::string screenshot;               // PNG of the whole window after this frame
  std::string save_graphs;              // the analysis graphs as .svg or .png
};

// A message for the user, shown in the UI until dismissed (errors: a bad file, a failed export;
// information: "wrote blend.glb").
struct Notice {
  std::string text;
  bool error = true;
  double shown_at = -1.0;  // UI time when first shown (information notices expire), -1 = not yet
};

// The analysis options the user edits (the rest of core's AnalysisOptions keep their defaults).
// Mirroring comes from each Performer's `mirrored`; the analysis reads the originals.
struct AnalysisSettings {
  int effector = 3;                 // BodyPart (default LeftHand, the paper's choice)
  double alpha = 0.5;               // DTW diagonal discount
  double beta = kDtwDefaultBeta;    // DTW sharpness
  int gaussians = 0;                // number of Gaussians, 0 = automatic (BIC)
  double smoothing_s = 1.0 / 60.0;  // velocity smoothing sigma in seconds
  int reference = 0;                // reference performer
  // Per-part mode: align on all four limbs, segment each from its own effector (`effector` is
  // then ignored); the blend then has sliders per limb.
  bool per_part = false;
  bool operator==(const AnalysisSettings&) const = default;
};

// What the analysis runner reports to the UI.
struct AnalysisStatus {
  bool running = false;
  double progress = 0.0;              // of the running analysis, 0..1
  double elapsed_s = 0.0;             // of the running analysis, or of the last finished one
  std::string error;                  // the last run's error ("" = none)
  std::vector<std::string> warnings;  // the last finished analysis's warnings
};

// The analysis shown in the graphs: the latest finished result (null until the first finishes)
// and the UI's hover state.
struct AnalysisView {
  AnalysisSettings settings;
  AnalysisStatus status;
  std::shared_ptr<const Analysis> result;
  bool editing = false;      // an option is being dragged: the runner waits for the release
  int hovered_segment = -1;  // segment index under the mouse in a graph, -1 = none
};

struct FrameStats {
  double frame_ms = 0.0;  // smoothed CPU time of one rendered frame
  int rendered = 0;       // frames rendered so far
};

// What the blend sliders show and allow.
struct BlendEditView {
  int list = 0;              // the boundary list whose sliders are shown (ratio_edit.h)
  bool extrapolate = false;  // sliders reach [kMinBlendWeight, kMaxBlendWeight], else [0, 1]
  // Ratios to adopt with the next analysis (a loaded session), instead of keeping the current.
  std::optional<BlendRatios> pending;
  std::string error;  // the last failed synthesis
};

struct AppState {
  std::vector<Performer> performers;
  std::vector<std::string> errors;  // load errors, shown in the UI
  std::vector<Notice> notices;      // messages shown until dismissed
  // An autosave left by a crashed kosei (autosave.h), offered for restoring ("" = none), and the
  // one being restored (removed once its session loaded).
  std::string restore_offer;
  std::string restoring;
  Playback playback;
  ViewOptions view;
  OrbitCamera camera;
  glm::vec3 follow_anchor{0.0f};  // performers' centre when the camera last followed them
  Requests requests;
  AnalysisView analysis;
  BlendEditor blend;
  BlendEditView blend_view;
  // The blend and its basic motion as actors (actors.h keeps them in step with `blend`).
  Performer blend_actor;
  Performer ghost_actor;
  long blend_actor_revision = -1;  // the blend revision the actors show
  FileWindowState files;           // the file window's folder, selection and recent list
  FrameStats stats;
};

}  // namespace kosei

// The viewer's state as plain structs: what is loaded, how it is laid out, playback, view options
// and the camera. The UI edits these; scene.cpp and playback.cpp compute from them.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "app/display_units.h"
#include "core/motion.h"
#include "render/camera.h"

namespace kosei {

struct Analysis;  // core/analysis.h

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

struct ViewOptions {
  bool show_panel = true;    // the scene panel on the left (Tab toggles)
  bool side_by_side = true;  // each performer in its own lane along X; else original placement
  bool show_floor = true;
  bool show_shadows = true;
  bool show_trails = true;
  bool show_labels = true;
  bool show_graphs = true;  // the analysis graphs along the bottom (G toggles)
  bool follow = false;      // the camera target moves with the performers (long walks)
  float trail_seconds = 0.8f;
  float bone_thickness = 1.0f;  // multiplier on the default bone radius
};

// Things the UI asks for that the app carries out after the UI pass.
struct Requests {
  bool frame_camera = true;  // fit the camera to all performers (set at start)
  bool relayout = true;      // recompute lanes (after toggling side-by-side or a unit)
  bool remirror = false;     // recompute shown motions after a mirror checkbox changed
};

// The analysis options the user edits (the rest of core's AnalysisOptions keep their defaults).
// Mirroring comes from each Performer's `mirrored`; the analysis reads the originals.
struct AnalysisSettings {
  int effector = 3;                   // BodyPart (default LeftHand, the paper's choice)
  double alpha = 0.5;                 // DTW diagonal discount
  double beta = 1.0 / (0.15 * 0.15);  // DTW sharpness (core kDtwDefaultBeta)
  int gaussians = 0;                  // number of Gaussians, 0 = automatic (BIC)
  double smoothing_s = 1.0 / 60.0;    // velocity smoothing sigma in seconds
  int reference = 0;                  // reference performer
  bool operator==(const AnalysisSettings&) const = default;
};

// What the analysis runner reports to the UI.
struct AnalysisStatus {
  bool running = false;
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

struct AppState {
  std::vector<Performer> performers;
  std::vector<std::string> errors;  // load errors, shown in the UI
  Playback playback;
  ViewOptions view;
  OrbitCamera camera;
  glm::vec3 follow_anchor{0.0f};  // performers' centre when the camera last followed them
  Requests requests;
  AnalysisView analysis;
  FrameStats stats;
};

}  // namespace kosei

// Filling the app state with performers: the built-in demo pair or motion files, each with its
// colour, display unit, mirroring and trail joints. Load errors become messages, never crashes.
#pragma once

#include <string>
#include <vector>

#include "app/editor/app_state.h"
#include "app/editor/options.h"

namespace kosei {

// The colour of the performer at `index` (a palette that stays distinct on the dark theme).
glm::vec3 performer_colour(int index);

// A performer made from `motion`: height, unit, trail joints and head from its body map.
Performer make_performer(std::string name, std::string source, Motion motion, glm::vec3 colour);

// Appends a performer made from `motion` (height, unit, trail joints and colour computed here).
void add_performer(AppState& state, std::string name, std::string source, Motion motion);

// Appends the two performers of the built-in demo pair.
void load_demo_performers(AppState& state);

// Loads every file; each file that fails adds "PATH: message" to state.errors instead. Files whose
// index (0-based, in `files`) is listed in `mirror` are marked for mirroring.
void load_file_performers(AppState& state, const std::vector<std::string>& files,
                          const std::vector<int>& mirror);

// Loads what `options` asks for (its files, or the demo pair when none), marks the performers it
// names for mirroring and applies the mirroring, and sets the initial playback state.
void load_scene(AppState& state, const Options& options);

// Sets performer.motion to the original or its mirror image, following performer.mirrored
// (nothing to do when it already shows that).
void apply_mirroring(Performer& performer);

}  // namespace kosei

// Loading and saving motions by file extension, so the app, the CLI and the tests use one entry
// point. Supported: .bvh (core/formats/bvh.h), .gltf and .glb (core/formats/gltf_import.h,
// core/formats/gltf_export.h).
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/model/motion.h"

namespace kosei {

// Loads the motion in `path`, choosing the format from the extension (case-insensitive).
// Errors: "PATH: unsupported file type '.xyz' (expected .bvh, .gltf or .glb)" and the format's
// own errors.
Result<Motion> load_motion(const std::string& path);

// Saves `motion` to `path` (format from the extension), atomically; glTF output is in metres, with
// the unit of the motion guessed by gltf_units_to_metres(). Refuses to write over any of
// `inputs` (the files the motion was made from): "PATH: refusing to overwrite an input file".
Status save_motion(const Motion& motion, const std::string& path,
                   const std::vector<std::string>& inputs = {});

// Lower-case extension of `path` including the dot (".bvh"), or "" when there is none.
std::string file_extension(const std::string& path);

}  // namespace kosei

#include "core/formats/motion_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/base/file_io.h"
#include "core/formats/bvh.h"
#include "core/formats/gltf_export.h"
#include "core/formats/gltf_import.h"

namespace kosei {

std::string file_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Result<Motion> load_motion(const std::string& path) {
  const std::string ext = file_extension(path);
  if (ext == ".bvh") return load_bvh(path);
  if (ext == ".gltf" || ext == ".glb") return load_gltf(path);
  return Error{path, 0, "unsupported file type '" + ext + "' (expected .bvh, .gltf or .glb)"};
}

Status save_motion(const Motion& motion, const std::string& path,
                   const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs)
    if (same_file(in, path)) return Error{path, 0, "refusing to overwrite an input file"};
  const std::string ext = file_extension(path);
  if (ext == ".bvh") return save_bvh(motion, path);
  if (ext == ".gltf" || ext == ".glb") return save_gltf(motion, path);
  return Error{path, 0, "unsupported output type '" + ext + "' (expected .bvh, .gltf or .glb)"};
}

}  // namespace kosei

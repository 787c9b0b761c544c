// The GLSL sources of shaders/*.glsl, embedded into the binary at build time by
// render/embed_shaders.cmake, so the viewer does not depend on the source tree at run time.
#pragma once

#include <span>
#include <string_view>

namespace kosei {

struct EmbeddedShader {
  const char* name;    // file name inside shaders/, e.g. "skeleton.vert.glsl"
  const char* source;  // the file's text, NUL-terminated
};

// Every embedded shader, sorted by name. Defined in the generated embedded_shaders.cpp.
std::span<const EmbeddedShader> embedded_shaders();

// The source of the embedded shader called `name`, or nullptr when there is none.
const char* find_embedded_shader(std::string_view name);

}  // namespace kosei

#include "render/gl.h"

#include <cstdio>
#include <vector>

namespace kosei::gl {

std::string error_name(GLenum code) {
  switch (code) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      break;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "GL error 0x%04x", code);
  return buffer;
}

std::string check_error(const char* what) {
  std::string out;
  // A context that was lost keeps reporting errors; 16 distinct codes is more than GL defines.
  for (int i = 0; i < 16; ++i) {
    const GLenum code = glGetError();
    if (code == GL_NO_ERROR) break;
    out += out.empty() ? std::string(what) + ": " : std::string(", ");
    out += error_name(code);
  }
  return out;
}

std::string context_description() {
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s != nullptr ? s : "unknown");
  };
  return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

std::string shader_info_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::vector<char> log(static_cast<size_t>(length));
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return std::string(log.data());
}

std::string program_info_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::vector<char> log(static_cast<size_t>(length));
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return std::string(log.data());
}

}  // namespace kosei::gl

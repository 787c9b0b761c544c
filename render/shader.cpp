#include "render/shader.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/embedded_shaders.h"

namespace kosei {

const char* find_embedded_shader(std::string_view name) {
  for (const EmbeddedShader& shader : embedded_shaders())
    if (name == shader.name) return shader.source;
  return nullptr;
}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

void ShaderProgram::set(const char* name, float value) const {
  glUniform1f(glGetUniformLocation(id_, name), value);
}
void ShaderProgram::set(const char* name, int value) const {
  glUniform1i(glGetUniformLocation(id_, name), value);
}
void ShaderProgram::set(const char* name, const glm::vec2& value) const {
  glUniform2fv(glGetUniformLocation(id_, name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec3& value) const {
  glUniform3fv(glGetUniformLocation(id_, name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec4& value) const {
  glUniform4fv(glGetUniformLocation(id_, name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat4& value) const {
  glUniformMatrix4fv(glGetUniformLocation(id_, name), 1, GL_FALSE, glm::value_ptr(value));
}

namespace {

// Compiles one stage; on failure returns 0 and fills `log`.
GLuint compile_stage(GLenum stage, std::string_view source, std::string& log) {
  const GLuint shader = glCreateShader(stage);
  const GLchar* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  log = gl::shader_info_log(shader);
  glDeleteShader(shader);
  return 0;
}

Error shader_error(const std::string& name, const std::string& what, const std::string& log) {
  return Error{name, 0, what + (log.empty() ? std::string() : ":\n" + log)};
}

}  // namespace

Result<ShaderProgram> compile_program(const std::string& name, std::string_view vertex_source,
                                      std::string_view fragment_source) {
  std::string log;
  const GLuint vs = compile_stage(GL_VERTEX_SHADER, vertex_source, log);
  if (vs == 0) return shader_error(name, "vertex shader failed to compile", log);
  const GLuint fs = compile_stage(GL_FRAGMENT_SHADER, fragment_source, log);
  if (fs == 0) {
    glDeleteShader(vs);
    return shader_error(name, "fragment shader failed to compile", log);
  }
  ShaderProgram program(glCreateProgram());
  glAttachShader(program.id(), vs);
  glAttachShader(program.id(), fs);
  glLinkProgram(program.id());
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE)
    return shader_error(name, "program failed to link", gl::program_info_log(program.id()));
  if (std::string error = gl::check_error("compile_program"); !error.empty())
    return Error{name, 0, error};
  return program;
}

Result<ShaderProgram> embedded_program(const std::string& vertex_name,
                                       const std::string& fragment_name) {
  const char* vertex = find_embedded_shader(vertex_name);
  const char* fragment = find_embedded_shader(fragment_name);
  if (vertex == nullptr) return Error{vertex_name, 0, "shader is not embedded in this build"};
  if (fragment == nullptr) return Error{fragment_name, 0, "shader is not embedded in this build"};
  return compile_program("shaders/" + vertex_name + " + " + fragment_name, vertex, fragment);
}

}  // namespace kosei

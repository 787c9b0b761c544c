// Shader programs: compiling and linking GLSL with errors as values (the message carries the
// driver's info log), and setting uniforms by name.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "render/gl.h"

namespace kosei {

// Owns one linked GL program object. Move-only; the destructor deletes the program, so it must
// run while the context that created it is current (or after that context is gone, harmlessly).
class ShaderProgram {
 public:
  ShaderProgram() = default;
  explicit ShaderProgram(GLuint id) : id_(id) {}
  ShaderProgram(ShaderProgram&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  ~ShaderProgram();

  GLuint id() const { return id_; }
  bool valid() const { return id_ != 0; }
  void use() const { glUseProgram(id_); }

  // Uniform setters; the program must be in use. Names the linker removed are silently ignored.
  void set(const char* name, float value) const;
  void set(const char* name, int value) const;
  void set(const char* name, const glm::vec2& value) const;
  void set(const char* name, const glm::vec3& value) const;
  void set(const char* name, const glm::vec4& value) const;
  void set(const char* name, const glm::mat4& value) const;

 private:
  GLuint id_ = 0;
};

// Compiles and links a program from vertex and fragment source. `name` labels errors, which read
// "NAME: vertex shader failed to compile:\n<info log>" (or fragment / link).
Result<ShaderProgram> compile_program(const std::string& name, std::string_view vertex_source,
                                      std::string_view fragment_source);

// compile_program on two embedded shaders named by file, e.g. "skeleton.vert.glsl" and
// "skeleton.frag.glsl" (see render/embedded_shaders.h). Fails with a message when either is not
// embedded.
Result<ShaderProgram> embedded_program(const std::string& vertex_name,
                                       const std::string& fragment_name);

}  // namespace kosei

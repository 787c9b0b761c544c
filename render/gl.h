// OpenGL access for kosei_render. Core-profile 3.3 prototypes come straight from Mesa/GLVND's
// libOpenGL (GL_GLEXT_PROTOTYPES + glcorearb.h), so no loader is needed: every file that calls GL
// includes this header and nothing else GL-related. A context must be current before any call.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>

#include <string>

namespace kosei::gl {

// The symbolic name of a glGetError() code ("GL_INVALID_ENUM", ...), or "GL error 0x...".
std::string error_name(GLenum code);

// Drains every pending glGetError() code. Returns "" when there was none, otherwise
// "<what>: GL_INVALID_OPERATION, ..." naming each code once in the order reported.
std::string check_error(const char* what);

// "RENDERER, OpenGL VERSION" of the current context, for logs.
std::string context_description();

// The info log of a shader or program object (empty when the driver wrote none).
std::string shader_info_log(GLuint shader);
std::string program_info_log(GLuint program);

}  // namespace kosei::gl

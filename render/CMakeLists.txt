# kosei_render: OpenGL 3.3 core drawing. Knows no ImGui and no GLFW.
file(GLOB KOSEI_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# shaders/*.glsl are embedded as string literals into a generated source file.
file(GLOB KOSEI_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(KOSEI_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${KOSEI_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -DOUTPUT=${KOSEI_EMBEDDED_SHADERS} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${KOSEI_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/*.glsl"
  VERBATIM)

pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(kosei_render STATIC ${KOSEI_RENDER_SOURCES} ${KOSEI_EMBEDDED_SHADERS})
target_link_libraries(kosei_render PUBLIC kosei_core_model glm::glm OpenGL::OpenGL PRIVATE PkgConfig::STB)
add_dependencies(kosei_render check_layers)
kosei_warnings(kosei_render)

# kosei_render: OpenGL 3.3 core drawing. Knows no ImGui and no GLFW.
file(GLOB KOSEI_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kosei_render STATIC ${KOSEI_RENDER_SOURCES})
target_link_libraries(kosei_render PUBLIC kosei_core glm::glm OpenGL::OpenGL)
kosei_warnings(kosei_render)

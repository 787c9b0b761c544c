# kosei: the viewer/editor. Wires core, render, GLFW and Dear ImGui together.
file(GLOB KOSEI_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(kosei ${KOSEI_APP_SOURCES})
target_link_libraries(kosei PRIVATE kosei_core kosei_render glfw PkgConfig::IMGUI OpenGL::EGL)
kosei_warnings(kosei)

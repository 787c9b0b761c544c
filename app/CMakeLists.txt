# kosei: the viewer/editor. Wires core, render, GLFW and Dear ImGui together. Everything but main()
# is the kosei_app library, so that tests/app can test the editor's logic (blend editing, scripts,
# files) without a window.
file(GLOB KOSEI_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM KOSEI_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(kosei_app STATIC ${KOSEI_APP_SOURCES})
target_link_libraries(kosei_app PUBLIC kosei_core kosei_render glfw PkgConfig::IMGUI OpenGL::EGL)
kosei_warnings(kosei_app)

add_executable(kosei main.cpp)
target_link_libraries(kosei PRIVATE kosei_app)
kosei_warnings(kosei)

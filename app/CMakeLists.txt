# kosei: the viewer/editor. Wires core, render, GLFW and Dear ImGui together. Everything but main()
# is in the app layers, one static library per folder, lowest first (a layer includes and links
# only itself and layers before it; cmake/check_layers.cmake enforces it):
#
#   script -> editor -> scene -> ui -> platform
#
#   script    the headless viewer's script language (parsing; core only)
#   editor    the window-free model: no ImGui, no GL, so that tests/app test it without a window
#   scene     the 3D view drawn with render/ (no ImGui)
#   ui        the Dear ImGui context and panels
#   platform  GLFW window, EGL headless loop, captures, the frame loop
#
# kosei_app links every layer (for tests/app); the kosei executable is platform/main.cpp.

# kosei_app_layer(NAME SOURCES a.cpp ... HEADERS a.h ... PUBLIC deps... PRIVATE deps...): the
# library kosei_app_NAME from the files of app/NAME, listed by name.
function(kosei_app_layer name)
  cmake_parse_arguments(LAYER "" "" "SOURCES;HEADERS;PUBLIC;PRIVATE" ${ARGN})
  add_library(kosei_app_${name} STATIC ${LAYER_SOURCES} ${LAYER_HEADERS})
  target_link_libraries(kosei_app_${name} PUBLIC ${LAYER_PUBLIC} PRIVATE ${LAYER_PRIVATE})
  add_dependencies(kosei_app_${name} check_layers)
  kosei_warnings(kosei_app_${name})
endfunction()

set(KOSEI_APP_LAYERS script editor scene ui platform)
set(KOSEI_APP_LAYERS ${KOSEI_APP_LAYERS} PARENT_SCOPE)  # for the header check (tests/)
foreach(layer ${KOSEI_APP_LAYERS})
  add_subdirectory(${layer})
endforeach()

add_library(kosei_app INTERFACE)
foreach(layer ${KOSEI_APP_LAYERS})
  target_link_libraries(kosei_app INTERFACE kosei_app_${layer})
endforeach()

add_executable(kosei platform/main.cpp)
target_link_libraries(kosei PRIVATE kosei_app)
kosei_warnings(kosei)

# `cmake --install build [--prefix P] [--component viewer]`: P/bin/kosei and its assets in
# P/share/kosei (the icon, the theme, and the demo's choreography for reference and for
# `kosei-cli demo --choreography`). The paths are the ones app/platform/assets.h looks for next to
# the executable; the demo's choreography and the theme are also embedded in the binary.
install(TARGETS kosei RUNTIME DESTINATION bin COMPONENT viewer)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION share/kosei COMPONENT viewer)

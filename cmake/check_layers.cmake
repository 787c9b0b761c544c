# The layer check: every #include of a file in core/, render/, app/, cli/, bench/, fuzz/ and
# python/ must name a header of its own layer or of a lower one, and the window-free layers must
# not include ImGui, GLFW, EGL or GL. Run at configure time (include()) and by the build (target
# check_layers, `cmake -DKOSEI_ROOT=<source dir> -P cmake/check_layers.cmake`) whenever a source
# changes; any violation is a FATAL_ERROR naming file, line and rule.
#
# The layer order, lowest first (a layer may include itself and the layers before it):
#   core/base  core/model  core/formats  core/prepare  core/analysis  core/synthesis
#   core/contacts  core/figures  core/session  core/demo  core/study
#   render
#   app/script  app/editor  app/scene  app/ui  app/platform
# cli/, bench/, fuzz/ and python/ may include core/ only (and themselves). The CMake link graph
# (core/*/CMakeLists.txt, app/*/CMakeLists.txt) links each layer only to layers below it.
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.20)
endif()

if(NOT KOSEI_ROOT)
  set(KOSEI_ROOT ${PROJECT_SOURCE_DIR})
endif()

set(KOSEI_LAYER_ORDER
    core/base core/model core/formats core/prepare core/analysis core/synthesis core/contacts
    core/figures core/session core/demo core/study
    render
    app/script app/editor app/scene app/ui app/platform)
# Users of the core alone.
set(KOSEI_CORE_USERS cli bench fuzz python)

# Angle or quoted includes of UI, window and GL libraries (render/gl.h is render's GL header).
set(KOSEI_UI_GL_INCLUDE "^(imgui|backends/|GLFW/|EGL/|GL/|glad/|render/gl\\.h)")
# Which layers may not include them, and what else each may not include.
set(KOSEI_WINDOW_FREE core/base core/model core/formats core/prepare core/analysis core/synthesis
                      core/contacts core/figures core/session core/demo core/study
                      app/script app/editor cli bench fuzz python)
# Drawing without a UI library or a window: render/ (OpenGL only) and app/scene.
set(KOSEI_NO_UI_INCLUDE "^(imgui|backends/|GLFW/|EGL/)")
set(KOSEI_NO_UI render app/scene)
# The only render header the window-free app layers may use (glm math, no GL): the editor's state
# holds the orbit camera.
set(KOSEI_EDITOR_RENDER_HEADERS render/camera.h)

function(kosei_layer_of path out)
  set(found "")
  foreach(layer ${KOSEI_LAYER_ORDER} ${KOSEI_CORE_USERS})
    string(LENGTH "${layer}/" n)
    string(SUBSTRING "${path}" 0 ${n} head)
    if(head STREQUAL "${layer}/")
      set(found ${layer})
    endif()
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

set(kosei_layer_errors "")
macro(kosei_layer_error text)
  string(APPEND kosei_layer_errors "\n  ${text}")
endmacro()
file(GLOB_RECURSE kosei_layer_files RELATIVE ${KOSEI_ROOT}
     ${KOSEI_ROOT}/core/*.h ${KOSEI_ROOT}/core/*.cpp ${KOSEI_ROOT}/render/*.h
     ${KOSEI_ROOT}/render/*.cpp ${KOSEI_ROOT}/app/*.h ${KOSEI_ROOT}/app/*.cpp
     ${KOSEI_ROOT}/cli/*.h ${KOSEI_ROOT}/cli/*.cpp ${KOSEI_ROOT}/bench/*.h ${KOSEI_ROOT}/bench/*.cpp
     ${KOSEI_ROOT}/fuzz/*.h ${KOSEI_ROOT}/fuzz/*.cpp ${KOSEI_ROOT}/python/*.h
     ${KOSEI_ROOT}/python/*.cpp)
foreach(file ${kosei_layer_files})
  kosei_layer_of(${file} layer)
  if(layer STREQUAL "")
    kosei_layer_error("${file}: in no layer (core/ and app/ hold only layer folders)")
    continue()
  endif()
  list(FIND KOSEI_LAYER_ORDER ${layer} rank)
  list(FIND KOSEI_WINDOW_FREE ${layer} window_free)
  file(STRINGS ${KOSEI_ROOT}/${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(line ${lines})
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"].*$" "\\1" header "${line}")
    set(where "${file}: #include ${header}")
    # TinyGLTF is private to core/formats (its sources; no header exposes it).
    if(header MATCHES "^tiny_gltf"
       AND NOT (layer STREQUAL "core/formats" AND file MATCHES "\\.cpp$"))
      kosei_layer_error("${where}: TinyGLTF only in core/formats/*.cpp")
    endif()
    if(window_free GREATER -1 AND header MATCHES "${KOSEI_UI_GL_INCLUDE}")
      kosei_layer_error("${where}: ${layer} includes no ImGui, window or GL header")
      continue()
    endif()
    if(layer IN_LIST KOSEI_NO_UI AND header MATCHES "${KOSEI_NO_UI_INCLUDE}")
      kosei_layer_error("${where}: ${layer} includes no ImGui or window header")
      continue()
    endif()
    if(NOT header MATCHES "^(core|render|app|cli|bench|fuzz|tests|shaders)/")
      continue()  # the standard library and packages
    endif()
    kosei_layer_of(${header} target)
    if(target STREQUAL layer)
      continue()
    endif()
    if(rank EQUAL -1)  # cli, bench, fuzz
      if(NOT target MATCHES "^core/")
        kosei_layer_error("${where}: ${layer} may include only core/")
      endif()
      continue()
    endif()
    list(FIND KOSEI_LAYER_ORDER "${target}" target_rank)
    if(target_rank EQUAL -1 OR target_rank GREATER rank)
      kosei_layer_error("${where}: ${layer} may not include ${target} (higher, or no layer)")
    elseif(window_free GREATER -1 AND target STREQUAL "render"
           AND NOT header IN_LIST KOSEI_EDITOR_RENDER_HEADERS)
      kosei_layer_error("${where}: ${layer} may use only ${KOSEI_EDITOR_RENDER_HEADERS}")
    endif()
  endforeach()
endforeach()

if(NOT kosei_layer_errors STREQUAL "")
  message(FATAL_ERROR "Layer order violated (cmake/check_layers.cmake):${kosei_layer_errors}")
endif()

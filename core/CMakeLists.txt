# kosei_core: formats, math, analysis and synthesis. Links no GL and no ImGui.
#
# One static library per layer folder, each linking only the layers below it that it uses. The
# order, lowest first (a layer includes and links only itself and layers before it; enforced by
# cmake/check_layers.cmake at configure time and by the build's check_layers target):
#
#   base -> model -> formats -> prepare -> analysis -> synthesis -> contacts -> figures
#        -> session -> demo -> study
#
#   base       math, results and errors, file access, CSV, units, Euler angles, small solvers
#   model      skeleton, joint names, body map, motion, time base, height, body mesh
#   formats    BVH, glTF/GLB, load_motion()/save_motion() (TinyGLTF private here)
#   prepare    mirroring, link normalisation, retargeting, floor alignment
#   analysis   effector velocities, DTW, Gaussian mixture, segmentation, decomposition, style
#              magnitude, analyse()
#   synthesis  blend ratios and their editing, the synthesiser
#   contacts   ground contacts, contact metrics, foot clean-up, blend contacts and clean-up
#   figures    SVG document, plot geometry, the paper's figures
#   session    session files, analysis JSON, motion summary, batch manifests, corpus designs
#   demo       the built-in demo pair (uses only base and model)
#   study      the segmentation's stability under variants (uses the demo's capture noise)
#
# kosei_core links every layer, for cli/, app/, bench/, fuzz/ and the tests.

# kosei_core_layer(NAME SOURCES a.cpp ... HEADERS a.h ... PUBLIC deps... PRIVATE deps...): the
# library kosei_core_NAME from the files of core/NAME, listed by name.
function(kosei_core_layer name)
  cmake_parse_arguments(LAYER "" "" "SOURCES;HEADERS;PUBLIC;PRIVATE" ${ARGN})
  add_library(kosei_core_${name} STATIC ${LAYER_SOURCES} ${LAYER_HEADERS})
  target_include_directories(kosei_core_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(kosei_core_${name} PUBLIC ${LAYER_PUBLIC} PRIVATE ${LAYER_PRIVATE})
  add_dependencies(kosei_core_${name} check_layers)
  kosei_warnings(kosei_core_${name})
endfunction()

set(KOSEI_CORE_LAYERS base model formats prepare analysis synthesis contacts figures session demo
                      study)
set(KOSEI_CORE_LAYERS ${KOSEI_CORE_LAYERS} PARENT_SCOPE)  # for the header check (tests/)
foreach(layer ${KOSEI_CORE_LAYERS})
  add_subdirectory(${layer})
endforeach()

add_library(kosei_core INTERFACE)
foreach(layer ${KOSEI_CORE_LAYERS})
  target_link_libraries(kosei_core INTERFACE kosei_core_${layer})
endforeach()
target_link_libraries(kosei_core INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)

# ctest driver: `cmake --install` of the viewer into a fresh prefix, then the installed viewer
# finds its assets there (not in the source tree) and renders with them headless.
#   cmake -DBUILD_DIR=<build> -DOUT_DIR=<dir> -DPNG_CHECK=<png_check> -P install_test.cmake
cmake_minimum_required(VERSION 3.20)
foreach(var BUILD_DIR OUT_DIR PNG_CHECK)
  if(NOT ${var})
    message(FATAL_ERROR "install_test.cmake needs -D${var}=...")
  endif()
endforeach()
set(prefix "${OUT_DIR}/prefix")
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                        --component viewer
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}${err}")
endif()
foreach(file bin/kosei share/kosei/ui/theme.json share/kosei/icons/kosei.png
             share/kosei/demo/choreography.json share/kosei/README.md)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()

# The installed viewer, run from elsewhere with no override, reports the prefix's assets.
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=KOSEI_ASSETS "${prefix}/bin/kosei"
                        --print-assets
                WORKING_DIRECTORY "${OUT_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REAL_PATH "${prefix}/share/kosei" expected)
if(NOT rc EQUAL 0 OR NOT out MATCHES "assets: ${expected}\n" OR NOT out MATCHES "icon: .*\\(64x64\\)")
  message(FATAL_ERROR "installed kosei --print-assets (${rc}), expected ${expected}:\n${out}${err}")
endif()

# KOSEI_ASSETS overrides the lookup; a folder without a theme is a warning and is skipped.
file(MAKE_DIRECTORY "${OUT_DIR}/empty")
execute_process(COMMAND ${CMAKE_COMMAND} -E env "KOSEI_ASSETS=${OUT_DIR}/empty"
                        "${prefix}/bin/kosei" --print-assets
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT err MATCHES "KOSEI_ASSETS=.*empty holds no ui/theme.json" OR NOT out MATCHES "assets: ${expected}\n")
  message(FATAL_ERROR "KOSEI_ASSETS of an empty folder (${rc}):\n${out}${err}")
endif()

# A malformed theme in an override folder: a warning naming FILE:LINE, the built-in theme used,
# and the headless viewer still renders.
file(COPY "${prefix}/share/kosei/" DESTINATION "${OUT_DIR}/broken")
file(WRITE "${OUT_DIR}/broken/ui/theme.json"
     "{\n  \"format\": \"kosei-ui-theme\",\n  \"version\": 1,\n  \"font\": 15,\n"
     "  \"layout\": {\"margin\": 12, \"panel_width\": 330, \"transport_height\": 64}\n}\n")
set(shot "${OUT_DIR}/installed.png")
execute_process(COMMAND ${CMAKE_COMMAND} -E env "KOSEI_ASSETS=${OUT_DIR}/broken"
                        "${prefix}/bin/kosei" --headless --frames 2 --size 320x200
                        --screenshot "${shot}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "broken/ui/theme.json:4: '/font' must be an object")
  message(FATAL_ERROR "installed kosei with a broken theme (${rc}):\n${out}${err}")
endif()
execute_process(COMMAND "${PNG_CHECK}" "${shot}" --size 320x200 --min-colours 50 RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "png_check ${shot} (${rc}):\n${out}${err}")
endif()
message(STATUS "installed into ${prefix}; assets found there")

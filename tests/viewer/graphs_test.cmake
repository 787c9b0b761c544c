# ctest driver: the headless viewer analyses the demo pair and shows the analysis graphs.
#   cmake -DKOSEI=<kosei> -DPNG_CHECK=<png_check> -DOUT_DIR=<dir> -P graphs_test.cmake
# Renders 30 frames at 1600x900 (headless waits for the analysis after the first frame, so the
# graphs are always there) and asserts: kosei reports a finished analysis with at least two
# segments; the screenshot has the requested size and is not blank; both performers' colours
# cover the speed plots (curves and segment lines; the 3D view is framed above the graph window,
# whose dark background hides the scene behind it); performer b's colour draws its DTW path and
# its segment ticks on the transport scrubber.
cmake_minimum_required(VERSION 3.20)
foreach(var KOSEI PNG_CHECK OUT_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "graphs_test.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT_DIR}")
set(shot "${OUT_DIR}/graphs.png")
file(REMOVE "${shot}")

execute_process(COMMAND "${KOSEI}" --headless --frames 30 --size 1600x900 --screenshot "${shot}"
                RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
message("${stdout}${stderr}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "kosei exited with ${code}")
endif()
if(NOT EXISTS "${shot}")
  message(FATAL_ERROR "kosei did not write ${shot}")
endif()
string(REGEX MATCH "analysis in [0-9.]+ s: ([0-9]+) segments" analysis_line "${stdout}")
if(NOT analysis_line)
  message(FATAL_ERROR "kosei did not report a finished analysis")
endif()
if(CMAKE_MATCH_1 LESS 2)
  message(FATAL_ERROR "the analysis found ${CMAKE_MATCH_1} segments, expected at least 2")
endif()

# Regions at 1600x900 (scene panel 354 px wide, transport bar 64 px with 12 px margins, graph
# window 396 px high from y = 416): the two speed plots, the DTW plot, the transport bar.
# Measured: the speed plots hold about 3800 amber and 4300 blue pixels (the skeletons of the old
# layout without graphs put 1100 and 1600 there), the DTW plot about 1100 blue (performer b's
# path; 0 without graphs), the scrubber about 200 blue (performer b's segment ticks; 0 without
# them). Amber is not checked on the transport bar: it is also the UI's accent colour.
set(speed_region 400,460,830,190)
set(dtw_region 1270,470,320,320)
set(transport_region 12,824,1576,64)
execute_process(
  COMMAND "${PNG_CHECK}" "${shot}" --size 1600x900 --min-colours 2000
          --region ${speed_region} --colour f59e47:2200 --colour 4dc2e0:2200
          --region ${dtw_region} --colour 4dc2e0:600
          --region ${transport_region} --colour 4dc2e0:100
  RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "png_check failed on ${shot}")
endif()

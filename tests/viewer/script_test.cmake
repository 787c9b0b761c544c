# ctest driver: a headless script edits the demo's blend and the screenshots show the edit.
#   cmake -DKOSEI=<kosei> -DPNG_CHECK=<png_check> -DOUT_DIR=<dir> -P script_test.cmake
# The script (written here) saves the analysis graphs as PNG, hides the panels so the 3D view
# fills the window above the transport bar, pauses on one frame, fixes the camera, puts every style and stop-pose
# ratio on performer A (`master ... 1`) and takes a screenshot, then on performer B
# (`master ... 0`) and takes another, then times a slider drag. Asserts: kosei exits 0 and prints
# the frame-time median and p99 and the slider latency; both screenshots show both originals;
# the blend actor changed between them (many differing pixels) while the originals' pixels
# (their colours) did not (style and stop poses do not change the timing, so the originals
# following the blend's clock stay where they are); the graphs PNG holds both performers' speed
# curves.
cmake_minimum_required(VERSION 3.20)
foreach(var KOSEI PNG_CHECK OUT_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "script_test.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT_DIR}")

set(size 1280x720)
# Everything above the transport bar (64 px high with 12 px margins) once the panels are hidden.
set(view_region 0,0,1280,632)
set(script "${OUT_DIR}/blend_edit.kosei")
set(shot_a "${OUT_DIR}/style_a.png")
set(shot_b "${OUT_DIR}/style_b.png")
set(graphs "${OUT_DIR}/graphs.png")
set(final "${OUT_DIR}/final.png")
file(REMOVE "${shot_a}" "${shot_b}" "${graphs}" "${final}")
file(WRITE "${script}" "\
# Written by script_test.cmake (paths are relative to this file).
expect_ready
save_graphs graphs.png
panel off
graphs off
sliders off
frame_all
pause
frame 300
render 2
follow off   # frame_all follows travelling actors: the camera would move with the blend
master style 1
master stop_pose 1
screenshot style_a.png   # every style and stop pose from performer A
master style 0
master stop_pose 0
screenshot \"style_b.png\"   # ... from performer B
measure_slider style 1 0 1 8
")

execute_process(COMMAND "${KOSEI}" --headless --frames 3 --size ${size} --script "${script}"
                        --screenshot "${final}"
                RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
message("${stdout}${stderr}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "kosei exited with ${code}")
endif()
foreach(png "${shot_a}" "${shot_b}" "${graphs}" "${final}")
  if(NOT EXISTS "${png}")
    message(FATAL_ERROR "kosei did not write ${png}")
  endif()
endforeach()
if(NOT stdout MATCHES "3 frames [^\n]*median [0-9.]+ ms, p99 [0-9.]+ ms")
  message(FATAL_ERROR "kosei did not report the median and p99 frame time")
endif()
if(NOT stdout MATCHES "measure_slider style 1 \\(body\\): 8 steps, slider to frame median [0-9.]+ ms")
  message(FATAL_ERROR "kosei did not report the slider latency")
endif()

function(png_check image)
  execute_process(COMMAND "${PNG_CHECK}" "${image}" ${ARGN} RESULT_VARIABLE check_code)
  if(NOT check_code EQUAL 0)
    message(FATAL_ERROR "png_check failed on ${image}")
  endif()
endfunction()

# Amber and blue are the originals (performer a, b), lavender e6dbff the blend (actors.h
# kBlendColour). Measured at 1280x720: about 2100 amber, 4200 blue and 7300 lavender pixels
# (1200 of those outside the blend's lane: floor lines and shading); 5400 pixels differ between
# the screenshots, 5000 of them in the blend's lane, and 0 of the originals' pixels. At most 20
# may differ (antialiased edges the blend's shadow might touch).
png_check("${shot_a}" --size ${size} --min-colours 1000 --region ${view_region}
          --colour f59e47:800 --colour 4dc2e0:800 --colour e6dbff:3000
          --differs "${shot_b}:2000"
          --unchanged "f59e47:${shot_b}:20" --unchanged "4dc2e0:${shot_b}:20")
png_check("${shot_b}" --size ${size} --region ${view_region} --colour f59e47:800
          --colour 4dc2e0:800 --colour e6dbff:3000)
png_check("${graphs}" --min-colours 500 --colour f59e47:1500 --colour 4dc2e0:1500)

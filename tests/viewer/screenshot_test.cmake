# ctest driver: the headless viewer renders the demo pair and the screenshots are checked.
#   cmake -DKOSEI=<kosei> -DPNG_CHECK=<png_check> -DOUT_DIR=<dir> [-DWINDOWED=<xvfb-run>]
#         -P screenshot_test.cmake
# Renders 60 and 90 frames at 1280x720 and asserts with png_check: the requested size, a
# non-blank image (many colours), both performers' colours in the 3D view, and that the two
# screenshots differ there (the skeletons moved). The colour threshold (800 pixels) is well
# above what a performer's name label alone contributes (about 450) and below what a skeleton
# with its label covers above the graphs (1000 to 1900). With WINDOWED, the same through a real GLFW window under xvfb-run.
cmake_minimum_required(VERSION 3.20)
foreach(var KOSEI PNG_CHECK OUT_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "screenshot_test.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT_DIR}")

set(size 1280x720)
# The 3D view between the scene panel (left) and the blend panel (right), above the graphs.
set(view_region 354,0,581,303)

function(render frames out)
  if(WINDOWED)
    set(command ${WINDOWED} -a -s "-screen 0 1280x1024x24" "${KOSEI}" --frames ${frames}
                --size ${size} --screenshot "${out}")
  else()
    set(command "${KOSEI}" --headless --frames ${frames} --size ${size} --screenshot "${out}")
  endif()
  file(REMOVE "${out}")
  execute_process(COMMAND ${command} RESULT_VARIABLE code OUTPUT_VARIABLE stdout
                  ERROR_VARIABLE stderr)
  message("${stdout}${stderr}")
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "kosei exited with ${code}")
  endif()
  if(NOT EXISTS "${out}")
    message(FATAL_ERROR "kosei did not write ${out}")
  endif()
endfunction()

render(60 "${OUT_DIR}/frame60.png")
render(90 "${OUT_DIR}/frame90.png")

execute_process(
  COMMAND "${PNG_CHECK}" "${OUT_DIR}/frame90.png" --size ${size} --min-colours 2000
          --region ${view_region}
          --colour f59e47:800 --colour 4dc2e0:800
          --differs "${OUT_DIR}/frame60.png:1000"
  RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "png_check failed on ${OUT_DIR}/frame90.png")
endif()

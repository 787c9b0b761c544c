# ctest driver: the ground contacts in the headless viewer. The script (written here) shows the
# demo's blend with the panels hidden, pauses on a frame where every actor has a foot planted,
# and takes a screenshot with the contacts shown (the default) and one with `contacts off`.
#   cmake -DKOSEI=<kosei> -DPNG_CHECK=<png_check> -DOUT_DIR=<dir> -P contacts_test.cmake
# Asserts: kosei exits 0; the 3D view differs between the two (the rings under the planted feet)
# and so does the transport bar (the contact bars on the time slider).
cmake_minimum_required(VERSION 3.20)
foreach(var KOSEI PNG_CHECK OUT_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "contacts_test.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT_DIR}")

set(size 1280x720)
set(view_region 0,0,1280,632)       # above the transport bar (64 px high, 12 px margins)
set(transport_region 0,644,1280,64)
set(script "${OUT_DIR}/contacts.kosei")
set(shot_on "${OUT_DIR}/contacts_on.png")
set(shot_off "${OUT_DIR}/contacts_off.png")
set(final "${OUT_DIR}/final.png")
file(REMOVE "${shot_on}" "${shot_off}" "${final}")
file(WRITE "${script}" "\
# Written by contacts_test.cmake (paths are relative to this file).
expect_ready
graphs off
panel off
sliders off
frame_all
pause
frame 200   # every actor stands on one foot here
render 2
follow off
screenshot contacts_on.png
contacts off
render 1
screenshot contacts_off.png
")

execute_process(COMMAND "${KOSEI}" --headless --frames 1 --size ${size} --script "${script}"
                        --screenshot "${final}"
                RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
message("${stdout}${stderr}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "kosei exited with ${code}")
endif()
foreach(png "${shot_on}" "${shot_off}")
  if(NOT EXISTS "${png}")
    message(FATAL_ERROR "kosei did not write ${png}")
  endif()
endforeach()

function(png_check image)
  execute_process(COMMAND "${PNG_CHECK}" "${image}" ${ARGN} RESULT_VARIABLE check_code)
  if(NOT check_code EQUAL 0)
    message(FATAL_ERROR "png_check failed on ${image} ${ARGN}")
  endif()
endfunction()

# Measured at 1280x720: about 1000 pixels differ in the view (three rings) and 8300 in the
# transport bar (the bars of three actors).
png_check("${shot_on}" --size ${size} --region ${view_region} --differs "${shot_off}:400")
png_check("${shot_on}" --size ${size} --region ${transport_region} --differs "${shot_off}:3000")

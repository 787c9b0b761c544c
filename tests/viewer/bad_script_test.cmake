# ctest driver: a bad script makes the headless viewer exit non-zero with FILE:LINE: message.
#   cmake -DKOSEI=<kosei> -DOUT_DIR=<dir> -DCASE=<parse|runtime> -P bad_script_test.cmake
#   parse    an unknown aspect on line 3: rejected with the options, nothing is rendered
#   runtime  a slider entry the demo's blend does not have, on line 2: the script stops there,
#            the frames are rendered and the screenshot is still written
cmake_minimum_required(VERSION 3.20)
foreach(var KOSEI OUT_DIR CASE)
  if(NOT ${var})
    message(FATAL_ERROR "bad_script_test.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT_DIR}")
set(script "${OUT_DIR}/bad_${CASE}.kosei")
set(shot "${OUT_DIR}/bad_${CASE}.png")
file(REMOVE "${shot}")

if(CASE STREQUAL "parse")
  file(WRITE "${script}" "pause\n# the next line is blank\n\nset tempo 0 0.5\n")
  set(expected_message "${script}:4: set: unknown aspect 'tempo'")
  set(expect_shot FALSE)
elseif(CASE STREQUAL "runtime")
  file(WRITE "${script}" "pause\nset style 9999 0.5\nplay\n")
  set(expected_message "${script}:2: set: style entry 9999 does not exist")
  set(expect_shot TRUE)
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/expect_failure.cmake)
expect_failure(CASE ${CASE} MESSAGE "${expected_message}" SHOT "${shot}" EXPECT_SHOT ${expect_shot}
               COMMAND "${KOSEI}" --headless --frames 2 --size 320x200 --script "${script}"
                       --screenshot "${shot}")

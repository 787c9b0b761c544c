# ctest driver: bad input makes the viewer exit non-zero with a message naming the problem.
#   cmake -DKOSEI=<kosei> -DOUT_DIR=<dir> -DCASE=<missing|malformed|option> -P bad_input_test.cmake
#   missing    a file that does not exist
#   malformed  a file that is not BVH
#   option     a malformed option value
# In the file cases the headless screenshot is still written (it shows the error in the UI).
cmake_minimum_required(VERSION 3.20)
foreach(var KOSEI OUT_DIR CASE)
  if(NOT ${var})
    message(FATAL_ERROR "bad_input_test.cmake needs -D${var}=...")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT_DIR}")
set(shot "${OUT_DIR}/bad_${CASE}.png")
file(REMOVE "${shot}")

if(CASE STREQUAL "missing")
  set(input "${OUT_DIR}/does_not_exist.bvh")
  set(args --headless --frames 2 --size 320x200 --screenshot "${shot}" "${input}")
  set(expected_message "does_not_exist.bvh")
  set(expect_shot TRUE)
elseif(CASE STREQUAL "malformed")
  set(input "${OUT_DIR}/not_a_motion.bvh")
  file(WRITE "${input}" "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n")
  set(args --headless --frames 2 --size 320x200 --screenshot "${shot}" "${input}")
  set(expected_message "not_a_motion.bvh")
  set(expect_shot TRUE)
elseif(CASE STREQUAL "option")
  set(args --headless --frames abc --screenshot "${shot}")
  set(expected_message "--frames needs a positive integer")
  set(expect_shot FALSE)
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/expect_failure.cmake)
expect_failure(CASE ${CASE} MESSAGE "${expected_message}" SHOT "${shot}" EXPECT_SHOT ${expect_shot}
               COMMAND "${KOSEI}" ${args})

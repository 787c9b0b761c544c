# Viewer tests: the headless viewer as a ctest (like ozz-animation's samples), checked by
# png_check; bad input must fail with a message. GL tests run without leak detection: Mesa
# leaks on exit under AddressSanitizer.
pkg_check_modules(STB_IMAGE REQUIRED IMPORTED_TARGET stb)
add_executable(png_check png_check.cpp)
target_link_libraries(png_check PRIVATE PkgConfig::STB_IMAGE)
kosei_warnings(png_check)

set(KOSEI_VIEWER_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
# The viewer remembers opened files in $XDG_CONFIG_HOME/kosei: tests keep theirs in the build.
set(KOSEI_GL_TEST_ENV "ASAN_OPTIONS=detect_leaks=0;XDG_CONFIG_HOME=${KOSEI_VIEWER_TEST_DIR}/config")

add_test(NAME viewer_headless_screenshot
         COMMAND ${CMAKE_COMMAND} -DKOSEI=$<TARGET_FILE:kosei> -DPNG_CHECK=$<TARGET_FILE:png_check>
                 -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/headless
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cmake)
set_tests_properties(viewer_headless_screenshot PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${KOSEI_GL_TEST_ENV}")

add_test(NAME viewer_analysis_graphs
         COMMAND ${CMAKE_COMMAND} -DKOSEI=$<TARGET_FILE:kosei> -DPNG_CHECK=$<TARGET_FILE:png_check>
                 -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/graphs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/graphs_test.cmake)
set_tests_properties(viewer_analysis_graphs PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${KOSEI_GL_TEST_ENV}")

foreach(case missing malformed option)
  add_test(NAME viewer_bad_input_${case}
           COMMAND ${CMAKE_COMMAND} -DKOSEI=$<TARGET_FILE:kosei> -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/bad
                   -DCASE=${case} -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.cmake)
  set_tests_properties(viewer_bad_input_${case} PROPERTIES TIMEOUT 120
                       ENVIRONMENT "${KOSEI_GL_TEST_ENV}")
endforeach()

add_test(NAME viewer_script_blend_edit
         COMMAND ${CMAKE_COMMAND} -DKOSEI=$<TARGET_FILE:kosei> -DPNG_CHECK=$<TARGET_FILE:png_check>
                 -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/script
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/script_test.cmake)
set_tests_properties(viewer_script_blend_edit PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${KOSEI_GL_TEST_ENV}")

add_test(NAME viewer_contacts
         COMMAND ${CMAKE_COMMAND} -DKOSEI=$<TARGET_FILE:kosei> -DPNG_CHECK=$<TARGET_FILE:png_check>
                 -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/contacts
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/contacts_test.cmake)
set_tests_properties(viewer_contacts PROPERTIES TIMEOUT 300 ENVIRONMENT "${KOSEI_GL_TEST_ENV}")

foreach(case parse runtime)
  add_test(NAME viewer_bad_script_${case}
           COMMAND ${CMAKE_COMMAND} -DKOSEI=$<TARGET_FILE:kosei> -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/bad
                   -DCASE=${case} -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_script_test.cmake)
  set_tests_properties(viewer_bad_script_${case} PROPERTIES TIMEOUT 120
                       ENVIRONMENT "${KOSEI_GL_TEST_ENV}")
endforeach()

# The windowed path (GLFW backend, default framebuffer) where an X server can be started.
find_program(KOSEI_XVFB_RUN xvfb-run)
if(KOSEI_XVFB_RUN)
  add_test(NAME viewer_window_screenshot
           COMMAND ${CMAKE_COMMAND} -DKOSEI=$<TARGET_FILE:kosei> -DPNG_CHECK=$<TARGET_FILE:png_check>
                   -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/window -DWINDOWED=${KOSEI_XVFB_RUN}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cmake)
  set_tests_properties(viewer_window_screenshot PROPERTIES TIMEOUT 300
                       ENVIRONMENT "${KOSEI_GL_TEST_ENV}")
endif()

# `cmake --install` of the viewer into a temporary prefix: its assets are installed and the
# installed viewer finds them there (not in the source tree), and a broken theme in a
# KOSEI_ASSETS folder is a warning with FILE:LINE while the viewer still renders.
add_test(NAME viewer_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DPNG_CHECK=$<TARGET_FILE:png_check> -DOUT_DIR=${KOSEI_VIEWER_TEST_DIR}/install
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(viewer_install PROPERTIES TIMEOUT 300 ENVIRONMENT "${KOSEI_GL_TEST_ENV}")

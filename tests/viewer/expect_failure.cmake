# Shared by the bad-input ctest drivers: runs kosei and asserts that it fails with a message.
#   expect_failure(CASE <name> MESSAGE <text on stderr> SHOT <png> EXPECT_SHOT <TRUE|FALSE>
#                  COMMAND <kosei and its arguments...>)
# Fails the test when kosei exits 0, when stderr lacks MESSAGE, or when the screenshot SHOT is
# missing although expected (EXPECT_SHOT TRUE: the error is shown in the UI) or present although
# nothing should have been rendered (EXPECT_SHOT FALSE).
function(expect_failure)
  cmake_parse_arguments(arg "" "CASE;MESSAGE;SHOT;EXPECT_SHOT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE stdout
                  ERROR_VARIABLE stderr)
  message("exit code ${code}\nstdout: ${stdout}\nstderr: ${stderr}")
  if(code EQUAL 0)
    message(FATAL_ERROR "kosei exited 0 on bad input (${arg_CASE})")
  endif()
  string(FIND "${stderr}" "${arg_MESSAGE}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr does not contain '${arg_MESSAGE}'")
  endif()
  if(arg_EXPECT_SHOT AND NOT EXISTS "${arg_SHOT}")
    message(FATAL_ERROR "the screenshot was not written (${arg_SHOT})")
  endif()
  if(NOT arg_EXPECT_SHOT AND EXISTS "${arg_SHOT}")
    message(FATAL_ERROR "a screenshot was written although nothing should be rendered")
  endif()
endfunction()

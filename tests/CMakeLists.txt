# The test suite (tests/README.md): GoogleTest executables, the viewer, Python and cluster tests
# and the output hashes, all through ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Core and CLI tests: one executable. tests/core/<layer>/ mirrors core/<layer>/, tests/cli/ the
# commands of kosei-cli; each *_test.cpp is named after the concept it tests. tests/support/ holds
# the shared fixtures (test_data.h: shared data, the demo pair, small BVH/GLB builders).
file(GLOB_RECURSE KOSEI_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
add_executable(kosei_tests ${KOSEI_CORE_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_data.cpp)
target_link_libraries(kosei_tests PRIVATE kosei_core GTest::gtest GTest::gtest_main)
target_compile_definitions(kosei_tests PRIVATE
  KOSEI_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  KOSEI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KOSEI_CLI_PATH="$<TARGET_FILE:kosei-cli>")
target_compile_definitions(kosei_tests PRIVATE KOSEI_GLTF_VALIDATOR="${PROJECT_SOURCE_DIR}/tests/tools/validate_gltf.js")
kosei_warnings(kosei_tests)
add_dependencies(kosei_tests kosei-cli)
gtest_discover_tests(kosei_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

if(KOSEI_BUILD_VIEWER)
  # The editor's logic without a window (blend editing, scripts, files): tests/app/<layer>/
  # mirrors app/<layer>/.
  file(GLOB_RECURSE KOSEI_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)
  add_executable(kosei_app_tests ${KOSEI_APP_TESTS}
                                 ${CMAKE_CURRENT_SOURCE_DIR}/support/test_data.cpp)
  target_link_libraries(kosei_app_tests PRIVATE kosei_app GTest::gtest GTest::gtest_main)
  target_compile_definitions(kosei_app_tests PRIVATE
    KOSEI_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    KOSEI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KOSEI_CLI_PATH="$<TARGET_FILE:kosei-cli>")
  kosei_warnings(kosei_app_tests)
  # The editor remembers recent files in $XDG_CONFIG_HOME/kosei: tests keep theirs in the build.
  gtest_discover_tests(kosei_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
                       ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/app-config")
  add_subdirectory(viewer)
endif()

# Every public header compiles on its own: one generated translation unit per header of a layer
# (build/header_check/<path>.cpp, `#include "<path>"` and nothing else), compiled with only that
# layer's library's usage requirements, so a header that does not include what it uses, or a layer
# that does not link what its headers need, fails the build. Not repeated in the sanitized build.
function(kosei_header_check target)
  get_target_property(dir ${target} SOURCE_DIR)
  get_target_property(sources ${target} SOURCES)
  set(headers ${ARGN})
  foreach(source ${sources})
    if(source MATCHES "\\.h$")
      list(APPEND headers ${dir}/${source})
    endif()
  endforeach()
  set(units "")
  foreach(header ${headers})
    file(RELATIVE_PATH path ${PROJECT_SOURCE_DIR} ${header})
    set(unit ${CMAKE_BINARY_DIR}/header_check/${path}.cpp)
    file(CONFIGURE OUTPUT ${unit} CONTENT "#include \"${path}\"\n")
    list(APPEND units ${unit})
  endforeach()
  add_library(header_check_${target} OBJECT ${units})
  target_link_libraries(header_check_${target} PRIVATE ${target})
  kosei_warnings(header_check_${target})
endfunction()

if(NOT KOSEI_SANITIZE)
  foreach(layer ${KOSEI_CORE_LAYERS})
    kosei_header_check(kosei_core_${layer})
  endforeach()
  if(KOSEI_BUILD_VIEWER)
    file(GLOB KOSEI_RENDER_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/render/*.h)
    kosei_header_check(kosei_render ${KOSEI_RENDER_HEADERS})
    foreach(layer ${KOSEI_APP_LAYERS})
      kosei_header_check(kosei_app_${layer})
    endforeach()
  endif()
endif()

# Fuzzing (issue 7): the BVH and glTF readers under libFuzzer with ASan and UBSan for 60 s each,
# seeded with ../shared/data, in a clang build of its own (scripts/fuzz.sh; long runs:
# scripts/fuzz.sh 3600).
# A sanitized build (scripts/kosei.sh test's second pass) does not fuzz again.
find_program(KOSEI_CLANGXX clang++)
if(KOSEI_CLANGXX AND NOT KOSEI_SANITIZE)
  add_test(NAME fuzz_readers COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 60)
  set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 1200 ENVIRONMENT
    "KOSEI_FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz-build;KOSEI_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data")
endif()

# The analysis JSON, blends and demo of the shared pairs, byte for byte against hashes taken before
# the layer move (issue 13 item 5; tests/tools/output_hashes.sh). In both passes: the sanitized
# build must compute the same bytes.
add_test(NAME output_hashes
         COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/output_hashes.sh $<TARGET_FILE:kosei-cli>
                 ${PROJECT_SOURCE_DIR}/../shared/data)
set_tests_properties(output_hashes PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# scripts/slurm on a single-node Slurm cluster of its own (tests/cluster/slurm_test.sh): root and
# the Debian packages slurm-wlm and munge, or it skips (77); with CI=true it fails instead. Not
# repeated in the sanitized build: it tests the scripts and the cluster, which the sanitizers do
# not see.
if(NOT KOSEI_SANITIZE)
  add_test(NAME slurm_array
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cluster/slurm_test.sh $<TARGET_FILE:kosei-cli>
                   ${PROJECT_SOURCE_DIR}/../shared/data)
  set_tests_properties(slurm_array PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The Python module against kosei-cli (tests/python), with Debian's interpreter.
if(KOSEI_BUILD_PYTHON)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m unittest -v test_module
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KOSEI_CLI=$<TARGET_FILE:kosei-cli>;KOSEI_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data;PYTHONDONTWRITEBYTECODE=1")
  # kosei_dask on a two-worker LocalCluster against kosei-cli batch (README "Dask"); exit 77
  # (skipped) without dask.distributed or the shared data, a failure then with CI=true.
  add_test(NAME python_dask
           COMMAND ${Python_EXECUTABLE} test_dask.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_dask PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KOSEI_CLI=$<TARGET_FILE:kosei-cli>;KOSEI_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data;PYTHONDONTWRITEBYTECODE=1")
  # examples/analyse_folder.py headless on the wave takes and the walks: its PNGs and CSV.
  add_test(NAME example_analyse_folder
           COMMAND ${Python_EXECUTABLE} test_example.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(example_analyse_folder PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
    ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KOSEI_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data;PYTHONDONTWRITEBYTECODE=1")
  # cmake --install of the module into a temporary prefix, imported from there (README "Python").
  add_test(NAME python_install
           COMMAND ${Python_EXECUTABLE} -m unittest -v test_install
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_install PROPERTIES ENVIRONMENT
    "KOSEI_BUILD_DIR=${CMAKE_BINARY_DIR};KOSEI_CMAKE=${CMAKE_COMMAND};KOSEI_PYTHON_INSTALL_DIR=${KOSEI_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

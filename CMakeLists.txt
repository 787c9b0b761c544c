cmake_minimum_required(VERSION 3.20)
project(kosei VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(KOSEI_BUILD_VIEWER "Build the OpenGL viewer and render library" ON)
option(KOSEI_BUILD_TESTS "Build the test suite" ON)
option(KOSEI_BUILD_BENCH "Build the Google Benchmark target `bench`" ON)
# The Python module `kosei` (python/); the core is then built position-independent so that it can
# link into the module.
option(KOSEI_BUILD_PYTHON "Build the Python module kosei (pybind11, numpy)" ON)
option(KOSEI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets for the file readers (clang only; scripts/fuzz.sh builds and runs them).
option(KOSEI_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

# Warnings are errors on the project's own targets only (dependencies are system headers).
function(kosei_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Werror)
  # GCC 12 at -O3 (Release) reports `"literal" + std::string` inside libstdc++ as overlapping
  # memcpy (-Wrestrict, GCC bug 105329): a false positive in the standard library, not ours.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

if(KOSEI_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KOSEI_BUILD_FUZZ needs clang (CXX=clang++)")
  endif()
  # Every library is instrumented for coverage-guided fuzzing and checked by the sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(KOSEI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)

if(KOSEI_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Debian's interpreter (python3-numpy, python3-dev) rather than one that comes first on PATH
  # (pyenv, a virtualenv without numpy); -DPython_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
endif()

# The layer order of core/ and app/ (cmake/check_layers.cmake): checked now, and by the build
# (target check_layers, before any library) whenever a source file changes.
include(cmake/check_layers.cmake)
file(GLOB_RECURSE KOSEI_LAYER_CHECK_INPUTS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/*.h ${PROJECT_SOURCE_DIR}/core/*.cpp
     ${PROJECT_SOURCE_DIR}/render/*.h ${PROJECT_SOURCE_DIR}/render/*.cpp
     ${PROJECT_SOURCE_DIR}/app/*.h ${PROJECT_SOURCE_DIR}/app/*.cpp
     ${PROJECT_SOURCE_DIR}/cli/*.h ${PROJECT_SOURCE_DIR}/cli/*.cpp
     ${PROJECT_SOURCE_DIR}/bench/*.h ${PROJECT_SOURCE_DIR}/bench/*.cpp
     ${PROJECT_SOURCE_DIR}/fuzz/*.h ${PROJECT_SOURCE_DIR}/fuzz/*.cpp
     ${PROJECT_SOURCE_DIR}/python/*.h ${PROJECT_SOURCE_DIR}/python/*.cpp)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/check_layers.stamp
  COMMAND ${CMAKE_COMMAND} -DKOSEI_ROOT=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/check_layers.stamp
  DEPENDS ${KOSEI_LAYER_CHECK_INPUTS} ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the layer order of core/ and app/"
  VERBATIM)
add_custom_target(check_layers ALL DEPENDS ${CMAKE_BINARY_DIR}/check_layers.stamp)

add_subdirectory(core)
add_subdirectory(cli)
if(KOSEI_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(KOSEI_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(KOSEI_BUILD_VIEWER)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(glfw3 3.3 REQUIRED)
  find_package(glm REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  add_subdirectory(render)
  add_subdirectory(app)
endif()
if(KOSEI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(KOSEI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

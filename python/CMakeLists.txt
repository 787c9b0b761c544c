# The Python module `kosei` (pybind11 and numpy from Debian: pybind11-dev, python3-dev,
# python3-numpy). Built into build/python: `PYTHONPATH=build/python python3 -c "import kosei"`;
# `cmake --install` puts it into the interpreter's site-packages (or KOSEI_PYTHON_INSTALL_DIR).
find_package(pybind11 2.6 CONFIG REQUIRED)
pybind11_add_module(kosei_python MODULE module.cpp motion_binding.cpp analysis_binding.cpp)
set_target_properties(kosei_python PROPERTIES OUTPUT_NAME kosei
                                              LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(kosei_python PRIVATE kosei_core)
kosei_warnings(kosei_python)

if(NOT KOSEI_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
    OUTPUT_VARIABLE KOSEI_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
install(TARGETS kosei_python LIBRARY DESTINATION ${KOSEI_PYTHON_INSTALL_DIR})

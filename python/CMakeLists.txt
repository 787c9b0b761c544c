# The Python module `kosei` (pybind11 and numpy from Debian: pybind11-dev, python3-dev,
# python3-numpy). Built into build/python: `PYTHONPATH=build/python python3 -c "import kosei"`.
find_package(pybind11 2.6 CONFIG REQUIRED)
pybind11_add_module(kosei_python MODULE module.cpp motion_binding.cpp analysis_binding.cpp
                                         synthesis_binding.cpp)
set_target_properties(kosei_python PROPERTIES OUTPUT_NAME kosei
                                              LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(kosei_python PRIVATE kosei_core)
kosei_warnings(kosei_python)
# kosei_dask (README "Dask"): a plain Python module next to the built one, so the same
# PYTHONPATH imports both.
configure_file(kosei_dask.py ${CMAKE_CURRENT_BINARY_DIR}/kosei_dask.py COPYONLY)

# `cmake --install build [--prefix P] --component python` puts the module into
# P/lib/pythonX.Y/<site>, where <site> is the last part of the interpreter's own platlib:
# dist-packages for Debian's interpreter (whose sys.path has /usr/local/lib/python3.11/
# dist-packages, so the default prefix /usr/local needs no PYTHONPATH), site-packages elsewhere.
# -DKOSEI_PYTHON_INSTALL_DIR=... (relative to the prefix, or absolute) chooses another folder.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import os, sysconfig; print(os.path.basename(sysconfig.get_path('platlib')))"
  OUTPUT_VARIABLE kosei_site_name OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(KOSEI_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${kosei_site_name}"
    CACHE STRING "Where cmake --install puts the module kosei, relative to the prefix")
install(TARGETS kosei_python LIBRARY DESTINATION ${KOSEI_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES kosei_dask.py DESTINATION ${KOSEI_PYTHON_INSTALL_DIR} COMPONENT python)

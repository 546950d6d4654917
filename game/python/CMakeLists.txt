# The Python module `dbugsim` (pybind11 from Debian's pybind11-dev), for Debian's interpreter
# /usr/bin/python3 (not whatever python3 comes first on PATH). It links the CLI's objects, so a
# run from Python is the CLI's run; it lands in build/python/.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(dbugsim_python MODULE NO_EXTRAS module.cpp env.cpp support.cpp)
set_target_properties(dbugsim_python PROPERTIES OUTPUT_NAME dbugsim
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(dbugsim_python PRIVATE dbugsim_cli)

# The Python package `dbugsim` (pybind11 from Debian's pybind11-dev), for Debian's interpreter
# /usr/bin/python3 (not whatever python3 comes first on PATH): the extension dbugsim._core, which
# links the CLI's objects so that a run from Python is the CLI's run, and the package's Python
# files (dbugsim/: __init__.py, gym.py). It lands in build/python/dbugsim/.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(dbugsim_python MODULE NO_EXTRAS module.cpp env.cpp gym_core.cpp support.cpp)
set_target_properties(dbugsim_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/dbugsim)
foreach(file __init__.py gym.py _spaces.py)
  configure_file(dbugsim/${file} ${CMAKE_BINARY_DIR}/python/dbugsim/${file} COPYONLY)
endforeach()
target_link_libraries(dbugsim_python PRIVATE dbugsim_cli game_learning)

# dbugsim: a 2D robot simulator built like a small game engine, reference implementation
# of D-Bug0. Targets: engine (core, no robot code), game (robot, brains, scenarios),
# dbugsim (headless CLI) and the tests.
cmake_minimum_required(VERSION 3.25)
project(dbugsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The binary lands at build/dbugsim, where the README and tools expect it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(DBUGSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DBUGSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs in tools/" ON)
option(DBUGSIM_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies sanitizers)" OFF)
option(DBUGSIM_BUILD_PYTHON "Build the Python module dbugsim (game/python) for /usr/bin/python3" ON)

find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(muparser 2.3 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

add_compile_options(-Wall -Wextra -Wpedantic)

# e.g. -DDBUGSIM_SANITIZE=address,undefined: every target built with those sanitizers, and
# any report fails (no recovery).
set(DBUGSIM_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list, empty for none")
if(DBUGSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DBUGSIM_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for the fuzzer in every library; the targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT DBUGSIM_SANITIZE)
    set(DBUGSIM_SANITIZE "address,undefined")
  endif()
endif()
if(DBUGSIM_SANITIZE)
  add_compile_options(-fsanitize=${DBUGSIM_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${DBUGSIM_SANITIZE})
endif()

# The Python module is loaded into an interpreter built without sanitizers: not in those builds.
if(DBUGSIM_SANITIZE OR DBUGSIM_FUZZ)
  set(DBUGSIM_BUILD_PYTHON OFF)
endif()
if(DBUGSIM_BUILD_PYTHON)
  # The libraries go into a shared module too. Without interposition (nothing replaces our
  # functions at load time) the compiler inlines as it does for the executables.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

add_subdirectory(engine)
add_subdirectory(game)
if(DBUGSIM_BUILD_PYTHON)
  add_subdirectory(game/python)
endif()
if(DBUGSIM_BUILD_BENCHMARKS)
  add_subdirectory(tools)
endif()

if(DBUGSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(DBUGSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

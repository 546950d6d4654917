# The game-engine core: entities, the fixed tick loop and the Box2D physics world.
# Box2D is a PRIVATE dependency: nothing outside engine/src sees its types.
add_library(engine STATIC
  src/canvas.cpp
  src/chart.cpp
  src/csv.cpp
  src/decimal.cpp
  src/file_input.cpp
  src/file_output.cpp
  src/mcap.cpp
  src/geometry.cpp
  src/occupancy_grid.cpp
  src/physics_world.cpp
  src/printable.cpp
  src/recording.cpp
  src/tick_loop.cpp
)
target_include_directories(engine PUBLIC include PRIVATE src)
find_package(GIF REQUIRED)
# SLEEF: the elementary functions of robot motion (engine/elementary.h).
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET GLOBAL sleef)
target_link_libraries(engine PUBLIC PkgConfig::SLEEF
                      PRIVATE box2d::box2d ZLIB::ZLIB GIF::GIF PkgConfig::STB ${CMAKE_DL_LIBS})
# Text in pictures uses DejaVu Sans from Debian's fonts-dejavu-core (tools/setup.sh).
set(DBUGSIM_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for text in pictures")
target_compile_definitions(engine PRIVATE DBUGSIM_FONT_PATH="${DBUGSIM_FONT_PATH}")

# The drawing library: Canvas's SDL2 backend, opened by the first Canvas (canvas_backend.h), so
# that commands that draw nothing load no SDL. It sits beside the programs in the build folder;
# canvas.cpp also knows its path there.
find_package(SDL2 REQUIRED)
pkg_check_modules(SDL2_TTF REQUIRED IMPORTED_TARGET SDL2_ttf)
add_library(dbugsim_draw MODULE src/sdl_canvas.cpp)
set_target_properties(dbugsim_draw PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(dbugsim_draw PRIVATE include src)
target_link_libraries(dbugsim_draw PRIVATE SDL2::SDL2 PkgConfig::SDL2_TTF)
add_dependencies(engine dbugsim_draw)
set_source_files_properties(src/canvas.cpp PROPERTIES COMPILE_DEFINITIONS
                            DBUGSIM_DRAWING_LIBRARY="$<TARGET_FILE:dbugsim_draw>")

# The interactive window (SDL2 + Dear ImGui), a separate target: only the editor links it.
# Debian's Dear ImGui 1.86: libimgui.a has the core and the SDL2 platform backend; the
# SDL_Renderer backend ships only as source.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
set(IMGUI_SDLRENDERER_SOURCE
    /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_sdlrenderer.cpp CACHE FILEPATH
    "Dear ImGui's SDL_Renderer backend source")
# Its own include folder: only what links engine_ui (the editor) can include engine/window.h.
add_library(engine_ui STATIC ui/src/window.cpp ${IMGUI_SDLRENDERER_SOURCE})
target_include_directories(engine_ui PUBLIC ui/include PRIVATE ui/src /usr/include/imgui/backends)
target_link_libraries(engine_ui PUBLIC engine PkgConfig::IMGUI PRIVATE SDL2::SDL2)
# Third-party source: not ours to warn about.
set_source_files_properties(${IMGUI_SDLRENDERER_SOURCE} PROPERTIES COMPILE_OPTIONS "-w")

# The game-engine core: entities, the fixed tick loop and the Box2D physics world.
# Box2D is a PRIVATE dependency: nothing outside engine/src sees its types.
add_library(engine STATIC
  src/canvas.cpp
  src/file_output.cpp
  src/geometry.cpp
  src/physics_world.cpp
  src/recording.cpp
  src/tick_loop.cpp
)
target_include_directories(engine PUBLIC include PRIVATE src)
find_package(ZLIB REQUIRED)
find_package(GIF REQUIRED)
find_package(SDL2 REQUIRED)
pkg_check_modules(SDL2_TTF REQUIRED IMPORTED_TARGET SDL2_ttf)
target_link_libraries(engine PRIVATE box2d::box2d ZLIB::ZLIB GIF::GIF SDL2::SDL2
                      PkgConfig::SDL2_TTF PkgConfig::STB)
# Text in pictures uses DejaVu Sans from Debian's fonts-dejavu-core (tools/setup.sh).
set(DBUGSIM_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for text in pictures")
target_compile_definitions(engine PRIVATE DBUGSIM_FONT_PATH="${DBUGSIM_FONT_PATH}")

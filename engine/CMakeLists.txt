# The game-engine core: entities, the fixed tick loop and the Box2D physics world.
# Box2D is a PRIVATE dependency: nothing outside engine/src sees its types.
add_library(engine STATIC
  src/file_output.cpp
  src/geometry.cpp
  src/physics_world.cpp
  src/recording.cpp
  src/tick_loop.cpp
)
target_include_directories(engine PUBLIC include PRIVATE src)
find_package(ZLIB REQUIRED)
target_link_libraries(engine PRIVATE box2d::box2d ZLIB::ZLIB)

# Benchmarks (Google Benchmark): performance targets live here, never in unit tests.
find_package(benchmark REQUIRED)
foreach(name dbug0_benchmark baselines_benchmark map_benchmark navigation_benchmark tracks_benchmark)
  add_executable(${name} benchmarks/${name}.cpp)
  target_link_libraries(${name} PRIVATE game_all benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE DBUGSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_executable(learning_benchmark benchmarks/learning_benchmark.cpp)
target_link_libraries(learning_benchmark PRIVATE game_learning benchmark::benchmark)

# The robot side: kinematics, sensing, brains, scenarios, metrics, the CLI and the editor.
add_library(game STATIC
  src/agents.cpp
  src/benchmark.cpp
  src/experiment.cpp
  src/generator.cpp
  src/intervals.cpp
  src/kinematics.cpp
  src/map_file.cpp
  src/mcap_export.cpp
  src/metrics.cpp
  src/orca.cpp
  src/planner.cpp
  src/planner_settings.cpp
  src/prediction.cpp
  src/planning_threads.cpp
  src/reference_paths.cpp
  src/recorder.cpp
  src/scenario.cpp
  src/scenario_writer.cpp
  src/scene_view.cpp
  src/settings.cpp
  src/simulation.cpp
  src/suite.cpp
  src/trajectory.cpp
  src/work_budget.cpp
)
target_include_directories(game PUBLIC include PRIVATE src)
target_link_libraries(game PUBLIC engine Eigen3::Eigen Threads::Threads
                      PRIVATE yaml-cpp muparser::muparser ZLIB::ZLIB PkgConfig::STB
                              nlohmann_json::nlohmann_json)
target_compile_definitions(game PRIVATE DBUGSIM_VERSION="${PROJECT_VERSION}")
# Nothing reads errno after maths calls; without it sqrt inlines on the planner's hot path.
# IEEE results are unchanged.
target_compile_options(game PRIVATE -fno-math-errno)

# The planners. Each registers itself (game/planner.h): adding one is its own .h/.cpp pair and
# one line here.
add_library(game_planners STATIC
  src/bug0.cpp
  src/dbug0.cpp
  src/dwa.cpp
  src/mppi.cpp
  src/orca_planner.cpp
  src/rollout.cpp
  src/rollout_lanes_avx.cpp
  src/rollout_lanes_avx512.cpp
)
target_link_libraries(game_planners PUBLIC game)
target_compile_options(game_planners PRIVATE -fno-math-errno)
# D-Bug0's SIMD lanes: each instruction set only where rollout.cpp finds it at run time, and no
# fused multiply-adds, which would round differently from the scalar rollout (rollout_lanes.h).
set_source_files_properties(src/rollout_lanes_avx.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx;-ffp-contract=off")
set_source_files_properties(src/rollout_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-ffp-contract=off")

# The scene generators (`dbugsim generate`). Each registers itself (game/generator.h): adding
# one is its own file and one line here.
add_library(game_generators STATIC
  src/generators/corridor.cpp
  src/generators/crowd_crossing.cpp
  src/generators/paper_perturbed.cpp
  src/generators/random_field.cpp
)
target_link_libraries(game_generators PUBLIC game)
# The agents' behaviours (game/agents.h). Each registers itself: adding one is its own file and
# one line here.
add_library(game_agents STATIC
  src/agents/linear.cpp
  src/agents/orca_agent.cpp
  src/agents/social_force.cpp
)
target_link_libraries(game_agents PUBLIC game)
target_compile_options(game_agents PRIVATE -fno-math-errno)

# What programs link: the core, every planner, generator and agent behaviour. Nothing names their
# symbols, so their archives are linked whole or the linker would drop their registrations.
add_library(game_all INTERFACE)
target_link_libraries(game_all INTERFACE game "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_planners>"
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_generators>"
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_agents>")

# The headless command line: its commands as objects and main, so that a test can build the
# same program with a planner of its own (tests/CMakeLists.txt).
add_library(dbugsim_cli OBJECT
  cli/benchmark_command.cpp
  cli/benchmark_report.cpp
  cli/experiment_command.cpp
  cli/generate_command.cpp
  cli/overrides.cpp
  cli/progress.cpp
  cli/replay_command.cpp
  cli/report.cpp
  cli/run_command.cpp
)
target_include_directories(dbugsim_cli PUBLIC cli)
target_link_libraries(dbugsim_cli PUBLIC game_all CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(dbugsim_cli PUBLIC DBUGSIM_VERSION="${PROJECT_VERSION}")
set(DBUGSIM_CLI_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp CACHE INTERNAL "")
add_executable(dbugsim cli/main.cpp)
target_link_libraries(dbugsim PRIVATE dbugsim_cli)

add_subdirectory(editor)

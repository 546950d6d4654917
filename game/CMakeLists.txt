# The robot side: kinematics, sensing, brains, scenarios, metrics, the CLI and the editor.
add_library(game STATIC
  src/agents/agents.cpp
  src/agents/respawn.cpp
  src/core/planning_threads.cpp
  src/core/previous_implementation.cpp
  src/core/settings.cpp
  src/eval/batch.cpp
  src/eval/benchmark.cpp
  src/eval/benchmark_plan.cpp
  src/eval/benchmark_report.cpp
  src/eval/comparison.cpp
  src/eval/confidence_intervals.cpp
  src/eval/episode.cpp
  src/eval/episode_csv.cpp
  src/eval/experiment.cpp
  src/eval/suite.cpp
  src/generators/generator.cpp
  src/io/mcap_export.cpp
  src/io/recorder.cpp
  src/planners/planner.cpp
  src/planners/global_planner.cpp
  src/planners/planner_settings.cpp
  src/render/scene_drawing.cpp
  src/render/scene_figures.cpp
  src/robot/kinematics.cpp
  src/robot/orca_solver.cpp
  src/robot/prediction.cpp
  src/scenario/agents_reader.cpp
  src/scenario/limits.cpp
  src/scenario/map_file.cpp
  src/scenario/track_file.cpp
  src/scenario/motions.cpp
  src/scenario/obstacles_reader.cpp
  src/scenario/scenario.cpp
  src/scenario/scenario_writer.cpp
  src/scenario/settings_reader.cpp
  src/scenario/shapes.cpp
  src/world/agent_systems.cpp
  src/world/expression.cpp
  src/world/metrics.cpp
  src/world/navigation.cpp
  src/world/obstacle_view.cpp
  src/world/run_scenario.cpp
  src/world/simulation.cpp
  src/world/trajectory.cpp
  src/world/work_budget.cpp
)
target_include_directories(game PUBLIC include PRIVATE src)
target_link_libraries(game PUBLIC engine Eigen3::Eigen Threads::Threads
                      PRIVATE yaml-cpp muparser::muparser ZLIB::ZLIB PkgConfig::STB
                              nlohmann_json::nlohmann_json)
target_compile_definitions(game PRIVATE DBUGSIM_VERSION="${PROJECT_VERSION}")
# Nothing reads errno after maths calls; without it sqrt inlines on the planner's hot path.
# IEEE results are unchanged.
target_compile_options(game PRIVATE -fno-math-errno)

# The planners. Each registers itself (game/planners/planner.h): adding one is its own .h/.cpp pair and
# one line here.
add_library(game_planners STATIC
  src/planners/bug0.cpp
  src/planners/dbug0/dbug0.cpp
  src/planners/dwa.cpp
  src/planners/mppi.cpp
  src/planners/orca.cpp
  src/planners/social_force.cpp
  src/planners/sarl/sarl.cpp
  src/planners/sarl/sarl_network.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/sarl_weights.cpp
  src/planners/dbug0/rollout.cpp
  src/planners/dbug0/rollout_lanes_avx.cpp
  src/planners/dbug0/rollout_lanes_avx512.cpp
)
# SARL's trained weights, built into the program (assets/models/sarl/SOURCE.md).
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sarl_weights.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/assets/models/sarl/rl_model.f32
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/sarl_weights.cpp -DSYMBOL=kSarlWeights
          -P ${PROJECT_SOURCE_DIR}/tools/embed.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/assets/models/sarl/rl_model.f32 ${PROJECT_SOURCE_DIR}/tools/embed.cmake
  COMMENT "Building SARL's weights in")
target_link_libraries(game_planners PUBLIC game)
target_include_directories(game_planners PRIVATE src)
target_compile_options(game_planners PRIVATE -fno-math-errno)
# D-Bug0's SIMD lanes: each instruction set only where rollout.cpp finds it at run time, and no
# fused multiply-adds, which would round differently from the scalar rollout (rollout_lanes.h).
set_source_files_properties(src/planners/dbug0/rollout_lanes_avx.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx;-ffp-contract=off")
set_source_files_properties(src/planners/dbug0/rollout_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-ffp-contract=off")

# The scene generators (`dbugsim generate`). Each registers itself (game/generators/generator.h): adding
# one is its own file and one line here.
add_library(game_generators STATIC
  src/generators/corridor.cpp
  src/generators/crowd_crossing.cpp
  src/generators/crowdnav_plus.cpp
  src/generators/paper_perturbed.cpp
  src/generators/pedestrians.cpp
  src/generators/random_field.cpp
  src/generators/pedestrian_recordings.cpp
)
# The ETH/UCY recordings, built into the program (assets/pedestrians/SOURCE.md).
foreach(recording biwi_eth:kBiwiEth biwi_hotel:kBiwiHotel crowds_zara01:kCrowdsZara01
        crowds_zara02:kCrowdsZara02 students001:kStudents001)
  string(REPLACE ":" ";" parts ${recording})
  list(GET parts 0 file)
  list(GET parts 1 symbol)
  set(input ${PROJECT_SOURCE_DIR}/assets/pedestrians/${file}.txt)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/recording_${file}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/tools/embed.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/tools/embed.cmake
    COMMENT "Building the ${file} recording in")
  target_sources(game_generators PRIVATE ${output})
endforeach()
target_link_libraries(game_generators PUBLIC game)
# The agents' behaviours (game/agents/agents.h). Each registers itself: adding one is its own file and
# one line here.
add_library(game_agents STATIC
  src/agents/linear.cpp
  src/agents/orca_agent.cpp
  src/agents/crowdnav_sf.cpp
  src/agents/social_force.cpp
  src/agents/replay.cpp
)
target_link_libraries(game_agents PUBLIC game)
target_compile_options(game_agents PRIVATE -fno-math-errno)
# Episode metrics beside the built-in ones (game/eval/episode.h). Each registers itself: adding
# one is its own file and one line here.
add_library(game_metrics STATIC
  src/eval/crowdnav_metrics.cpp
  src/eval/navigation_metrics.cpp
  src/eval/social_metrics.cpp
)
target_link_libraries(game_metrics PUBLIC game)

# What programs link: the core, every planner, generator, agent behaviour and added metric. Nothing names their
# symbols, so their archives are linked whole or the linker would drop their registrations.
add_library(game_all INTERFACE)
target_link_libraries(game_all INTERFACE game "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_planners>"
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_generators>"
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_agents>"
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_metrics>")

# Navigation as a learning task (game/learning/nav_task.h), what the Python module's dbugsim.gym
# steps: on every planner's library, for CrowdNav's action set (SARL's).
add_library(game_learning STATIC src/learning/nav_task.cpp)
target_link_libraries(game_learning PUBLIC game_all)
target_compile_options(game_learning PRIVATE -fno-math-errno)

# The headless command line: its commands as objects and main, so that a test can build the
# same program with a planner of its own (tests/CMakeLists.txt).
add_library(dbugsim_cli OBJECT
  cli/benchmark_command.cpp
  cli/experiment_command.cpp
  cli/generate_command.cpp
  cli/outputs.cpp
  cli/overrides.cpp
  cli/progress.cpp
  cli/replay_command.cpp
  cli/report.cpp
  cli/run_command.cpp
  cli/settings_command.cpp
)
target_include_directories(dbugsim_cli PUBLIC cli)
target_link_libraries(dbugsim_cli PUBLIC game_all CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(dbugsim_cli PUBLIC DBUGSIM_VERSION="${PROJECT_VERSION}")
set(DBUGSIM_CLI_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp CACHE INTERNAL "")
add_executable(dbugsim cli/main.cpp)
target_link_libraries(dbugsim PRIVATE dbugsim_cli)

add_subdirectory(editor)

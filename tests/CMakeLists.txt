# The test suite: GoogleTest units (mirroring engine/ and game/) and CLI checks, all via CTest.
include(GoogleTest)

add_executable(dbugsim_tests
  engine/chart_test.cpp
  engine/csv_test.cpp
  engine/file_input_test.cpp
  engine/file_output_test.cpp
  engine/geometry_test.cpp
  engine/mcap_test.cpp
  engine/occupancy_grid_test.cpp
  engine/physics_world_test.cpp
  engine/recording_test.cpp
  engine/registry_test.cpp
  engine/workers_test.cpp
  engine/tick_loop_test.cpp
  game/agents/agents_test.cpp
  game/agents/respawn_test.cpp
  game/agents/replay_test.cpp
  game/eval/benchmark_test.cpp
  game/learning/nav_task_test.cpp
  game/eval/social_metrics_test.cpp
  game/eval/confidence_intervals_test.cpp
  game/eval/crowdnav_metrics_test.cpp
  game/eval/experiment_test.cpp
  game/generators/generator_test.cpp
  game/generators/pedestrians_test.cpp
  game/io/recorder_test.cpp
  game/planners/bug0_test.cpp
  game/planners/dbug0_test.cpp
  game/planners/differential_evolution_test.cpp
  game/planners/global_planner_test.cpp
  game/planners/dwa_test.cpp
  game/planners/mppi_test.cpp
  game/planners/sarl_planner_test.cpp
  game/planners/social_force_test.cpp
  game/planners/sarl_test.cpp
  game/planners/test_planner_test.cpp
  game/render/scene_figures_test.cpp
  game/robot/kinematics_test.cpp
  game/robot/robot_models_test.cpp
  game/robot/limits_test.cpp
  game/robot/orca_solver_test.cpp
  game/scenario/map_file_test.cpp
  game/scenario/scenario_test.cpp
  game/scenario/scenario_writer_test.cpp
  game/scenario/track_file_test.cpp
  game/world/lidar_test.cpp
  game/world/navigation_test.cpp
  game/world/robots_test.cpp
  game/world/simulation_test.cpp
  game/world/waypoints_test.cpp
  planners/straight_planner.cpp
)
target_link_libraries(dbugsim_tests PRIVATE game_all game_learning GTest::gtest_main PkgConfig::STB ZLIB::ZLIB
                      muparser::muparser nlohmann_json::nlohmann_json)
target_compile_definitions(dbugsim_tests PRIVATE
  DBUGSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DBUGSIM_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
target_include_directories(dbugsim_tests PRIVATE game)
gtest_discover_tests(dbugsim_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# docs/extending.md's recipes followed in files of the test tree's own: a scene generator and an
# agent behaviour and an episode metric, each its own file and a line here.
add_executable(dbugsim_extension_tests extensions/extensions_test.cpp extensions/drift_agent.cpp
               extensions/posts_generator.cpp extensions/goal_distance_metric.cpp)
target_link_libraries(dbugsim_extension_tests PRIVATE game_all GTest::gtest_main)
gtest_discover_tests(dbugsim_extension_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# dbugsim with a planner of the test tree's own, to show a planner is one file and a line here.
add_executable(dbugsim_with_test_planner ${DBUGSIM_CLI_MAIN} planners/straight_planner.cpp)
target_link_libraries(dbugsim_with_test_planner PRIVATE dbugsim_cli)

add_executable(dbugsim_cli_tests cli/benchmark_test.cpp cli/cli_test.cpp cli/hostile_input_test.cpp
               cli/mcap_test.cpp cli/test_planner_test.cpp)
target_link_libraries(dbugsim_cli_tests PRIVATE engine GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(dbugsim_cli_tests PRIVATE
  DBUGSIM_BINARY="$<TARGET_FILE:dbugsim>"
  DBUGSIM_TEST_PLANNER_BINARY="$<TARGET_FILE:dbugsim_with_test_planner>"
  DBUGSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DBUGSIM_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
add_dependencies(dbugsim_cli_tests dbugsim dbugsim-editor dbugsim_with_test_planner)
gtest_discover_tests(dbugsim_cli_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

add_executable(dbugsim_editor_tests editor/editor_test.cpp)
target_link_libraries(dbugsim_editor_tests PRIVATE editor GTest::gtest_main)
target_compile_definitions(dbugsim_editor_tests PRIVATE DBUGSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dbugsim_editor_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES ENVIRONMENT SDL_VIDEODRIVER=dummy)

# The Python module's tests (pytest, Debian's /usr/bin/python3), in builds that have the module.
if(DBUGSIM_BUILD_PYTHON)
  add_test(NAME python COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                               ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DBUGSIM_BINARY=$<TARGET_FILE:dbugsim>;DBUGSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # The example that learns (docs/python.md), a minute of PPO: it must beat random actions.
  add_test(NAME learning_example COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/learning_example.py
                                         --minutes 1 --check)
  set_tests_properties(learning_example PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
                       TIMEOUT 900)
endif()

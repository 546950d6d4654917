# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++ -DDBUGSIM_FUZZ=ON;
# tools/fuzz.sh builds and runs them.
foreach(target fuzz_scenario fuzz_recording fuzz_episodes)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE game_all)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

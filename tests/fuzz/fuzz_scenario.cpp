// libFuzzer target: the scenario loader (YAML and motion expressions). Any input must either
// load or give an engine::InputError; anything else (a crash, another exception, a sanitizer
// report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/input_error.h"
#include "game/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    game::ParseScenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const engine::InputError&) {
  }
  return 0;
}

// libFuzzer target: the recording reader, the checks of a run's rows, and rebuilding a run
// from what it read. Any input
// must read with or without a problem, and a readable one must either give its scenario and
// settings or an engine::InputError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/input_error.h"
#include "engine/recording.h"
#include "game/io/recorder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const engine::RecordingRead read = engine::ParseRecording(std::span(data, size), "fuzz.rec");
  if (read.problem || game::CheckRunRows(read.recording, "fuzz.rec")) return 0;
  try {
    game::ReplaySourceOf(read.recording, "fuzz.rec");
  } catch (const engine::InputError&) {
  }
  return 0;
}

// libFuzzer target: the reader of episodes.csv (what --resume and merge read back), whole and as a
// journal cut off anywhere. Any input must read or give an engine::InputError; anything else is
// a bug. What reads must write back as it was read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/input_error.h"
#include "game/eval/benchmark.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool torn : {false, true}) {
    try {
      for (const game::EpisodeRecord& record : game::ParseEpisodeCsv(text, "fuzz.csv", torn)) {
        const std::string row = game::EpisodeCsvRow(record);
        const auto again = game::ParseEpisodeCsv(game::EpisodeCsvHeader() + row, "row.csv");
        if (again.size() != 1 || game::EpisodeCsvRow(again[0]) != row) __builtin_trap();
      }
    } catch (const engine::InputError&) {
    }
  }
  return 0;
}

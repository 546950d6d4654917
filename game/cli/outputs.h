// The files one command reads and writes must be different files: two outputs on one path
// would leave only the last, and an output on an input would replace what was read.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cli {

/// A file a command reads or writes, by the option (or argument) that names it.
struct NamedPath {
  std::string option;  ///< "--record", "SCENARIO"
  std::optional<std::string> path;
  bool output = true;
};

/// Throws UsageError naming the later option if an output is the same file as another path
/// (the same file however spelled: through links and relative paths; "-", standard output,
/// is no file).
void CheckDistinctFiles(const std::vector<NamedPath>& paths);

}  // namespace cli

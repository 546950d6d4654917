// Outputs that would overwrite each other or an input, refused.
#include "outputs.h"

#include <filesystem>

#include "usage_error.h"

namespace cli {

namespace {

namespace fs = std::filesystem;

// The file a path names, however spelled: links resolved as far as they exist.
fs::path Resolved(const std::string& path) {
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(fs::absolute(path), error);
  return error ? fs::absolute(path).lexically_normal() : resolved;
}

}  // namespace

void CheckDistinctFiles(const std::vector<NamedPath>& paths) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (!paths[i].path || *paths[i].path == "-") continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (!paths[j].path || *paths[j].path == "-") continue;
      if (!paths[i].output && !paths[j].output) continue;
      if (Resolved(*paths[i].path) != Resolved(*paths[j].path)) continue;
      throw UsageError(paths[i].option, *paths[i].path + " is the file " + paths[j].option +
                                            (paths[j].output ? " writes" : " reads") +
                                            "; give each output a file of its own");
    }
  }
}

}  // namespace cli

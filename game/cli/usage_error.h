// A bad command-line value, reported as `dbugsim: --option: problem` and exit status 2.
#pragma once

#include <stdexcept>
#include <string>

#include "game/core/request_error.h"

namespace cli {

/// what() is `--option: problem`; main prefixes `dbugsim: `.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  UsageError(const std::string& option, const std::string& problem)
      : std::runtime_error(option + ": " + problem) {}
};

/// A library's RequestError under the option that asks for it: parameter `seed_base` is
/// `--seed-base`, `set planner.KEY` is `--set planner.KEY`.
inline UsageError AsUsageError(const game::RequestError& error) {
  std::string option = "--" + error.Parameter();
  for (char& c : option) {
    if (c == ' ') break;
    if (c == '_') c = '-';
  }
  return UsageError(option, error.Problem());
}

}  // namespace cli

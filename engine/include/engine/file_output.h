// Writing output files so they are never half-written: to a temporary name in the same
// folder, then renamed into place. A failure leaves any previous file untouched.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace engine {

/// A file could not be written; what() names the file and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Replaces path with content atomically (same-folder temporary + rename). Throws OutputError.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace engine

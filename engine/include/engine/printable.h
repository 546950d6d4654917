// Text for messages: user text made safe to print on one line, and lists joined.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace engine {

/// text with every control character and DEL written as an escape (\n, \r, \t, \x1b, ...), so
/// that user text echoed in a message keeps it on one line and cannot drive the terminal.
std::string Printable(std::string_view text);

/// names with separator between them: Joined({"a", "b"}) is "a,b".
std::string Joined(const std::vector<std::string>& names, std::string_view separator = ",");

}  // namespace engine

// Reading user files with a bound on what a hostile or endless input can cost.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace engine {

/// Reads a whole file of at most limit bytes, stopping as soon as there is more, so an endless
/// pipe costs no more than the limit. A pipe (process substitution, a named pipe) is read as its
/// writer writes it; a device, a socket or a folder is refused, as is a pipe nothing wrote to
/// (it would otherwise wait for ever). Throws InputError naming path and saying what it is;
/// `what` ("scenario file", "recording") names the kind of file in the messages.
/// inspect, if given, sees the first bytes (at least 64 KiB, or the whole file if shorter) before
/// the rest is read and may throw to stop there: a stream that is not what it should be is then
/// refused without reading it to the limit.
std::string ReadFileBounded(const std::filesystem::path& path, std::size_t limit,
                            const std::string& what,
                            const std::function<void(std::string_view)>& inspect = {});

}  // namespace engine

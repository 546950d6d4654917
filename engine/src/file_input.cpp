// Bounded reads of user files.
#include "engine/file_input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "engine/input_error.h"

namespace engine {

std::string ReadFileBounded(const std::filesystem::path& path, std::size_t limit,
                            const std::string& what,
                            const std::function<void(std::string_view)>& inspect) {
  const std::string file = path.string();
  // Not blocking on open: a named pipe nothing writes to would wait for ever.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int error = errno;
    switch (error) {
      case ENOENT:
        throw InputError(file, 0, 0, "does not exist");
      case ENOTDIR:
        throw InputError(file, 0, 0, "does not exist (a part of the path is not a folder)");
      case ELOOP:
        throw InputError(file, 0, 0, "is a loop of symbolic links, not a " + what);
      default:
        throw InputError(file, 0, 0, "cannot open " + what + ": " + std::strerror(error));
    }
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  bool pipe = false;
  if (::fstat(fd, &info) == 0) {
    if (S_ISDIR(info.st_mode)) throw InputError(file, 0, 0, "is a folder, not a " + what);
    if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode) || S_ISSOCK(info.st_mode)) {
      throw InputError(file, 0, 0,
                       std::string(S_ISCHR(info.st_mode)   ? "is a character device"
                                   : S_ISBLK(info.st_mode) ? "is a block device"
                                                           : "is a socket") +
                           ", not a " + what);
    }
    if (S_ISREG(info.st_mode) && static_cast<std::uint64_t>(info.st_size) > limit) {
      throw InputError(file, 0, 0,
                       what + " is " + std::to_string(info.st_size) + " bytes; the limit is " +
                           std::to_string(limit));
    }
    // A pipe (<(command), a named pipe) is read as its writer writes it.
    pipe = S_ISFIFO(info.st_mode);
    if (pipe) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  }
  constexpr std::size_t kChunk = 65536;
  std::string bytes;
  bool inspected = !inspect;
  char chunk[kChunk];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(file, 0, 0, "cannot read " + what + ": " + std::strerror(errno));
    }
    if (!inspected && (n == 0 || bytes.size() >= kChunk)) {
      inspect(bytes);
      inspected = true;
    }
    if (n == 0) {
      if (pipe && bytes.empty()) {
        throw InputError(file, 0, 0, "is a pipe that nothing wrote to, not a " + what);
      }
      return bytes;
    }
    if (bytes.size() + static_cast<std::size_t>(n) > limit) {
      throw InputError(file, 0, 0,
                       what + " is more than " + std::to_string(limit) + " bytes; the limit is " +
                           std::to_string(limit));
    }
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
}

}  // namespace engine

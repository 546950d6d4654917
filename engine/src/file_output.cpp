// Atomic file replacement with POSIX calls (mkstemp, write, fsync, rename), in-place writes
// for streams and devices, and removal of temporaries on interrupt.
#include "engine/file_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace engine {

namespace {

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& what, int error) {
  throw OutputError(path.string() + ": cannot write: " + what + ": " + std::strerror(error));
}

void WriteAll(int fd, std::string_view data, const std::filesystem::path& path) {
  for (std::size_t written = 0; written < data.size();) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      Fail(path, "write", errno);
    }
    written += static_cast<std::size_t>(n);
  }
}

// The descriptor a path names without opening anything: `-`, /dev/stdout, /dev/stderr,
// /dev/fd/N or /proc/self/fd/N; -1 otherwise.
int NamedDescriptor(const std::string& path) {
  if (path == "-" || path == "/dev/stdout") return STDOUT_FILENO;
  if (path == "/dev/stderr") return STDERR_FILENO;
  for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (!path.starts_with(prefix)) continue;
    int fd = -1;
    const char* begin = path.data() + prefix.size();
    const char* end = path.data() + path.size();
    const auto [ptr, error] = std::from_chars(begin, end, fd);
    if (error == std::errc() && ptr == end && begin != end) return fd;
  }
  return -1;
}

// Temporaries to remove on interrupt: fixed slots, so the signal handler only reads memory
// that is never freed and calls nothing but unlink.
struct TemporarySlot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a path
  char path[4096] = {};
};
constexpr int kTemporarySlots = 64;
// Zeroed by the loader (constant initialisation), not by code that touches its 64 pages at
// start-up, which every process would pay in page faults.
constinit TemporarySlot g_temporaries[kTemporarySlots];

extern "C" void RemoveTemporariesAndDie(int signal) {
  for (auto& slot : g_temporaries) {
    if (slot.state.load() == 2) ::unlink(slot.path);
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// The first interrupt under an InterruptRequest: a flag and a message, nothing else.
volatile std::sig_atomic_t g_interruptRequested = 0;
char g_interruptMessage[512];
std::size_t g_interruptMessageLength = 0;

extern "C" void RequestInterrupt(int signal) {
  if (g_interruptRequested) RemoveTemporariesAndDie(signal);
  g_interruptRequested = 1;
  [[maybe_unused]] const auto written =
      ::write(STDERR_FILENO, g_interruptMessage, g_interruptMessageLength);
}

void SetInterruptHandler(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM}) ::sigaction(signal, &action, nullptr);
}

}  // namespace

InterruptRequest::InterruptRequest(const std::string& message) {
  g_interruptMessageLength = std::min(message.size(), sizeof g_interruptMessage);
  std::memcpy(g_interruptMessage, message.data(), g_interruptMessageLength);
  g_interruptRequested = 0;
  SetInterruptHandler(RequestInterrupt);
}

InterruptRequest::~InterruptRequest() { SetInterruptHandler(RemoveTemporariesAndDie); }

bool InterruptRequest::Requested() { return g_interruptRequested != 0; }

int RegisterTemporary(const std::string& path) {
  if (path.size() >= sizeof(TemporarySlot::path)) return -1;
  for (int i = 0; i < kTemporarySlots; ++i) {
    int expected = 0;
    if (g_temporaries[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(g_temporaries[i].path, path.c_str(), path.size() + 1);
      g_temporaries[i].state.store(2);
      return i;
    }
  }
  return -1;
}

void UnregisterTemporary(int slot) {
  if (slot >= 0 && slot < kTemporarySlots) g_temporaries[slot].state.store(0);
}

void InstallInterruptCleanup() {
  struct sigaction action {};
  action.sa_handler = RemoveTemporariesAndDie;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(signal, &action, nullptr);
}

void CreateFolder(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error || !std::filesystem::is_directory(path)) {
    throw OutputError(path.string() + ": cannot create output folder" +
                      (error ? ": " + error.message() : ""));
  }
}

OutputTarget ResolveOutputTarget(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  OutputTarget target;
  target.path = path;
  if (const int fd = NamedDescriptor(path.string()); fd >= 0) {
    if (::fcntl(fd, F_GETFD) == -1) Fail(path, "no such open file descriptor", EBADF);
    target.kind = OutputTarget::Kind::InPlace;
    target.descriptor = fd;
    return target;
  }
  std::error_code error;
  const fs::file_status link = fs::symlink_status(path, error);
  if (fs::is_symlink(link)) {
    const fs::file_status followed = fs::status(path, error);
    if (fs::exists(followed)) {
      target.path = fs::canonical(path, error);
      if (error) Fail(path, "cannot follow the symbolic link", error.value());
    } else {
      // A dangling link: create the file it points to, and keep the link.
      const fs::path pointee = fs::read_symlink(path, error);
      if (error) Fail(path, "cannot follow the symbolic link", error.value());
      target.path = pointee.is_absolute() ? pointee : path.parent_path() / pointee;
      return ResolveOutputTarget(target.path);
    }
  }
  const fs::file_status status = fs::status(target.path, error);
  if (fs::is_directory(status)) throw OutputError(path.string() + ": cannot write: is a folder");
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    target.kind = OutputTarget::Kind::InPlace;  // a FIFO, a device, a socket
  }
  return target;
}

TemporaryFile::TemporaryFile(std::filesystem::path path) : m_target(std::move(path)) {
  const std::filesystem::path folder = m_target.has_parent_path() ? m_target.parent_path() : ".";
  std::string hidden = ".";  // built by appending: GCC 12 warns falsely on "." + string
  hidden += m_target.filename().string();
  hidden += ".tmp-XXXXXX";
  const std::string pattern = (folder / hidden).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  m_fd = ::mkstemp(name.data());
  if (m_fd < 0) Fail("cannot create a temporary file in " + folder.string(), errno);
  m_temporary = name.data();
  m_slot = RegisterTemporary(m_temporary);
  // mkstemp makes the file 0600; give it the permissions a normal new file gets.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(m_fd, 0666 & ~mask) != 0) Fail("fchmod", errno);
}

TemporaryFile::~TemporaryFile() {
  if (m_fd >= 0) ::close(m_fd);
  if (!m_committed && !m_temporary.empty()) ::unlink(m_temporary.c_str());
  UnregisterTemporary(m_slot);
}

void TemporaryFile::Fail(const std::string& what, int error) {
  engine::Fail(m_target, what, error);
}

void TemporaryFile::Write(std::string_view data) { WriteAll(m_fd, data, m_target); }

void TemporaryFile::Close(bool sync) {
  if (sync && ::fsync(m_fd) != 0) Fail("fsync", errno);
  const int fd = m_fd;
  m_fd = -1;
  if (::close(fd) != 0) Fail("close", errno);
}

void TemporaryFile::Commit() {
  if (::rename(m_temporary.c_str(), m_target.c_str()) != 0) Fail("rename", errno);
  m_committed = true;
}

struct OutputFile::Impl {
  OutputTarget target;
  std::optional<TemporaryFile> temporary;  // Replace targets
  int fd = -1;                             // InPlace targets
  bool ownsFd = false;
  bool closed = false;

  ~Impl() {
    if (ownsFd && fd >= 0) ::close(fd);
  }
};

OutputFile::OutputFile(const std::filesystem::path& path) : m_impl(std::make_unique<Impl>()) {
  m_impl->target = ResolveOutputTarget(path);
  const OutputTarget& target = m_impl->target;
  if (target.kind == OutputTarget::Kind::Replace) {
    m_impl->temporary.emplace(target.path);
  } else if (target.descriptor >= 0) {
    m_impl->fd = target.descriptor;
  } else {
    m_impl->fd = ::open(target.path.c_str(), O_WRONLY | O_CLOEXEC);
    if (m_impl->fd < 0) Fail(target.path, "open", errno);
    m_impl->ownsFd = true;
  }
}

OutputFile::~OutputFile() = default;

bool OutputFile::InPlace() const { return !m_impl->temporary; }

void OutputFile::Write(std::string_view data) {
  if (m_impl->temporary) {
    m_impl->temporary->Write(data);
  } else {
    WriteAll(m_impl->fd, data, m_impl->target.path);
  }
}

void OutputFile::Close(bool sync) {
  if (m_impl->closed) return;
  m_impl->closed = true;
  if (m_impl->temporary) {
    m_impl->temporary->Close(sync);
  } else if (m_impl->ownsFd) {
    const int fd = m_impl->fd;
    m_impl->fd = -1;
    m_impl->ownsFd = false;
    if (::close(fd) != 0) Fail(m_impl->target.path, "close", errno);
  }
}

void OutputFile::Commit() {
  Close();
  if (m_impl->temporary) m_impl->temporary->Commit();
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  OutputFile file(path);
  file.Write(content);
  file.Commit();
}

OutputBatch::~OutputBatch() = default;

void OutputBatch::Add(const std::filesystem::path& path, std::string_view content) {
  Staged staged{std::make_unique<OutputFile>(path), {}, {}};
  if (staged.file->InPlace()) {
    staged.content = content;
  } else {
    staged.file->Write(content);
    staged.file->Close(false);
    staged.folder = ResolveOutputTarget(path).path.parent_path();
    if (staged.folder.empty()) staged.folder = ".";
  }
  m_staged.push_back(std::move(staged));
}

namespace {

// Runs f on a descriptor of folder (read-only), failing as the batch's files would.
template <class F>
void OnFolder(const std::filesystem::path& folder, const char* what, const F& f) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) Fail(folder, "open", errno);
  const int result = f(fd);
  const int error = errno;
  ::close(fd);
  if (result != 0) Fail(folder, what, error);
}

}  // namespace

void OutputBatch::Commit() {
  std::set<std::filesystem::path> folders;
  for (const Staged& staged : m_staged) {
    if (!staged.file->InPlace()) folders.insert(staged.folder);
  }
  // Every temporary on disk before any is renamed over an earlier file.
  for (const auto& folder : folders)
    OnFolder(folder, "syncfs", [](int fd) { return ::syncfs(fd); });
  for (Staged& staged : m_staged) {
    if (!staged.file->InPlace()) staged.file->Commit();
  }
  for (const auto& folder : folders) OnFolder(folder, "fsync", [](int fd) { return ::fsync(fd); });
  for (Staged& staged : m_staged) {
    if (staged.file->InPlace()) {
      staged.file->Write(staged.content);
      staged.file->Commit();
    }
  }
  m_staged.clear();
}

}  // namespace engine

// Writing output files so they are never half-written: to a temporary name in the same
// folder, then renamed into place. A failure leaves any previous file untouched, and an
// interrupt (Ctrl-C) removes the temporaries it would otherwise leave behind.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace engine {

/// A file could not be written; what() names the file and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates the folder path and its parents if they are not there. Throws OutputError
/// (`path: cannot create output folder: reason`), also when path is something else.
void CreateFolder(const std::filesystem::path& path);

/// Replaces path with content atomically (same-folder temporary + rename). Throws OutputError.
/// A symbolic link is followed and its target replaced. `-`, /dev/stdout, /dev/stderr,
/// /dev/fd/N and targets that exist but are not regular files (a FIFO, a character device)
/// are written in place: renaming over them would replace them with a regular file.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

/// An output file written piece by piece (see WriteFileAtomically for where it goes): a regular
/// file is written to a temporary and appears whole at Commit, or not at all; a stream or a
/// device is written as it comes.
class OutputFile {
 public:
  /// Throws OutputError.
  explicit OutputFile(const std::filesystem::path& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends data. Throws OutputError.
  void Write(std::string_view data);
  /// Completes the file: syncs and renames a temporary into place, closes an opened stream.
  /// Throws OutputError.
  void Commit();
  /// Completes a temporary's writing (sync, close) without renaming it yet; Commit follows.
  /// sync false leaves the sync to the caller (an OutputBatch syncs its files at once).
  void Close(bool sync = true);
  /// True for a stream or device, written as it comes.
  bool InPlace() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Several output files committed together: each is written to its temporary by Add, and
/// Commit renames them all into place only once every one of them was written and is on disk,
/// so a failure leaves all the earlier files as they were. The temporaries are synced by one
/// syncfs per folder rather than an fsync each (thousands of scenes would take minutes), their
/// folders after the renames. Temporaries not committed are removed.
class OutputBatch {
 public:
  OutputBatch() = default;
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  /// Writes content to a temporary beside path. Throws OutputError.
  void Add(const std::filesystem::path& path, std::string_view content);
  /// Renames every temporary into place. Throws OutputError.
  void Commit();

 private:
  struct Staged {
    std::unique_ptr<OutputFile> file;
    std::string content;           // for a stream or device, written at Commit
    std::filesystem::path folder;  // of a temporary, synced at Commit
  };
  std::vector<Staged> m_staged;
};

/// A temporary file beside a final path, created exclusively and removed unless Commit moved
/// it into place. Registered for removal on SIGINT / SIGTERM / SIGHUP (see
/// InstallInterruptCleanup), so an interrupted command leaves no temporary behind.
class TemporaryFile {
 public:
  /// Creates `.NAME.tmp-XXXXXX` in path's folder (path is already resolved: see
  /// ResolveOutputTarget). Throws OutputError naming path.
  explicit TemporaryFile(std::filesystem::path path);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  int Descriptor() const { return m_fd; }
  const std::filesystem::path& Target() const { return m_target; }
  /// Writes all of data. Throws OutputError naming the target.
  void Write(std::string_view data);
  /// fsync (unless sync is false: the caller syncs) and close; the file is then complete.
  /// Throws OutputError.
  void Close(bool sync = true);
  /// Renames the closed temporary to its target. Throws OutputError.
  void Commit();

 private:
  [[noreturn]] void Fail(const std::string& what, int error);

  std::filesystem::path m_target;
  std::string m_temporary;
  int m_fd = -1;
  int m_slot = -1;
  bool m_committed = false;
};

/// Where an output path really goes.
struct OutputTarget {
  enum class Kind {
    Replace,  ///< a regular file (or none yet): write a temporary and rename it to `path`
    InPlace,  ///< a stream, FIFO or device: write to `path` (or `descriptor`) directly
  };
  Kind kind = Kind::Replace;
  std::filesystem::path path;  ///< symbolic links followed
  int descriptor = -1;         ///< for `-`, /dev/stdout, /dev/stderr, /dev/fd/N: that descriptor
};

/// Decides how path is written (see WriteFileAtomically). Throws OutputError for a folder.
OutputTarget ResolveOutputTarget(const std::filesystem::path& path);

/// Removes registered temporaries when the process gets SIGINT, SIGTERM or SIGHUP, then dies
/// of that signal as it would have. Call once at start-up.
void InstallInterruptCleanup();

/// While one is alive, the first SIGINT or SIGTERM only raises Requested() and prints message,
/// so that long work can stop between its pieces and keep what it finished; a second one does
/// what InstallInterruptCleanup's handler does (removes temporaries, dies of the signal).
class InterruptRequest {
 public:
  explicit InterruptRequest(const std::string& message);
  ~InterruptRequest();
  InterruptRequest(const InterruptRequest&) = delete;
  InterruptRequest& operator=(const InterruptRequest&) = delete;

  /// True once a signal came while this was alive.
  static bool Requested();
};

/// Registers a path for removal on interrupt; returns a slot for UnregisterTemporary, or -1
/// if every slot is taken (the file is then simply not cleaned up on interrupt).
int RegisterTemporary(const std::string& path);
/// Forgets a slot returned by RegisterTemporary (-1 is ignored).
void UnregisterTemporary(int slot);

}  // namespace engine

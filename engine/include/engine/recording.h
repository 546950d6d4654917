// Recordings: a versioned binary file of named metadata and fixed-width rows, one row per
// tick, in checksummed blocks. The engine defines the container; what the fields mean is
// the caller's.
//
// Layout (little-endian): magic "\x89DBUGREC", u32 format version, then blocks
// [u32 kind][u32 length][payload][u32 CRC-32 of kind, length and payload]:
//   kind 1 header:  u32 n, n x (string key, string value); u32 m, m x (string name, u8 type)
//   kind 2 rows:    u32 r, r x m x 8 bytes (f64 or i64, per field)
//   kind 3 summary: u32 n, n x (string key, string value); last block of a finished file
// A string is u32 length + bytes. Writing streams block by block, so a run that is killed
// leaves a file that reads back up to its last complete block.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/input_error.h"

namespace engine {

/// The recording format this build writes and the newest it reads.
inline constexpr std::uint32_t kRecordingVersion = 1;

/// How a field's 8 bytes are read.
enum class FieldType : std::uint8_t { F64 = 1, I64 = 2 };

/// One column of the per-tick rows.
struct Field {
  std::string name;
  FieldType type = FieldType::F64;
  friend bool operator==(const Field&, const Field&) = default;
};

/// One recorded value: 8 bytes whose meaning its field's type gives. Compared bit for bit.
struct Value {
  std::uint64_t bits = 0;

  static Value F64(double value) {
    Value v;
    std::memcpy(&v.bits, &value, sizeof value);
    return v;
  }
  static Value I64(std::int64_t value) { return {static_cast<std::uint64_t>(value)}; }
  double AsF64() const {
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  std::int64_t AsI64() const { return static_cast<std::int64_t>(bits); }
  friend bool operator==(Value, Value) = default;
};

/// Ordered key-value metadata.
using Metadata = std::vector<std::pair<std::string, std::string>>;

/// The value of key in metadata, or nullopt.
std::optional<std::string> Lookup(const Metadata& metadata, const std::string& key);

/// What a recording says about itself before its rows.
struct RecordingHeader {
  Metadata metadata;
  std::vector<Field> fields;
};

/// A recording read back.
struct Recording {
  std::uint32_t version = kRecordingVersion;
  RecordingHeader header;
  std::vector<Value> values;        ///< rows one after another, header.fields.size() values each
  std::optional<Metadata> summary;  ///< present only in a finished recording

  std::size_t RowCount() const {
    return header.fields.empty() ? 0 : values.size() / header.fields.size();
  }
  std::span<const Value> Row(std::size_t row) const {
    const std::size_t width = header.fields.size();
    return {values.data() + row * width, width};
  }
};

/// The index of the field named name. Throws InputError naming file if the recording has none.
std::size_t FieldIndex(const Recording& recording, const std::string& name,
                       const std::string& file);

/// What reading gave: everything up to the first problem, and the problem if there was one.
struct RecordingRead {
  Recording recording;
  std::optional<InputError> problem;
  /// True if the only problem is a missing end: the file stops at a block boundary or in
  /// the middle of a block, as a killed run leaves it. Everything before is intact.
  bool truncated = false;
};

/// Reads a recording; never throws for what is in the file (a missing file is a problem too).
RecordingRead ReadRecording(const std::filesystem::path& path);

/// Parses the bytes of a recording; file names it in problems.
RecordingRead ParseRecording(std::span<const std::uint8_t> bytes, const std::string& file);

/// Writes a recording as it is made: to `path.partial` first, block by block, renamed to path
/// by Finish. Throws OutputError when it cannot write; an unfinished writer removes its
/// partial file, leaving any earlier file at path untouched.
class RecordingWriter {
 public:
  /// rowsPerBlock bounds what a killed run can lose.
  RecordingWriter(std::filesystem::path path, const RecordingHeader& header,
                  std::size_t rowsPerBlock = 64);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Appends one row with one value per field.
  void Append(std::span<const Value> row);

  /// Writes the pending rows and the summary, syncs and renames the file into place.
  void Finish(const Metadata& summary);

  /// Where the file is written until Finish.
  const std::filesystem::path& PartialPath() const { return m_partial; }

 private:
  void WriteBlock(std::uint32_t kind, const std::vector<std::uint8_t>& payload);
  void FlushRows();

  std::filesystem::path m_path;
  std::filesystem::path m_partial;
  int m_fd = -1;
  std::size_t m_width;
  std::size_t m_rowsPerBlock;
  std::vector<Value> m_pending;
  bool m_finished = false;
};

/// Writes a whole recording at once (for tools and tests), atomically.
void WriteRecording(const std::filesystem::path& path, const Recording& recording);

}  // namespace engine

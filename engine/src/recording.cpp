// Recordings: streaming writer and a reader that never trusts the file.
#include "engine/recording.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <fstream>

#include "engine/assert.h"
#include "engine/file_input.h"
#include "engine/file_output.h"

namespace engine {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'D', 'B', 'U', 'G', 'R', 'E', 'C'};
constexpr std::uint32_t kHeaderBlock = 1;
constexpr std::uint32_t kRowsBlock = 2;
constexpr std::uint32_t kSummaryBlock = 3;
// Limits that keep a corrupt or hostile file from costing more than a real one could.
constexpr std::uint64_t kMaxFileBytes = 1ull << 30;
constexpr std::uint32_t kMaxFields = 1u << 16;
// A run's header and summary hold a few dozen entries; this bounds what an entry list of
// empty strings (8 bytes each in the file, far more in memory) can cost.
constexpr std::uint32_t kMaxMetadataEntries = 4096;

void PutU32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}
void PutU64(std::vector<std::uint8_t>& out, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}
void PutString(std::vector<std::uint8_t>& out, const std::string& text) {
  PutU32(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
}
void PutMetadata(std::vector<std::uint8_t>& out, const Metadata& metadata) {
  PutU32(out, static_cast<std::uint32_t>(metadata.size()));
  for (const auto& [key, value] : metadata) {
    PutString(out, key);
    PutString(out, value);
  }
}

std::vector<std::uint8_t> HeaderPayload(const RecordingHeader& header) {
  std::vector<std::uint8_t> payload;
  PutMetadata(payload, header.metadata);
  PutU32(payload, static_cast<std::uint32_t>(header.fields.size()));
  for (const Field& field : header.fields) {
    PutString(payload, field.name);
    payload.push_back(static_cast<std::uint8_t>(field.type));
  }
  return payload;
}

std::vector<std::uint8_t> RowsPayload(std::span<const Value> values, std::size_t width) {
  std::vector<std::uint8_t> payload;
  PutU32(payload, static_cast<std::uint32_t>(width == 0 ? 0 : values.size() / width));
  for (const Value value : values) PutU64(payload, value.bits);
  return payload;
}

std::vector<std::uint8_t> Block(std::uint32_t kind, const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> block;
  PutU32(block, kind);
  PutU32(block, static_cast<std::uint32_t>(payload.size()));
  block.insert(block.end(), payload.begin(), payload.end());
  PutU32(block,
         static_cast<std::uint32_t>(crc32(0L, block.data(), static_cast<uInt>(block.size()))));
  return block;
}

std::vector<std::uint8_t> Preamble(std::uint32_t version) {
  std::vector<std::uint8_t> bytes(std::begin(kMagic), std::end(kMagic));
  PutU32(bytes, version);
  return bytes;
}

// An unsigned integer stored little-endian at bytes[at]; the caller checked the bounds.
template <typename T>
T LittleEndian(std::span<const std::uint8_t> bytes, std::size_t at) {
  T value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) value |= static_cast<T>(bytes[at + i]) << (8 * i);
  return value;
}

// A bounds-checked reader over one block's payload.
class PayloadReader {
 public:
  explicit PayloadReader(std::span<const std::uint8_t> bytes) : m_bytes(bytes) {}
  bool U8(std::uint8_t& value) {
    if (m_at + 1 > m_bytes.size()) return false;
    value = m_bytes[m_at++];
    return true;
  }
  bool U32(std::uint32_t& value) { return Unsigned(value); }
  bool U64(std::uint64_t& value) { return Unsigned(value); }
  bool String(std::string& text) {
    std::uint32_t length;
    if (!U32(length) || length > m_bytes.size() - m_at) return false;
    text.assign(reinterpret_cast<const char*>(m_bytes.data() + m_at), length);
    m_at += length;
    return true;
  }
  bool Metadata(engine::Metadata& metadata) {
    std::uint32_t count;
    if (!U32(count) || count > (m_bytes.size() - m_at) / 8 || count > kMaxMetadataEntries) {
      return false;
    }
    metadata.resize(count);
    for (auto& [key, value] : metadata) {
      if (!String(key) || !String(value)) return false;
    }
    return true;
  }
  std::size_t Remaining() const { return m_bytes.size() - m_at; }

 private:
  template <typename T>
  bool Unsigned(T& value) {
    if (m_at + sizeof(T) > m_bytes.size()) return false;
    value = LittleEndian<T>(m_bytes, m_at);
    m_at += sizeof(T);
    return true;
  }

  std::span<const std::uint8_t> m_bytes;
  std::size_t m_at = 0;
};

// Where a recording of path goes: symbolic links followed. A recording is moved into place
// when it is complete, which a stream or a device cannot be.
std::filesystem::path RecordingTarget(const std::filesystem::path& path) {
  const OutputTarget target = ResolveOutputTarget(path);
  if (target.kind != OutputTarget::Kind::Replace) {
    throw OutputError(path.string() + ": cannot record to a stream or device; give a file name");
  }
  return target.path;
}

}  // namespace

std::optional<std::string> Lookup(const Metadata& metadata, const std::string& key) {
  for (const auto& [k, v] : metadata) {
    if (k == key) return v;
  }
  return std::nullopt;
}

RecordingRead ReadRecording(const std::filesystem::path& path) {
  std::string bytes;
  try {
    // A stream that does not start like a recording is refused without reading it to the limit.
    bytes = ReadFileBounded(path, kMaxFileBytes, "recording", [&](std::string_view first) {
      const std::size_t n = std::min(first.size(), sizeof kMagic);
      if (!std::equal(kMagic, kMagic + n, reinterpret_cast<const std::uint8_t*>(first.data()))) {
        throw InputError(path.string(), 0, 0, "not a dbugsim recording (wrong magic number)");
      }
    });
  } catch (const InputError& error) {
    RecordingRead read;
    read.problem = error;
    return read;
  }
  return ParseRecording(
      std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), path.string());
}

RecordingRead ParseRecording(std::span<const std::uint8_t> bytes, const std::string& file) {
  RecordingRead read;
  auto fail = [&](std::size_t at, const std::string& problem) {
    read.problem = InputError(file, 0, 0, "byte " + std::to_string(at) + ": " + problem);
    return read;
  };
  if (bytes.size() > kMaxFileBytes) {
    read.problem = InputError(file, 0, 0, "recording is larger than this dbugsim reads");
    return read;
  }
  if (bytes.size() < 12 || !std::equal(std::begin(kMagic), std::end(kMagic), bytes.begin())) {
    read.problem = InputError(file, 0, 0, "not a dbugsim recording (wrong magic number)");
    return read;
  }
  Recording& recording = read.recording;
  recording.version = LittleEndian<std::uint32_t>(bytes, 8);
  if (recording.version > kRecordingVersion) {
    read.problem = InputError(file, 0, 0,
                              "recording format version " + std::to_string(recording.version) +
                                  " is newer than this dbugsim reads (" +
                                  std::to_string(kRecordingVersion) + "); use a newer dbugsim");
    return read;
  }
  if (recording.version == 0) return fail(8, "unknown recording format version 0");

  std::size_t at = 12;
  bool haveHeader = false;
  for (std::size_t blockIndex = 1;; ++blockIndex) {
    const std::string block = "block " + std::to_string(blockIndex);
    if (at == bytes.size()) {
      if (!haveHeader) {
        read.truncated = true;
        return fail(at, "the recording ends before its header (a run that was stopped?)");
      }
      read.truncated = true;
      return fail(at, "the recording ends after " + std::to_string(recording.RowCount()) +
                          " ticks without its summary (a run that was stopped?)");
    }
    if (recording.summary) return fail(at, "unexpected data after the summary block");
    if (bytes.size() - at < 12) {
      read.truncated = true;
      return fail(at, "the recording is cut off inside " + block + " after " +
                          std::to_string(recording.RowCount()) + " readable ticks");
    }
    const std::uint32_t kind = LittleEndian<std::uint32_t>(bytes, at);
    const std::uint32_t length = LittleEndian<std::uint32_t>(bytes, at + 4);
    if (length > bytes.size() - at - 12) {
      read.truncated = true;
      return fail(at, "the recording is cut off inside " + block + " after " +
                          std::to_string(recording.RowCount()) + " readable ticks");
    }
    const std::uint32_t stored = LittleEndian<std::uint32_t>(bytes, at + 8 + length);
    const auto computed =
        static_cast<std::uint32_t>(crc32(0L, bytes.data() + at, static_cast<uInt>(8 + length)));
    if (stored != computed) return fail(at, block + " is corrupt (checksum mismatch)");
    PayloadReader payload(bytes.subspan(at + 8, length));
    const std::size_t width = recording.header.fields.size();

    if (kind == kHeaderBlock) {
      if (haveHeader) return fail(at, block + ": a second header block");
      std::uint32_t fieldCount;
      if (!payload.Metadata(recording.header.metadata) || !payload.U32(fieldCount) ||
          fieldCount > kMaxFields) {
        return fail(at, block + ": malformed header");
      }
      recording.header.fields.resize(fieldCount);
      for (Field& field : recording.header.fields) {
        std::uint8_t type;
        if (!payload.String(field.name) || !payload.U8(type) ||
            (type != static_cast<std::uint8_t>(FieldType::F64) &&
             type != static_cast<std::uint8_t>(FieldType::I64))) {
          return fail(at, block + ": malformed field list");
        }
        field.type = static_cast<FieldType>(type);
      }
      if (payload.Remaining() != 0) return fail(at, block + ": malformed header");
      haveHeader = true;
    } else if (!haveHeader) {
      return fail(at, block + ": expected the header block first");
    } else if (kind == kRowsBlock) {
      std::uint32_t rows;
      if (!payload.U32(rows) || width == 0 ||
          payload.Remaining() != static_cast<std::uint64_t>(rows) * width * 8) {
        return fail(at, block + ": malformed rows");
      }
      for (std::size_t i = 0; i < static_cast<std::size_t>(rows) * width; ++i) {
        std::uint64_t bits = 0;
        payload.U64(bits);  // cannot fail: the length was checked above
        recording.values.push_back(Value{bits});
      }
    } else if (kind == kSummaryBlock) {
      Metadata summary;
      if (!payload.Metadata(summary) || payload.Remaining() != 0) {
        return fail(at, block + ": malformed summary");
      }
      recording.summary = std::move(summary);
    } else {
      return fail(at, block + " has unknown kind " + std::to_string(kind));
    }
    at += 12 + length;
    if (at == bytes.size() && recording.summary) return read;
  }
}

RecordingWriter::RecordingWriter(std::filesystem::path path, const RecordingHeader& header,
                                 std::size_t rowsPerBlock)
    : m_path(RecordingTarget(path)),
      m_partial(m_path.string() + ".partial"),
      m_width(header.fields.size()),
      m_rowsPerBlock(std::max<std::size_t>(rowsPerBlock, 1)) {
  // O_EXCL: never clobber a file we did not make, not even a leftover of a stopped run.
  m_fd = ::open(m_partial.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (m_fd < 0) {
    const int error = errno;
    throw OutputError(m_partial.string() + ": cannot create: " + std::strerror(error) +
                      (error == EEXIST ? " (left by a stopped run? remove it)" : ""));
  }
  const auto preamble = Preamble(kRecordingVersion);
  try {
    WriteBlock(0, preamble);
    WriteBlock(kHeaderBlock, HeaderPayload(header));
  } catch (...) {
    ::close(m_fd);
    ::unlink(m_partial.c_str());
    throw;
  }
}

RecordingWriter::~RecordingWriter() {
  if (m_fd >= 0) ::close(m_fd);
  if (!m_finished) ::unlink(m_partial.c_str());
}

void RecordingWriter::WriteBlock(std::uint32_t kind, const std::vector<std::uint8_t>& payload) {
  // Kind 0 is the preamble, written as it is.
  const std::vector<std::uint8_t> bytes = kind == 0 ? payload : Block(kind, payload);
  for (std::size_t written = 0; written < bytes.size();) {
    const ssize_t n = ::write(m_fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw OutputError(m_partial.string() + ": cannot write: " + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
}

void RecordingWriter::FlushRows() {
  if (m_pending.empty()) return;
  WriteBlock(kRowsBlock, RowsPayload(m_pending, m_width));
  m_pending.clear();
}

void RecordingWriter::Append(std::span<const Value> row) {
  ENGINE_ASSERT(row.size() == m_width && !m_finished);
  m_pending.insert(m_pending.end(), row.begin(), row.end());
  if (m_pending.size() >= m_rowsPerBlock * m_width) FlushRows();
}

void RecordingWriter::Finish(const Metadata& summary) {
  ENGINE_ASSERT(!m_finished);
  FlushRows();
  std::vector<std::uint8_t> payload;
  PutMetadata(payload, summary);
  WriteBlock(kSummaryBlock, payload);
  if (::fsync(m_fd) != 0 || ::close(m_fd) != 0) {
    m_fd = -1;
    throw OutputError(m_partial.string() + ": cannot write: " + std::strerror(errno));
  }
  m_fd = -1;
  if (::rename(m_partial.c_str(), m_path.c_str()) != 0) {
    throw OutputError(m_path.string() + ": cannot write: rename: " + std::strerror(errno));
  }
  m_finished = true;
}

void WriteRecording(const std::filesystem::path& path, const Recording& recording) {
  std::vector<std::uint8_t> bytes = Preamble(recording.version);
  auto append = [&](std::uint32_t kind, const std::vector<std::uint8_t>& payload) {
    const auto block = Block(kind, payload);
    bytes.insert(bytes.end(), block.begin(), block.end());
  };
  append(kHeaderBlock, HeaderPayload(recording.header));
  if (!recording.values.empty()) {
    append(kRowsBlock, RowsPayload(recording.values, recording.header.fields.size()));
  }
  if (recording.summary) {
    std::vector<std::uint8_t> payload;
    PutMetadata(payload, *recording.summary);
    append(kSummaryBlock, payload);
  }
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::size_t FieldIndex(const Recording& recording, const std::string& name,
                       const std::string& file) {
  const auto& fields = recording.header.fields;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].name == name) return i;
  }
  throw InputError(file, 0, 0, "recording has no field '" + name + "'");
}

}  // namespace engine

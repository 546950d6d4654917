// MCAP records as the specification lays them out (https://mcap.dev/spec): little-endian
// integers, strings and byte runs with length prefixes, every record an opcode and a uint64
// content length.
#include "engine/mcap.h"

#include <zlib.h>

#include <algorithm>

#include "engine/file_output.h"

namespace engine {

namespace {

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// A record's content (or a part of one) being put together.
class Bytes {
 public:
  Bytes& U8(std::uint8_t v) { return Little(v, 1); }
  Bytes& U16(std::uint16_t v) { return Little(v, 2); }
  Bytes& U32(std::uint32_t v) { return Little(v, 4); }
  Bytes& U64(std::uint64_t v) { return Little(v, 8); }
  Bytes& Raw(std::string_view data) {
    m_data.append(data);
    return *this;
  }
  // String, and uint32-prefixed Bytes, Array and Map: a uint32 byte length, then the bytes.
  Bytes& Prefixed32(std::string_view data) {
    return U32(static_cast<std::uint32_t>(data.size())).Raw(data);
  }
  Bytes& Prefixed64(std::string_view data) { return U64(data.size()).Raw(data); }
  const std::string& Data() const { return m_data; }

 private:
  Bytes& Little(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) m_data.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    return *this;
  }
  std::string m_data;
};

std::string Record(std::uint8_t opcode, const Bytes& content) {
  Bytes record;
  record.U8(opcode).U64(content.Data().size()).Raw(content.Data());
  return record.Data();
}

std::uint32_t Crc32(std::uint32_t crc, std::string_view data) {
  // zlib's crc32 takes at most UINT_MAX bytes at a time.
  while (!data.empty()) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(data.size(), 1u << 30));
    crc = static_cast<std::uint32_t>(
        ::crc32(crc, reinterpret_cast<const Bytef*>(data.data()), piece));
    data.remove_prefix(piece);
  }
  return crc;
}

struct ChunkIndex {
  std::uint64_t start = 0, end = 0, offset = 0, length = 0;
  std::map<std::uint16_t, std::uint64_t> indexOffsets;
  std::uint64_t indexLength = 0, size = 0;
};

}  // namespace

struct McapWriter::Impl {
  OutputFile file;
  std::size_t chunkBytes;
  std::uint64_t offset = 0;  // bytes written so far
  std::uint32_t dataCrc = 0;
  std::vector<std::string> schemas, channels;  // their records, for the summary
  // The open chunk: its records, and per channel the log time and offset of each message.
  std::string chunk;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
  std::uint64_t chunkStart = 0, chunkEnd = 0;
  bool chunkHasMessages = false;
  std::vector<ChunkIndex> chunks;
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t messages = 0, firstTime = 0, lastTime = 0;

  Impl(const std::filesystem::path& path, std::size_t bytes) : file(path), chunkBytes(bytes) {}

  void Emit(std::string_view data, bool inData = true) {
    file.Write(data);
    offset += data.size();
    if (inData) dataCrc = Crc32(dataCrc, data);
  }

  void CloseChunk() {
    if (chunk.empty()) return;
    ChunkIndex entry;
    entry.start = chunkHasMessages ? chunkStart : 0;
    entry.end = chunkHasMessages ? chunkEnd : 0;
    entry.offset = offset;
    entry.size = chunk.size();
    Bytes content;
    content.U64(entry.start).U64(entry.end).U64(chunk.size()).U32(Crc32(0, chunk)).Prefixed32("");
    content.Prefixed64(chunk);
    const std::string record = Record(kChunk, content);
    entry.length = record.size();
    Emit(record);
    const std::uint64_t indexStart = offset;
    for (const auto& [channel, entries] : index) {
      Bytes pairs;
      for (const auto& [time, at] : entries) pairs.U64(time).U64(at);
      Bytes message;
      message.U16(channel).Prefixed32(pairs.Data());
      entry.indexOffsets[channel] = offset;
      Emit(Record(kMessageIndex, message));
    }
    entry.indexLength = offset - indexStart;
    chunks.push_back(std::move(entry));
    chunk.clear();
    index.clear();
    chunkHasMessages = false;
  }
};

McapWriter::McapWriter(const std::filesystem::path& path, std::string profile, std::string library,
                       std::size_t chunkBytes)
    : m_impl(std::make_unique<Impl>(path, chunkBytes)) {
  m_impl->Emit(kMcapMagic);
  Bytes header;
  header.Prefixed32(profile).Prefixed32(library);
  m_impl->Emit(Record(kHeader, header));
}

McapWriter::~McapWriter() = default;

std::uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                                    std::string_view data) {
  const auto id = static_cast<std::uint16_t>(m_impl->schemas.size() + 1);
  Bytes content;
  content.U16(id).Prefixed32(name).Prefixed32(encoding).Prefixed32(data);
  m_impl->schemas.push_back(Record(kSchema, content));
  m_impl->chunk += m_impl->schemas.back();
  return id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema, const std::string& topic,
                                     const std::string& messageEncoding,
                                     const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(m_impl->channels.size());
  Bytes map;
  for (const auto& [key, value] : metadata) map.Prefixed32(key).Prefixed32(value);
  Bytes content;
  content.U16(id).U16(schema).Prefixed32(topic).Prefixed32(messageEncoding).Prefixed32(map.Data());
  m_impl->channels.push_back(Record(kChannel, content));
  m_impl->chunk += m_impl->channels.back();
  return id;
}

void McapWriter::Write(std::uint16_t channel, std::uint64_t logTime, std::string_view data) {
  Impl& w = *m_impl;
  if (!w.chunkHasMessages) w.chunkStart = logTime;
  w.chunkHasMessages = true;
  w.chunkEnd = std::max(w.chunkEnd, logTime);
  w.index[channel].emplace_back(logTime, w.chunk.size());
  Bytes content;
  content.U16(channel).U32(static_cast<std::uint32_t>(w.counts[channel])).U64(logTime).U64(logTime);
  content.Raw(data);
  w.chunk += Record(kMessage, content);
  if (w.messages == 0) w.firstTime = logTime;
  w.firstTime = std::min(w.firstTime, logTime);
  w.lastTime = std::max(w.lastTime, logTime);
  ++w.messages;
  ++w.counts[channel];
  if (w.chunk.size() >= w.chunkBytes) w.CloseChunk();
}

void McapWriter::Finish() {
  Impl& w = *m_impl;
  w.CloseChunk();
  Bytes dataEnd;
  dataEnd.U32(w.dataCrc);
  w.Emit(Record(kDataEnd, dataEnd), false);

  // The summary: records grouped by opcode, each group's place in a Summary Offset record.
  const std::uint64_t summaryStart = w.offset;
  std::uint32_t summaryCrc = 0;
  std::vector<std::pair<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>>> groups;
  const auto group = [&](std::uint8_t opcode, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = w.offset;
    for (const std::string& record : records) {
      summaryCrc = Crc32(summaryCrc, record);
      w.Emit(record, false);
    }
    groups.push_back({opcode, {start, w.offset - start}});
  };
  group(kSchema, w.schemas);
  group(kChannel, w.channels);
  Bytes counts;
  for (const auto& [channel, count] : w.counts) counts.U16(channel).U64(count);
  Bytes statistics;
  statistics.U64(w.messages)
      .U16(static_cast<std::uint16_t>(w.schemas.size()))
      .U32(static_cast<std::uint32_t>(w.channels.size()))
      .U32(0)
      .U32(0)
      .U32(static_cast<std::uint32_t>(w.chunks.size()))
      .U64(w.messages ? w.firstTime : 0)
      .U64(w.messages ? w.lastTime : 0)
      .Prefixed32(counts.Data());
  group(kStatistics, {Record(kStatistics, statistics)});
  std::vector<std::string> indexes;
  for (const ChunkIndex& c : w.chunks) {
    Bytes offsets;
    for (const auto& [channel, at] : c.indexOffsets) offsets.U16(channel).U64(at);
    Bytes content;
    content.U64(c.start).U64(c.end).U64(c.offset).U64(c.length).Prefixed32(offsets.Data());
    content.U64(c.indexLength).Prefixed32("").U64(c.size).U64(c.size);
    indexes.push_back(Record(kChunkIndex, content));
  }
  group(kChunkIndex, indexes);
  const std::uint64_t summaryOffsetStart = w.offset;
  for (const auto& [opcode, place] : groups) {
    Bytes content;
    content.U8(opcode).U64(place.first).U64(place.second);
    const std::string record = Record(kSummaryOffset, content);
    summaryCrc = Crc32(summaryCrc, record);
    w.Emit(record, false);
  }
  // The footer's CRC covers the summary through the footer's own summary_offset_start.
  Bytes footer;
  footer.U64(summaryStart).U64(summaryOffsetStart);
  Bytes head;
  head.U8(kFooter).U64(8 + 8 + 4).Raw(footer.Data());
  summaryCrc = Crc32(summaryCrc, head.Data());
  head.U32(summaryCrc);
  w.Emit(head.Data(), false);
  w.Emit(kMcapMagic, false);
  w.file.Commit();
}

}  // namespace engine

// Writing MCAP files (the container format that Foxglove and ROS 2 bag tools read), from the
// published specification (https://mcap.dev/spec): messages in uncompressed chunks, each
// followed by its message indexes, and a summary section with schemas, channels, statistics and
// chunk indexes so that a viewer can seek, with CRC32s of the chunks, the data and the summary.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace engine {

/// An MCAP file written as it is made; it appears whole at Finish (see OutputFile), or not at
/// all. Messages must come in order of log time. Throws OutputError when it cannot write.
class McapWriter {
 public:
  /// profile: the file's profile ("" for none); library: who wrote it. A chunk is closed once it
  /// holds chunkBytes.
  McapWriter(const std::filesystem::path& path, std::string profile, std::string library,
             std::size_t chunkBytes = std::size_t{1} << 20);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema (encoding "jsonschema", say); returns its id, from 1.
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                          std::string_view data);
  /// A channel of messages on topic, in messageEncoding ("json"), of a schema from AddSchema.
  std::uint16_t AddChannel(std::uint16_t schema, const std::string& topic,
                           const std::string& messageEncoding,
                           const std::map<std::string, std::string>& metadata = {});
  /// A message at logTime (ns), published then too.
  void Write(std::uint16_t channel, std::uint64_t logTime, std::string_view data);
  /// Closes the last chunk, writes the summary and the footer, and puts the file in place.
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// The 8 bytes every MCAP file begins and ends with: 0x89 "MCAP0\r\n".
inline constexpr std::string_view kMcapMagic{"\x89MCAP0\r\n", 8};

}  // namespace engine

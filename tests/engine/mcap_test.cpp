// The MCAP writer's layout, read back by hand from the specification: magic at both ends, the
// footer pointing at the summary, and the CRCs of the data section and the summary.
#include "engine/mcap.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

std::uint64_t Little(const std::string& bytes, std::size_t at, int size) {
  std::uint64_t value = 0;
  for (int i = size - 1; i >= 0; --i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

std::uint32_t Crc(const std::string& bytes, std::size_t from, std::size_t to) {
  return static_cast<std::uint32_t>(::crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + from),
                                            static_cast<uInt>(to - from)));
}

TEST(Mcap, TheLayoutIsTheSpecifications) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dbugsim_mcap_" + std::to_string(::getpid()) + ".mcap");
  {
    engine::McapWriter writer(path, "", "test", 64);  // small chunks: several of them
    const auto schema = writer.AddSchema("s", "jsonschema", "{}");
    const auto channel = writer.AddChannel(schema, "/t", "json", {{"k", "v"}});
    for (std::uint64_t t = 0; t < 5; ++t) writer.Write(channel, t * 1000, "{\"i\":1}");
    writer.Finish();
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream read;
  read << in.rdbuf();
  const std::string bytes = read.str();
  std::filesystem::remove(path);

  ASSERT_GT(bytes.size(), 16u + 29u);
  EXPECT_EQ(bytes.substr(0, 8), engine::kMcapMagic);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), engine::kMcapMagic);
  // The header: opcode 1, its length, then profile "" and library "test".
  EXPECT_EQ(bytes[8], 0x01);
  EXPECT_EQ(Little(bytes, 9, 8), 4u + 0u + 4u + 4u);
  EXPECT_EQ(bytes.substr(8 + 9 + 8, 4), "test");
  // The footer: opcode 2 and 20 bytes, 29 + 8 before the end.
  const std::size_t footer = bytes.size() - 8 - 29;
  ASSERT_EQ(bytes[footer], 0x02);
  EXPECT_EQ(Little(bytes, footer + 1, 8), 20u);
  const std::size_t summary = Little(bytes, footer + 9, 8);
  const std::size_t offsets = Little(bytes, footer + 17, 8);
  // The summary begins with the schemas (grouped by opcode); the summary CRC covers it up to the
  // footer's summary_offset_start.
  EXPECT_EQ(bytes[summary], 0x03);
  EXPECT_EQ(bytes[offsets], 0x0E);
  EXPECT_EQ(Little(bytes, footer + 25, 4), Crc(bytes, summary, footer + 25));
  // Just before the summary, Data End (opcode 0x0F, 4 bytes) with the CRC of all before it.
  const std::size_t dataEnd = summary - 13;
  ASSERT_EQ(bytes[dataEnd], 0x0F);
  EXPECT_EQ(Little(bytes, dataEnd + 1, 8), 4u);
  EXPECT_EQ(Little(bytes, dataEnd + 9, 4), Crc(bytes, 0, dataEnd));
  // Several chunks (opcode 6) were written, each followed by its message index (opcode 7).
  std::size_t at = 8, chunks = 0, indexes = 0;
  while (at < dataEnd) {
    chunks += bytes[at] == 0x06;
    indexes += bytes[at] == 0x07;
    at += 9 + Little(bytes, at + 1, 8);
  }
  EXPECT_EQ(at, dataEnd);
  EXPECT_GE(chunks, 2u);
  EXPECT_EQ(indexes, chunks);
}

}  // namespace

// Recordings: round trips, streaming that survives a killed run, and every way a file can be
// damaged giving a clear problem instead of a crash or a silent success.
#include "engine/recording.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/file_output.h"

namespace {

namespace fs = std::filesystem;

class RecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_folder = fs::temp_directory_path() /
               ("dbugsim_recording_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_folder);
    fs::create_directories(m_folder);
  }
  void TearDown() override { fs::remove_all(m_folder); }
  fs::path Path(const std::string& name) const { return m_folder / name; }

  static engine::RecordingHeader Header() {
    return {{{"planner", "bug0+"}, {"scenario_text", "name: x\n# a comment\n"}},
            {{"tick", engine::FieldType::I64}, {"x_m", engine::FieldType::F64}}};
  }
  static std::vector<engine::Value> Row(int i) {
    return {engine::Value::I64(i), engine::Value::F64(0.1 * i - 2.5)};
  }
  // A finished recording of `rows` rows in blocks of `perBlock`.
  fs::path Write(const std::string& name, int rows, std::size_t perBlock = 4) {
    const fs::path path = Path(name);
    engine::RecordingWriter writer(path, Header(), perBlock);
    for (int i = 0; i < rows; ++i) writer.Append(Row(i));
    writer.Finish({{"reached", "true"}});
    return path;
  }

  fs::path m_folder;
};

std::vector<char> Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void Save(const fs::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST_F(RecordingTest, WhatIsWrittenReadsBackExactly) {
  const fs::path path = Write("run.rec", 10);
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
  const engine::RecordingRead read = engine::ReadRecording(path);
  ASSERT_FALSE(read.problem) << read.problem->what();
  EXPECT_EQ(read.recording.version, engine::kRecordingVersion);
  EXPECT_EQ(read.recording.header.metadata, Header().metadata);
  EXPECT_EQ(read.recording.header.fields, Header().fields);
  ASSERT_EQ(read.recording.RowCount(), 10u);
  for (int i = 0; i < 10; ++i) {
    const auto row = read.recording.Row(i);
    EXPECT_EQ(std::vector<engine::Value>(row.begin(), row.end()), Row(i));
  }
  EXPECT_EQ(read.recording.summary, (engine::Metadata{{"reached", "true"}}));
}

TEST_F(RecordingTest, AKilledRunReadsBackUpToItsLastCompleteBlock) {
  const fs::path path = Path("killed.rec");
  engine::RecordingWriter writer(path, Header(), 4);
  for (int i = 0; i < 10; ++i) writer.Append(Row(i));  // two blocks of 4 on disk, 2 pending
  // What a kill leaves behind is the partial file as it is now.
  const fs::path left = Path("left.rec");
  fs::copy_file(writer.PartialPath(), left);
  const engine::RecordingRead read = engine::ReadRecording(left);
  EXPECT_TRUE(read.truncated);
  ASSERT_TRUE(read.problem);
  EXPECT_EQ(read.recording.RowCount(), 8u);
  EXPECT_NE(std::string(read.problem->what()).find("ends after 8 ticks without its summary"),
            std::string::npos)
      << read.problem->what();
  EXPECT_FALSE(fs::exists(path));  // not moved into place before it is complete
}

TEST_F(RecordingTest, AFileCutInsideABlockKeepsTheBlocksBefore) {
  const fs::path path = Write("cut.rec", 10);
  std::vector<char> bytes = Bytes(path);
  bytes.resize(bytes.size() - 60);  // past the 35-byte summary, into the last rows block
  Save(path, bytes);
  const engine::RecordingRead read = engine::ReadRecording(path);
  EXPECT_TRUE(read.truncated);
  EXPECT_EQ(read.recording.RowCount(), 8u);
  EXPECT_NE(std::string(read.problem->what()).find("cut off inside block 4 after 8 readable"),
            std::string::npos)
      << read.problem->what();
}

TEST_F(RecordingTest, AnUnfinishedWriterLeavesAnEarlierFileUntouched) {
  const fs::path path = Path("keep.rec");
  Save(path, {'o', 'l', 'd'});
  {
    engine::RecordingWriter writer(path, Header());
    writer.Append(Row(1));
  }  // destroyed without Finish, as when a run throws
  EXPECT_EQ(Bytes(path), (std::vector<char>{'o', 'l', 'd'}));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST_F(RecordingTest, AWriterNeverClobbersAnExistingPartialFile) {
  const fs::path path = Path("busy.rec");
  Save(path.string() + ".partial", {'x'});
  EXPECT_THROW(engine::RecordingWriter(path, Header()), engine::OutputError);
  EXPECT_EQ(Bytes(path.string() + ".partial"), std::vector<char>{'x'});
}

TEST_F(RecordingTest, EveryChangedByteIsFoundAndNothingCrashes) {
  const fs::path path = Write("flip.rec", 6, 2);
  const std::vector<char> original = Bytes(path);
  const fs::path damaged = Path("damaged.rec");
  for (std::size_t at = 0; at < original.size(); ++at) {
    std::vector<char> bytes = original;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x5a);
    Save(damaged, bytes);
    const engine::RecordingRead read = engine::ReadRecording(damaged);
    ASSERT_TRUE(read.problem) << "a change at byte " << at << " went unnoticed";
    EXPECT_EQ(std::string(read.problem->what()).rfind(damaged.string() + ": ", 0), 0u);
  }
}

TEST_F(RecordingTest, ProblemsAreNamedPlainly) {
  const fs::path path = Write("named.rec", 3);
  const std::vector<char> original = Bytes(path);
  const std::string file = Path("bad.rec").string();
  auto problemAfter = [&](auto damage) {
    std::vector<char> bytes = original;
    damage(bytes);
    Save(file, bytes);
    const auto read = engine::ReadRecording(file);
    return read.problem ? std::string(read.problem->what()) : std::string("no problem");
  };
  EXPECT_EQ(problemAfter([](auto& b) { b[0] = 'X'; }),
            file + ": not a dbugsim recording (wrong magic number)");
  EXPECT_EQ(problemAfter([](auto& b) { b[8] = 2; }),
            file +
                ": recording format version 2 is newer than this dbugsim reads (1); use a "
                "newer dbugsim");
  // The header block starts right after the 12-byte preamble.
  EXPECT_EQ(problemAfter([](auto& b) { b[30] ^= 1; }),
            file + ": byte 12: block 1 is corrupt (checksum mismatch)");
  EXPECT_EQ(problemAfter([](auto& b) { b.resize(5); }),
            file + ": not a dbugsim recording (wrong magic number)");
  EXPECT_EQ(engine::ReadRecording(Path("none.rec")).problem->what(),
            Path("none.rec").string() + ": does not exist");
}

TEST_F(RecordingTest, WriteRecordingWritesWhatReadRecordingReads) {
  engine::Recording recording;
  recording.header = Header();
  for (int i = 0; i < 5; ++i) {
    for (const auto value : Row(i)) recording.values.push_back(value);
  }
  recording.summary = engine::Metadata{{"k", "v"}};
  engine::WriteRecording(Path("whole.rec"), recording);
  const auto read = engine::ReadRecording(Path("whole.rec"));
  ASSERT_FALSE(read.problem);
  EXPECT_EQ(read.recording.values, recording.values);
  EXPECT_EQ(read.recording.summary, recording.summary);
}

// An entry list of empty strings costs 8 bytes each in the file and far more in memory: the
// reader refuses more entries than a run's header could ever hold.
TEST_F(RecordingTest, AHeaderOfMillionsOfEmptyEntriesIsRefused) {
  engine::Recording recording;
  recording.header = Header();
  recording.header.metadata.assign(100000, {"", ""});
  engine::WriteRecording(Path("entries.rec"), recording);
  const auto read = engine::ReadRecording(Path("entries.rec"));
  ASSERT_TRUE(read.problem);
  EXPECT_NE(std::string(read.problem->what()).find("block 1: malformed header"), std::string::npos)
      << read.problem->what();
}

// Ctrl-C in the middle of a recording keeps its .partial (documented: it reads back up to the
// last complete block) and leaves nothing else.
TEST_F(RecordingTest, AnInterruptedRecordingKeepsOnlyItsPartialFile) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    engine::InstallInterruptCleanup();
    engine::RecordingWriter writer(Path("run.rec"), Header(), 2);
    for (int i = 0; i < 5; ++i) writer.Append(Row(i));
    std::raise(SIGINT);
    ::_exit(3);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT);
  EXPECT_EQ(std::distance(fs::directory_iterator(m_folder), fs::directory_iterator()), 1);
  const auto read = engine::ReadRecording(Path("run.rec.partial"));
  EXPECT_TRUE(read.truncated);
  EXPECT_EQ(read.recording.RowCount(), 4u);
}

}  // namespace

namespace {

// Each folder under fixtures/recordings holds recording.rec; the invalid ones also hold
// expected.txt, the one line reading must give (with the file named "recording.rec").
TEST(RecordingFixtures, EachDamagedRecordingGivesItsMessage) {
  const fs::path root = fs::path(DBUGSIM_FIXTURES_DIR) / "recordings";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::vector<char> bytes = Bytes(entry.path() / "recording.rec");
    const auto read = engine::ParseRecording(
        std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
        "recording.rec");
    if (entry.path().filename() == "valid") {
      EXPECT_FALSE(read.problem) << read.problem->what();
      continue;
    }
    std::ifstream in(entry.path() / "expected.txt");
    std::string expected;
    std::getline(in, expected);
    ASSERT_TRUE(read.problem) << entry.path();
    EXPECT_EQ(read.problem->what(), expected) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 7);
}

}  // namespace

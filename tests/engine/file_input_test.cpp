// Reading user files costs at most the limit, whatever the file is; user text in messages
// stays on one line.
#include "engine/file_input.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "engine/input_error.h"
#include "engine/printable.h"

namespace {

namespace fs = std::filesystem;

std::string ProblemOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const engine::InputError& error) {
    return error.what();
  }
  return "no problem";
}

// A pipe a thread writes into until its reader goes: an endless stream, read by its path.
class EndlessPipe {
 public:
  EndlessPipe() {
    ::signal(SIGPIPE, SIG_IGN);  // the writer learns of the reader's end from EPIPE
    EXPECT_EQ(::pipe(m_fds), 0);
    m_writer = std::thread([fd = m_fds[1]] {
      const std::string block(4096, 'x');
      while (::write(fd, block.data(), block.size()) > 0) {
      }
      ::close(fd);
    });
  }
  ~EndlessPipe() {
    ::close(m_fds[0]);
    m_writer.join();
  }
  std::string Path() const { return "/proc/self/fd/" + std::to_string(m_fds[0]); }

 private:
  int m_fds[2] = {-1, -1};
  std::thread m_writer;
};

TEST(FileInput, AnEndlessStreamStopsAtTheLimit) {
  const EndlessPipe pipe;
  EXPECT_EQ(ProblemOf([&] { engine::ReadFileBounded(pipe.Path(), 1000, "scenario file"); }),
            pipe.Path() + ": scenario file is more than 1000 bytes; the limit is 1000");
}

TEST(FileInput, WhatIsNotAFileIsNamedForWhatItIs) {
  EXPECT_EQ(ProblemOf([] { engine::ReadFileBounded("/dev/zero", 1000, "scenario file"); }),
            "/dev/zero: is a character device, not a scenario file");
  const fs::path folder =
      fs::temp_directory_path() / ("dbugsim_what_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  fs::create_symlink(folder / "b", folder / "a");
  fs::create_symlink(folder / "a", folder / "b");
  EXPECT_EQ(ProblemOf([&] { engine::ReadFileBounded(folder / "a", 10, "scenario file"); }),
            (folder / "a").string() + ": is a loop of symbolic links, not a scenario file");
  // A named pipe nothing writes to: refused at once rather than waited on for ever.
  ASSERT_EQ(::mkfifo((folder / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(ProblemOf([&] { engine::ReadFileBounded(folder / "fifo", 10, "scenario file"); }),
            (folder / "fifo").string() + ": is a pipe that nothing wrote to, not a scenario file");
  fs::remove_all(folder);
}

TEST(FileInput, AFileIsReadWholeUpToTheLimit) {
  const fs::path path = fs::temp_directory_path() / ("dbugsim_in_" + std::to_string(::getpid()));
  std::ofstream(path) << std::string(1000, 'x');
  EXPECT_EQ(engine::ReadFileBounded(path, 1000, "x").size(), 1000u);
  EXPECT_EQ(ProblemOf([&] { engine::ReadFileBounded(path, 999, "scenario file"); }),
            path.string() + ": scenario file is 1000 bytes; the limit is 999");
  EXPECT_EQ(ProblemOf([] { engine::ReadFileBounded("/tmp", 10, "scenario file"); }),
            "/tmp: is a folder, not a scenario file");
  EXPECT_EQ(ProblemOf([] { engine::ReadFileBounded("/no/such", 10, "scenario file"); }),
            "/no/such: does not exist");
  fs::remove(path);
}

TEST(FileInput, InspectSeesTheStartAndCanStopTheRead) {
  const EndlessPipe pipe;
  std::size_t seen = 0;
  EXPECT_EQ(ProblemOf([&] {
              engine::ReadFileBounded(
                  pipe.Path(), 1u << 30, "recording", [&](std::string_view first) {
                    seen = first.size();
                    throw engine::InputError("the pipe", 0, 0, "not a recording");
                  });
            }),
            "the pipe: not a recording");
  EXPECT_GE(seen, 65536u);
  EXPECT_LT(seen, 1u << 20);
}

TEST(Printable, ControlCharactersAreEscapedAndTextStaysOnOneLine) {
  EXPECT_EQ(engine::Printable("a\nb\tc\x1b[31md\x7f"), "a\\nb\\tc\\x1b[31md\\x7f");
  EXPECT_EQ(engine::Printable("plain: 1.5 m/s, ±"), "plain: 1.5 m/s, ±");
  EXPECT_EQ(engine::InputError("f\nile", 2, 3, "key 'a\nb'").what(),
            std::string("f\\nile:2:3: key 'a\\nb'"));
}

}  // namespace

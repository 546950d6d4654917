// Output files are replaced whole or not at all: a write that fails leaves the earlier file
// as it was and no temporary behind.
#include "engine/file_output.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path Folder(const std::string& name) {
  const fs::path folder =
      fs::temp_directory_path() / ("dbugsim_output_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(FileOutput, ReplacesTheWholeFile) {
  const fs::path folder = Folder("replace");
  std::ofstream(folder / "out.csv") << "a much longer earlier content\n";
  engine::WriteFileAtomically(folder / "out.csv", "new\n");
  EXPECT_EQ(Slurp(folder / "out.csv"), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  fs::remove_all(folder);
}

// Root ignores read-only permissions, so the write is made to fail the way a full disk does:
// a file size limit (RLIMIT_FSIZE), in a child process so the test runner is unaffected.
TEST(FileOutput, AFailedWriteLeavesTheEarlierFileUntouched) {
  const fs::path folder = Folder("fail");
  const fs::path target = folder / "out.csv";
  std::ofstream(target) << "precious\n";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // make write() fail with EFBIG instead of killing us
    const rlimit limit{1024, 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      engine::WriteFileAtomically(target, std::string(100000, 'x'));
    } catch (const engine::OutputError& error) {
      const std::string what = error.what();
      ::_exit(what.find(target.string() + ": cannot write: write: File too large") == 0 ? 0 : 3);
    }
    ::_exit(2);  // the write did not fail
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(Slurp(target), "precious\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  fs::remove_all(folder);
}

TEST(FileOutput, AMissingFolderIsNamed) {
  try {
    engine::WriteFileAtomically("/no/such/folder/out.csv", "x");
    ADD_FAILURE() << "wrote into a folder that does not exist";
  } catch (const engine::OutputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("/no/such/folder/out.csv: cannot write: ", 0), 0u);
  }
}

}  // namespace

// End to end: `cropcloud-cli info` on every file of the corrupted corpus exits with code 2 and prints exactly one
// line on stderr, naming the file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/corrupt_corpus.h"
#include "test_paths.h"

namespace {

struct CliRun {
  int exitCode = -1;
  std::string err;
};

CliRun runInfo(const std::string& file, const std::string& errPath) {
  const std::string cmd =
      std::string("'") + CC_BIN_DIR + "/cropcloud-cli' info '" + file + "' >/dev/null 2>'" + errPath + "'";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(errPath);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

TEST(CliCorrupt, EveryCorpusFileExitsTwoWithOneLine) {
  const auto dir = std::filesystem::path(CC_BUILD_DIR) / "test-scratch" / "cli_corrupt";
  std::filesystem::remove_all(dir);
  const auto files = cc::test::writeCorruptCorpus(dir.string());
  ASSERT_GT(files.size(), 20u);
  for (const auto& f : files) {
    const CliRun r = runInfo(f, (dir / "stderr.txt").string());
    EXPECT_EQ(r.exitCode, 2) << f << ": " << r.err;
    size_t lines = 0;
    for (char c : r.err) lines += c == '\n';
    EXPECT_EQ(lines, 1u) << f << ": " << r.err;
    EXPECT_NE(r.err.find(f), std::string::npos) << "names the file: " << r.err;
  }
}

}  // namespace

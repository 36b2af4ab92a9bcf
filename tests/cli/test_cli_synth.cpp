// End to end: `cropcloud-cli synth` writes a map and a truth table, the same bytes for the same seed in separate
// runs, and refuses bad requests with the documented exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cropcloud/io.h"
#include "test_paths.h"

namespace {

int runCli(const std::string& args, const std::string& errPath) {
  const std::string cmd = std::string("'") + CC_BIN_DIR + "/cropcloud-cli' " + args + " >/dev/null 2>'" + errPath + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One folder per test: ctest runs the tests of this file side by side, and a shared folder was wiped under a
// neighbour's feet (SameSeedSameFilesAcrossRuns read a vanished file in CI).
std::filesystem::path scratch() {
  const auto dir = std::filesystem::path(CC_BUILD_DIR) / "test-scratch" /
                   ("cli_synth_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CliSynth, SameSeedSameFilesAcrossRuns) {
  const auto dir = scratch();
  const std::string err = (dir / "err.txt").string();
  for (const char* run : {"a", "b"}) {
    const std::string args = std::string("synth orchard --seed 3 --points 20000 --furrows 3 --trees 4 --out '") +
                             (dir / run).string() + ".las' --truth '" + (dir / run).string() + ".csv'";
    ASSERT_EQ(runCli(args, err), 0) << slurp(err);
  }
  EXPECT_EQ(slurp((dir / "a.las").string()), slurp((dir / "b.las").string()));
  const std::string truth = slurp((dir / "a.csv").string());
  EXPECT_EQ(truth, slurp((dir / "b.csv").string()));
  EXPECT_EQ(truth.rfind("furrow,tree,x,y,height,crown_diameter\n", 0), 0u);
  EXPECT_EQ(std::count(truth.begin(), truth.end(), '\n'), 13);
  const cc::Map m = cc::readMap((dir / "a.las").string());
  EXPECT_EQ(m.size(), 20'000u);
  const cc::Bounds b = cc::originalBounds(m);
  EXPECT_NEAR(b.min.x(), 500000.0, 0.5);
  EXPECT_NEAR(b.min.y(), 5000000.0, 0.5);
}

TEST(CliSynth, OriginMovesTheSceneAndWeekGrowsThePasture) {
  const auto dir = scratch();
  const std::string err = (dir / "err.txt").string();
  ASSERT_EQ(runCli("synth pasture --week 4 --points 5000 --origin 600000.25 4000000.5 250 --truth '" +
                       (dir / "p.csv").string() + "'",
                   err),
            0)
      << slurp(err);
  const std::string t = slurp((dir / "p.csv").string());
  // week, mean, p99, then the sward's first corner: origin + the 1.5 m mowed band.
  std::stringstream ss(t.substr(t.find('\n') + 1));
  std::string week, mean, p99, x1, y1;
  std::getline(ss, week, ','), std::getline(ss, mean, ','), std::getline(ss, p99, ',');
  std::getline(ss, x1, ','), std::getline(ss, y1, ',');
  EXPECT_EQ(week, "4");
  EXPECT_NEAR(std::stod(mean), 0.05 + 3 * 0.04, 0.02);
  EXPECT_NEAR(std::stod(x1), 600001.75, 1e-4);
  EXPECT_NEAR(std::stod(y1), 4000002.0, 1e-4);
}

TEST(CliSynth, BadRequestsGiveUsageErrors) {
  const auto dir = scratch();
  const std::string err = (dir / "err.txt").string(), out = " --truth '" + (dir / "t.csv").string() + "'";
  EXPECT_EQ(runCli("synth no-such-scene" + out, err), 1);
  EXPECT_EQ(runCli("synth orchard --week 3" + out, err), 1) << "--week is the pasture's";
  EXPECT_EQ(runCli("synth pasture --week 0" + out, err), 1);
  EXPECT_EQ(runCli("synth wheat-plots --rows 0" + out, err), 1);
  EXPECT_EQ(runCli("synth maize-rows", err), 1) << "nothing to write";
  EXPECT_EQ(runCli("synth orchard --out '" + (dir / "x.unknown").string() + "'", err), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
}

}  // namespace

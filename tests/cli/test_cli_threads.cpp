// End-to-end: --threads N (before or after the subcommand) and CROPCLOUD_THREADS limit the parallel routines
// without changing a byte of the results; a bad count is a usage error (exit 1).
#include <gtest/gtest.h>

#include "core/test_util.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

TEST(CliThreads, PlotsTablesAndGroundAreByteIdenticalOnOneAndTwoThreads) {
  const std::string d = cc::test::scratchDir("cli_threads") + "/";
  std::string out;
  ASSERT_EQ(runCli(d, "synth wheat-plots --points 250000 --out " + d + "field.las", out), 0) << out;
  ASSERT_EQ(runCli(d, "--threads 1 plots " + d + "field.las --count 112 --table " + d + "one.csv --grid-out " + d +
                          "one.json", out), 0) << slurpFile(d + "err.txt");
  ASSERT_EQ(runCli(d, "plots " + d + "field.las --count 112 --table " + d + "two.csv --grid-out " + d +
                          "two.json --threads 2", out), 0) << slurpFile(d + "err.txt");
  const std::string one = slurpFile(d + "one.csv");
  ASSERT_GT(one.size(), 1000u);
  EXPECT_EQ(one, slurpFile(d + "two.csv"));
  EXPECT_EQ(slurpFile(d + "one.json"), slurpFile(d + "two.json"));

  ASSERT_EQ(runCli(d, "--threads 1 ground " + d + "field.las --method local --out " + d + "g1.las", out), 0)
      << slurpFile(d + "err.txt");
  ASSERT_EQ(runCli(d, "ground " + d + "field.las --method local --out " + d + "g3.las --threads 3", out), 0)
      << slurpFile(d + "err.txt");
  EXPECT_EQ(slurpFile(d + "g1.las"), slurpFile(d + "g3.las"));
}

TEST(CliThreads, ZeroOrNonNumericThreadCountIsAUsageError) {
  const std::string d = cc::test::scratchDir("cli_threads_bad") + "/";
  std::string out;
  EXPECT_EQ(runCli(d, "--threads 0 info " + d + "nothing.las", out), 1);
  EXPECT_NE(slurpFile(d + "err.txt").find("--threads"), std::string::npos) << slurpFile(d + "err.txt");
  EXPECT_EQ(runCli(d, "--threads many info " + d + "nothing.las", out), 1);
}

}  // namespace

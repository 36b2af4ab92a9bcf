// End-to-end: the real cropcloud-cli binary on files written here. info --json fields, the LAS -> PCD -> PLY ->
// LAS chain at UTM sizes (every point back to 1 mm of the generated truth), exit codes and one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/test_util.h"
#include "cropcloud/io.h"
#include "test_paths.h"

using namespace cc;

namespace {

struct CliResult {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratch() {
  // One folder per test: ctest runs tests as parallel processes and scratchDir() empties its folder.
  return test::scratchDir(std::string("cli_io_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

CliResult cli(const std::string& dir, const std::string& args) {
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const std::string cmd = std::string(CC_BIN_DIR "/cropcloud-cli ") + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

size_t lineCount(const std::string& s) {
  return static_cast<size_t>(std::count(s.begin(), s.end(), '\n'));
}

// Truth on whole millimetres so that LAS at 1 mm scale stores it exactly.
std::vector<Eigen::Vector3d> utmTruth(size_t n) {
  std::vector<Eigen::Vector3d> p;
  for (size_t i = 0; i < n; ++i)
    p.emplace_back(500000.0 + static_cast<double>(i * 137 % 100000) / 1000.0,
                   5000000.0 + static_cast<double>(i * 291 % 200000) / 1000.0,
                   210.0 + static_cast<double>(i % 997) / 1000.0);
  return p;
}

Map utmMap(size_t n) {
  Map m = mapFromOriginal(utmTruth(n));
  for (size_t i = 0; i < n; ++i) {
    m.classification.push_back(static_cast<uint8_t>(i % 4 == 0 ? 2 : 1));
    m.intensity.push_back(static_cast<uint16_t>(i % 1000));
  }
  return m;
}

}  // namespace

TEST(CliInfo, JsonOnPcdReportsEveryField) {
  const std::string dir = scratch();
  const Map m = utmMap(400);
  writePcd(m, dir + "/map.pcd");
  const CliResult r = cli(dir, "info --json " + dir + "/map.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"].get<uint64_t>(), 400u);
  EXPECT_EQ(j["format"], "pcd");
  EXPECT_TRUE(j["version"].is_null());
  EXPECT_TRUE(j["point_format"].is_null());
  EXPECT_TRUE(j["crs"].is_null());
  EXPECT_EQ(j["dropped_invalid"].get<uint64_t>(), 0u);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : utmTruth(400)) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(j["bounds"]["min"][k].get<double>(), lo[k], 1e-3);
    EXPECT_NEAR(j["bounds"]["max"][k].get<double>(), hi[k], 1e-3);
    EXPECT_EQ(j["offset"][k].get<double>(), std::floor(lo[k]));
  }
  EXPECT_EQ(j["attributes"], (nlohmann::json{"intensity", "classification"}));
  EXPECT_EQ(j["classification"], (nlohmann::json{{"1", 300}, {"2", 100}}));
}

TEST(CliInfo, JsonOnTextCountsDroppedPoints) {
  const std::string dir = scratch();
  std::ofstream(dir + "/pts.xyz") << "1 2 3\nnan 2 3\n4 5 6\n1 inf 1\n";
  const CliResult r = cli(dir, "info --json " + dir + "/pts.xyz");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"].get<uint64_t>(), 2u);
  EXPECT_EQ(j["dropped_invalid"].get<uint64_t>(), 2u);
  EXPECT_EQ(j["format"], "xyz");
  EXPECT_EQ(j["bounds"]["max"], (nlohmann::json{4.0, 5.0, 6.0}));
  EXPECT_TRUE(j["attributes"].empty());
  EXPECT_TRUE(j["classification"].empty());
}

TEST(CliInfo, JsonOnLasReportsVersionAndPointFormat) {
  const std::string dir = scratch();
  writeMap(utmMap(50), dir + "/map.las");
  const CliResult r = cli(dir, "info --json " + dir + "/map.las");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "las");
  EXPECT_EQ(j["version"], "1.2");
  EXPECT_TRUE(j["point_format"].is_number_integer());
  EXPECT_EQ(j["points"].get<uint64_t>(), 50u);
}

TEST(CliConvert, LasToPcdToPlyToLasKeepsEveryPointToAMillimetre) {
  const std::string dir = scratch();
  const size_t n = 5000;
  const std::vector<Eigen::Vector3d> truth = utmTruth(n);
  writeMap(utmMap(n), dir + "/a.las");
  for (const auto& [in, out] : {std::pair{"a.las", "b.pcd"}, {"b.pcd", "c.ply"}, {"c.ply", "d.las"}}) {
    const CliResult r = cli(dir, std::string("convert ") + dir + "/" + in + " " + dir + "/" + out);
    ASSERT_EQ(r.code, 0) << in << " -> " << out << ": " << r.err;
  }
  const Map back = readMap(dir + "/d.las");
  ASSERT_EQ(back.size(), n);
  for (size_t i = 0; i < n; ++i)
    ASSERT_LT((back.toOriginal(back.points[i]) - truth[i]).cwiseAbs().maxCoeff(), 1e-3) << "point " << i;
  EXPECT_EQ(back.classification, utmMap(n).classification);
  EXPECT_EQ(back.intensity, utmMap(n).intensity);
}

TEST(CliConvert, PlyToCsvToPcdKeepsCoordinates) {
  const std::string dir = scratch();
  const size_t n = 2000;
  writePly(utmMap(n), dir + "/a.ply");
  ASSERT_EQ(cli(dir, "convert " + dir + "/a.ply " + dir + "/b.csv").code, 0);
  ASSERT_EQ(cli(dir, "convert " + dir + "/b.csv " + dir + "/c.pcd").code, 0);
  const Map back = readMap(dir + "/c.pcd");
  const auto truth = utmTruth(n);
  ASSERT_EQ(back.size(), n);
  for (size_t i = 0; i < n; ++i)
    ASSERT_LT((back.toOriginal(back.points[i]) - truth[i]).cwiseAbs().maxCoeff(), 1e-3) << "point " << i;
}

TEST(CliErrors, MissingFileExits2WithOneLine) {
  const std::string dir = scratch();
  for (const std::string args : {"info " + dir + "/absent.las", "convert " + dir + "/absent.pcd " + dir + "/o.ply"}) {
    const CliResult r = cli(dir, args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("absent"), std::string::npos) << r.err;
  }
}

TEST(CliErrors, UnknownExtensionExits2WithOneLine) {
  const std::string dir = scratch();
  std::ofstream(dir + "/map.foo") << "1 2 3\n";
  for (const std::string args : {"info " + dir + "/map.foo", "convert " + dir + "/map.foo " + dir + "/o.ply"}) {
    const CliResult r = cli(dir, args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("map.foo"), std::string::npos) << r.err;
  }
}

TEST(CliErrors, LyingPcdExits2WithOneLineAndNoPclChatter) {
  const std::string dir = scratch();
  std::ofstream(dir + "/lie.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000\n"
                                     "HEIGHT 1\nPOINTS 1000\nDATA binary\n0123456789";
  const CliResult r = cli(dir, "info " + dir + "/lie.pcd");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("lie.pcd"), std::string::npos) << r.err;
}

TEST(CliErrors, BadTextRowNamesTheLine) {
  const std::string dir = scratch();
  std::ofstream(dir + "/bad.csv") << "x,y,z\n1,2,3\n4,five,6\n";
  const CliResult r = cli(dir, "convert " + dir + "/bad.csv " + dir + "/out.ply");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(dir + "/out.ply").good());
}

TEST(CliHelp, EverySubcommandHasHelp) {
  const std::string dir = scratch();
  for (const std::string sub : {"info", "convert"}) {
    const CliResult r = cli(dir, sub + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find(sub), std::string::npos) << r.out;
  }
  EXPECT_EQ(cli(dir, "--help").code, 0);
}

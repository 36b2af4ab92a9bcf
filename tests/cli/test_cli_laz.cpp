// End to end through the real cropcloud-cli: info on LAZ reports the LAZ fields, convert LAZ -> LAS -> LAZ keeps
// every point, and damaged LAZ files exit with code 2 and one line on stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_paths.h"

namespace {

struct CliResult {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliResult cli(const std::string& args, const std::filesystem::path& scratch) {
  const std::string out = (scratch / "out.txt").string(), err = (scratch / "err.txt").string();
  const int status = std::system((std::string("'") + CC_BIN_DIR + "/cropcloud-cli' " + args + " >'" + out + "' 2>'" +
                                  err + "'").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string sharedLaz() {
  const auto d = std::filesystem::path(CC_SHARED_DIR) / "data" / "laz";
  return std::filesystem::exists(d) ? d.string() : std::string();
}

std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::path(CC_BUILD_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(CliLaz, InfoReportsCompressorAndChunkSize) {
  const std::string laz = sharedLaz();
  if (laz.empty()) GTEST_SKIP() << "../shared/data/laz is not here";
  const auto dir = scratch("cli_laz_info");
  const CliResult r = cli("info --json '" + laz + "/pf1_extrabytes_mixedconifer_c10k.laz'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"].get<uint64_t>(), 37657u);
  EXPECT_EQ(j["format"], "las");
  EXPECT_EQ(j["laz"]["compressor"].get<int>(), 2);
  EXPECT_EQ(j["laz"]["chunk_size"].get<int>(), 10000);
  const CliResult copc = cli("info --json '" + laz + "/pf7_simple_copc.laz'", dir);
  ASSERT_EQ(copc.code, 0) << copc.err;
  EXPECT_EQ(nlohmann::json::parse(copc.out)["laz"]["chunk_size"], "variable");
  const CliResult v1 = cli("info --json '" + laz + "/pf0_pointwise_v1.laz'", dir);
  ASSERT_EQ(v1.code, 0) << v1.err;
  const auto j1 = nlohmann::json::parse(v1.out);
  EXPECT_EQ(j1["laz"]["compressor"].get<int>(), 1);
  EXPECT_EQ(j1["points"].get<uint64_t>(), 11781u);
  EXPECT_EQ(j1["version"], "1.0");
  // The text form names the LAS version and point format like a LAS file's, then the LASzip layout.
  const CliResult text = cli("info '" + laz + "/pf8_terrascan_c10k.laz'", dir);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("las 1.4, point format 8 (LASzip layered chunked (3), chunk 10000: POINT14 v3, "
                          "RGBNIR14 v3, BYTE14(3) v3)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("points:          37805"), std::string::npos) << text.out;
}

TEST(CliLaz, ConvertLazToLasToLazKeepsEveryPoint) {
  const std::string laz = sharedLaz();
  if (laz.empty()) GTEST_SKIP() << "../shared/data/laz is not here";
  const auto dir = scratch("cli_laz_convert");
  const std::string las = (dir / "a.las").string(), back = (dir / "b.laz").string();
  ASSERT_EQ(cli("convert '" + laz + "/pf7_autzen_trim.laz' '" + las + "'", dir).code, 0);
  ASSERT_EQ(cli("convert '" + las + "' '" + back + "'", dir).code, 0);
  const CliResult a = cli("info --json '" + las + "'", dir);
  const CliResult b = cli("info --json '" + back + "'", dir);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["points"], 110000);
  EXPECT_EQ(ja["points"], jb["points"]);
  EXPECT_EQ(ja["bounds"], jb["bounds"]);
  EXPECT_EQ(ja["classification"], jb["classification"]);
  EXPECT_TRUE(ja["laz"].is_null());
  EXPECT_EQ(jb["laz"]["compressor"], 3);  // a plain convert keeps point format 7: point14 codecs
  // --crop keeps whole records too (issue 14): point format 7 and its point14 codecs stay.
  const std::string cropped = (dir / "c.laz").string();
  ASSERT_EQ(cli("convert '" + las + "' '" + cropped + "' --crop -1e9 -1e9 1e9 1e9", dir).code, 0);
  const auto jc = nlohmann::json::parse(cli("info --json '" + cropped + "'", dir).out);
  EXPECT_EQ(jc["points"], 110000);
  EXPECT_EQ(jc["point_format"], 7);
  EXPECT_EQ(jc["laz"]["compressor"], 3);
  // A voxel grid writes the map anew: LAS 1.2 unless 1.4 is needed, so point10 codecs; on the source's LAS scale.
  const std::string voxel = (dir / "v.laz").string();
  ASSERT_EQ(cli("convert '" + las + "' '" + voxel + "' --voxel 1", dir).code, 0);
  const auto jv = nlohmann::json::parse(cli("info --json '" + voxel + "'", dir).out);
  EXPECT_EQ(jv["laz"]["compressor"], 2);
  EXPECT_EQ(jv["las_scale"], ja["las_scale"]);
}

TEST(CliLaz, DamagedLazExitsTwoWithOneLine) {
  const std::string laz = sharedLaz();
  if (laz.empty()) GTEST_SKIP() << "../shared/data/laz is not here";
  const auto dir = scratch("cli_laz_damaged");
  const std::string src = slurp(laz + "/pf3_autzen_trim.laz");
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream((dir / name).string(), std::ios::binary) << bytes;
    return (dir / name).string();
  };
  std::string tablePastEnd = src;
  const uint32_t offset = uint32_t(uint8_t(src[96])) | uint32_t(uint8_t(src[97])) << 8 |
                          uint32_t(uint8_t(src[98])) << 16 | uint32_t(uint8_t(src[99])) << 24;
  for (int i = 0; i < 8; ++i) tablePastEnd[offset + i] = char(i == 5 ? 1 : 0);  // 2^40
  // Without a chunk table the chunks are decoded in turn; cut inside one, that must fail the same way.
  std::string noTableCut = src.substr(0, src.size() * 2 / 3);
  for (int i = 0; i < 8; ++i) noTableCut[offset + i] = char(0xFF);
  const std::string v1 = slurp(laz + "/pf0_pointwise_v1.laz");
  const std::string files[] = {write("truncated.laz", src.substr(0, src.size() / 2)),
                               write("table_past_end.laz", tablePastEnd),
                               write("chunk_cut.laz", src.substr(0, offset + 3000)),
                               write("no_table_cut.laz", noTableCut),
                               write("pointwise_v1_cut.laz", v1.substr(0, v1.size() / 2))};
  for (const auto& f : files) {
    const CliResult r = cli("info '" + f + "'", dir);
    EXPECT_EQ(r.code, 2) << f << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
  }
}

}  // namespace

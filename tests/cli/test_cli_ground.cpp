// End-to-end: cropcloud-cli ground with every method on generated scenes whose ground is known: the written
// classification against the truth labels, the --json fields against the generating plane, and bad input as the
// documented exit codes (1 usage, 2 input).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

// z = 0.02 x - 0.01 y + 100 (original frame) over 12 x 12 m at UTM size with 4 mm noise; bushes 0.2-0.6 m tall
// stand only inside the central 8 x 8 m, so a 2 m band around it is bare (the perimeter method's band).
constexpr double kX0 = 500000, kY0 = 5000000;
double groundZ(double x, double y) { return 0.02 * (x - kX0) - 0.01 * (y - kY0) + 100; }

struct Scene {
  std::string path, polygon;
  std::vector<uint8_t> isGround;  // truth per point, in file order
  std::vector<uint8_t> inBand;    // within the perimeter method's 1.5 m band outside the sward polygon
};

Scene writeTiltedScene(const std::string& dir) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> N(0, 0.004);
  std::vector<Eigen::Vector3d> pts;
  Scene s;
  for (int i = 0; i < 30000; ++i) {
    const double x = kX0 + 12 * U(rng), y = kY0 + 12 * U(rng);
    const bool inside = x > kX0 + 2 && x < kX0 + 10 && y > kY0 + 2 && y < kY0 + 10;
    // Bushes on a 1 m lattice inside, radius 0.3 m, 0.2-0.6 m tall.
    const double cx = std::floor(x - kX0) + 0.5, cy = std::floor(y - kY0) + 0.5;
    const double r = std::hypot(x - kX0 - cx, y - kY0 - cy);
    const double top = 0.2 + 0.4 * std::fmod(cx * 7 + cy * 3, 5.0) / 5.0;
    const bool plant = inside && r < 0.3 && U(rng) < 0.7;
    const double z = groundZ(x, y) + (plant ? top * (0.3 + 0.7 * U(rng)) + 0.05 : N(rng));
    pts.emplace_back(x, y, z);
    s.isGround.push_back(!plant);
    const double bx = std::max({kX0 + 2 - x, x - kX0 - 10, 0.0}), by = std::max({kY0 + 2 - y, y - kY0 - 10, 0.0});
    s.inBand.push_back(!inside && std::hypot(bx, by) < 1.5);
  }
  s.path = dir + "/tilted.las";
  cc::writeMap(cc::mapFromOriginal(pts), s.path);
  s.polygon = dir + "/sward.geojson";
  std::ofstream(s.polygon) << std::fixed
                           << "{\"type\":\"Polygon\",\"coordinates\":[[[" << kX0 + 2 << "," << kY0 + 2 << "],["
                           << kX0 + 10 << "," << kY0 + 2 << "],[" << kX0 + 10 << "," << kY0 + 10 << "],[" << kX0 + 2
                           << "," << kY0 + 10 << "],[" << kX0 + 2 << "," << kY0 + 2 << "]]]}";
  return s;
}

struct Score {
  double groundRecall = 0, plantRecall = 0;  // share of true ground called ground, of true plants called other
  size_t written = 0;
};

Score score(const std::string& outPath, const std::vector<uint8_t>& isGround) {
  const cc::Map m = cc::readMap(outPath);
  Score s;
  s.written = m.size();
  if (m.classification.size() != isGround.size()) return s;
  size_t g = 0, gHit = 0, p = 0, pHit = 0;
  for (size_t i = 0; i < isGround.size(); ++i) {
    EXPECT_TRUE(m.classification[i] == 1 || m.classification[i] == 2) << int(m.classification[i]);
    if (isGround[i]) ++g, gHit += m.classification[i] == 2;
    else ++p, pHit += m.classification[i] == 1;
  }
  s.groundRecall = double(gHit) / double(g);
  s.plantRecall = double(pHit) / double(p);
  return s;
}

TEST(CliGround, EveryMethodClassifiesTheTiltedSceneAndReportsJson) {
  const std::string dir = cc::test::scratchDir("cli_ground_tilted");
  const Scene sc = writeTiltedScene(dir);
  for (const std::string method : {"ransac-plane", "local", "perimeter", "auto"}) {
    std::string out;
    const std::string extra = method == "perimeter" ? " --polygon " + sc.polygon : "";
    ASSERT_EQ(runCli(dir, "ground " + sc.path + " --method " + method + extra + " --out " + dir + "/g.las --json", out),
              0)
        << method << ": " << slurpFile(dir + "/err.txt");
    // The perimeter method calls ground only the band points on its plane (seed 000's mowed perimeter).
    std::vector<uint8_t> truth = sc.isGround;
    if (method == "perimeter")
      for (size_t i = 0; i < truth.size(); ++i) truth[i] = truth[i] && sc.inBand[i];
    const Score s = score(dir + "/g.las", truth);
    EXPECT_EQ(s.written, sc.isGround.size()) << method;
    EXPECT_GT(s.groundRecall, 0.95) << method;
    EXPECT_GT(s.plantRecall, 0.95) << method;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["points"].get<uint64_t>(), sc.isGround.size()) << method;
    // ground_points is what the model calls ground; the file's class-2 count must be the same number.
    const cc::Map m = cc::readMap(dir + "/g.las");
    EXPECT_EQ(j["ground_points"].get<uint64_t>(), size_t(std::count(m.classification.begin(), m.classification.end(), 2)))
        << method;
    EXPECT_LT(j["residual_rms"].get<double>(), 0.02) << method;
    EXPECT_FALSE(j["method"].get<std::string>().empty());
    if (method == "ransac-plane" || method == "perimeter") {
      // n . p + d = 0 in the original frame, against z = 0.02 x' - 0.01 y' + 100 (x' = x - kX0, y' = y - kY0).
      const auto& n = j["plane"]["normal"];
      const Eigen::Vector3d nv(n[0].get<double>(), n[1].get<double>(), n[2].get<double>());
      const Eigen::Vector3d truth = Eigen::Vector3d(-0.02, 0.01, 1).normalized();
      EXPECT_GT(nv.normalized().dot(truth), std::cos(0.2 * M_PI / 180)) << method;
      const double d = j["plane"]["d"].get<double>();
      for (const Eigen::Vector2d& q : {Eigen::Vector2d(kX0 + 1, kY0 + 1), Eigen::Vector2d(kX0 + 11, kY0 + 6)}) {
        const Eigen::Vector3d p(q.x(), q.y(), groundZ(q.x(), q.y()));
        EXPECT_NEAR((nv.dot(p) + d) / nv.norm(), 0.0, 0.005) << method;
      }
    }
    if (method == "local") {
      EXPECT_TRUE(j["plane"].is_null());
      EXPECT_GT(j["grid"]["nx"].get<int>(), 1);
      EXPECT_NEAR(j["grid"]["x0"].get<double>(), kX0, 2.0);
    }
  }
}

TEST(CliGround, WeightedSumAndLocalLabelTheCabbageStrip) {
  // Seed 003's ridged strip: the truth says which points are plants (METHODS: >= 95 % correct expected).
  const std::string dir = cc::test::scratchDir("cli_ground_cabbage");
  cc::CabbageStripParams p;
  p.rows = 2;
  p.rowLengthM = 4;
  p.common.points = 40000;
  const cc::CabbageStripScene sc = cc::makeCabbageStrip(p);
  const std::string map = dir + "/strip.las";
  cc::writeMap(sc.map, map);
  std::vector<uint8_t> isGround(sc.isPlant.size());
  for (size_t i = 0; i < isGround.size(); ++i) isGround[i] = !sc.isPlant[i];
  for (const std::string method : {"weighted-sum", "local"}) {
    std::string out;
    ASSERT_EQ(runCli(dir, "ground " + map + " --method " + method + " --out " + dir + "/g.las --json", out), 0)
        << method << ": " << slurpFile(dir + "/err.txt");
    const Score s = score(dir + "/g.las", isGround);
    const double total = double(isGround.size());
    const double plants = double(std::count(sc.isPlant.begin(), sc.isPlant.end(), 1));
    const double correct = s.groundRecall * (total - plants) + s.plantRecall * plants;
    EXPECT_GT(correct / total, 0.95) << method << " ground " << s.groundRecall << " plants " << s.plantRecall;
    EXPECT_EQ(nlohmann::json::parse(out)["points"].get<uint64_t>(), isGround.size());
  }
}

TEST(CliGround, BadInputAndUsageExitCodes) {
  const std::string dir = cc::test::scratchDir("cli_ground_bad");
  const Scene sc = writeTiltedScene(dir);
  std::string out;
  EXPECT_EQ(runCli(dir, "ground " + dir + "/missing.las --method ransac-plane --out " + dir + "/g.las", out), 2);
  EXPECT_EQ(runCli(dir, "ground " + sc.path + " --method no-such-method --out " + dir + "/g.las", out), 1);
  EXPECT_EQ(runCli(dir, "ground " + sc.path + " --method perimeter --out " + dir + "/g.las", out), 1);
  EXPECT_EQ(runCli(dir, "ground " + sc.path + " --method ransac-plane", out), 1);  // --out is required
  std::ofstream(dir + "/bad.geojson") << "{\"type\": \"Polygon\", \"coordinates\": [[[1, \"x\"]]]}";
  EXPECT_EQ(runCli(dir, "ground " + sc.path + " --method perimeter --polygon " + dir + "/bad.geojson --out " + dir +
                            "/g.las",
                   out),
            2);
  // A LAS file cut short: the header promises more points than the file holds.
  const std::string bytes = slurpFile(sc.path);
  std::ofstream(dir + "/short.las", std::ios::binary).write(bytes.data(), long(bytes.size() / 2));
  EXPECT_EQ(runCli(dir, "ground " + dir + "/short.las --method ransac-plane --out " + dir + "/g.las", out), 2);
  EXPECT_NE(slurpFile(dir + "/err.txt").find("short.las"), std::string::npos) << "the error names the file";
  // A grid cell so small that the node count overflows: a usage error naming --cell, not an allocation failure.
  for (const char* method : {"local", "weighted-sum"}) {
    EXPECT_EQ(runCli(dir, "ground " + sc.path + " --method " + method + " --cell 1e-9 --out " + dir + "/g.las", out),
              1) << method;
    EXPECT_NE(slurpFile(dir + "/err.txt").find("--cell"), std::string::npos) << slurpFile(dir + "/err.txt");
  }
}

}  // namespace

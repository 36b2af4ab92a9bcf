// End-to-end: cropcloud-cli filter on a hand-built map whose outliers are known (a 2 cm grid of 50 x 50 points on
// z = 0 plus ten points 1-3 m above it): every step removes what the construction says, steps run in the order
// given and say so, LAS/LAZ/PLY are written, and bad input is refused with the documented exit codes. Dropping
// classes: hand-built classes, and the floor of a generated scan dropped with every other point kept in place
// (counts, coordinates and the LAS header's offset and bounds checked against the input file).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "core/test_util.h"
#include "cropcloud/io.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

const double kX0 = 500000.0, kY0 = 5000000.0;

std::string gridWithOutliers(const std::string& dir) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) pts.emplace_back(kX0 + 0.02 * i, kY0 + 0.02 * j, 100.0);
  for (int k = 0; k < 10; ++k) pts.emplace_back(kX0 + 0.1 * k, kY0 + 0.05 * k, 101.0 + 0.2 * k);
  const std::string path = dir + "grid.las";
  cc::writeMap(cc::mapFromOriginal(pts), path);
  return path;
}

size_t pointsIn(const std::string& path) {
  return cc::readMap(path).size();
}

double topZ(const std::string& path) {
  const cc::Map m = cc::readMap(path);
  double z = -INFINITY;
  for (const auto& p : m.points) z = std::max(z, m.toOriginal(p).z());
  return z;
}

TEST(CliFilter, EachStepRemovesWhatTheConstructionSays) {
  const std::string d = cc::test::scratchDir("cli_filter_steps") + "/";
  const std::string in = gridWithOutliers(d);
  std::string out;
  // Statistical: the ten lifted points are metres from everything; grid points' mean distances are centimetres.
  ASSERT_EQ(runCli(d, "filter " + in + " " + d + "sor.laz --outliers 20,2", out), 0) << slurpFile(d + "err.txt");
  EXPECT_EQ(pointsIn(d + "sor.laz"), 2500u);
  EXPECT_NEAR(topZ(d + "sor.laz"), 100.0, 1e-3);
  EXPECT_NE(slurpFile(d + "err.txt").find("removed 10 of 2510 points"), std::string::npos) << slurpFile(d + "err.txt");
  // Spacing rule: the grid's mean distance to 3 neighbours is 2-2.3 cm (median 2 cm), a lifted point's over 22 cm,
  // far above 4 x 2 cm.
  ASSERT_EQ(runCli(d, "filter " + in + " " + d + "sp.las --outliers 3,4x", out), 0) << slurpFile(d + "err.txt");
  EXPECT_EQ(pointsIn(d + "sp.las"), 2500u);
  EXPECT_NEAR(topZ(d + "sp.las"), 100.0, 1e-3);
  EXPECT_NE(slurpFile(d + "err.txt").find("statistical outliers 3,4x: removed 10 of 2510 points"), std::string::npos)
      << slurpFile(d + "err.txt");
  // Radius: a grid corner has 7 others within 4.5 cm (2, 2, 2.8, 4, 4, 4.5, 4.5 cm), the lifted points none.
  ASSERT_EQ(runCli(d, "filter " + in + " " + d + "ror.las --radius-outliers 0.045,5", out), 0);
  EXPECT_EQ(pointsIn(d + "ror.las"), 2500u);
  // Crop, six numbers: columns 0..24 (x up to 0.49 m), every row, the grid's height only.
  ASSERT_EQ(
      runCli(d, "filter " + in + " " + d + "crop.las --crop 499999.99,4999999.99,99.9,500000.49,5000001,100.1", out), 0)
      << slurpFile(d + "err.txt");
  EXPECT_EQ(pointsIn(d + "crop.las"), 25u * 50u);
  // Four numbers: XY only, all heights (the lifted points at x 0, 0.1, ..., 0.4 stay: five of them).
  ASSERT_EQ(runCli(d, "filter " + in + " " + d + "crop4.las --crop 499999.99,4999999.99,500000.49,5000001", out), 0);
  EXPECT_EQ(pointsIn(d + "crop4.las"), 25u * 50u + 5u);
  // Voxel 10 cm aligned to the local origin (the grid's corner): 5 x 5 grid points per voxel, 100 voxels, plus the
  // lifted points in voxels of their own.
  ASSERT_EQ(runCli(d, "filter " + in + " " + d + "vox.ply --voxel 0.1", out), 0) << slurpFile(d + "err.txt");
  EXPECT_EQ(pointsIn(d + "vox.ply"), 110u);
}

TEST(CliFilter, StepsRunInTheOrderGiven) {
  const std::string d = cc::test::scratchDir("cli_filter_order") + "/";
  const std::string in = gridWithOutliers(d);
  std::string out;
  // Voxel first: 110 centroids, of which the statistical step (k 4) drops the ten lone ones; outliers first: the
  // ten go, then 100 voxels. Same count either way, but each says what it saw, in the order given.
  ASSERT_EQ(runCli(d, "filter " + in + " " + d + "a.las --voxel 0.1 --outliers 4,1", out), 0);
  const std::string a = slurpFile(d + "err.txt");
  EXPECT_LT(a.find("voxel 0.1: removed 2400 of 2510"), a.find("statistical outliers 4,1: removed 10 of 110")) << a;
  ASSERT_EQ(runCli(d, "filter " + in + " " + d + "b.las --outliers 4,1 --voxel 0.1 --crop 0,0,1e9,1e9", out), 0);
  const std::string b = slurpFile(d + "err.txt");
  EXPECT_NE(b.find("statistical outliers 4,1: removed 10 of 2510"), std::string::npos) << b;
  EXPECT_LT(b.find("statistical outliers"), b.find("voxel 0.1: removed 2400 of 2500")) << b;
  EXPECT_LT(b.find("voxel"), b.find("crop 0,0,1e9,1e9: removed 0 of 100")) << b;
  EXPECT_EQ(pointsIn(d + "b.las"), 100u);
}

// The header's offset (bytes 155-178) and bounds (179-226: max x, min x, max y, min y, max z, min z) of a LAS file,
// read from the bytes, not through the reader under test.
struct LasFrame {
  double offset[3], max[3], min[3];
};
LasFrame lasFrame(const std::string& path) {
  const std::string b = slurpFile(path);
  EXPECT_GE(b.size(), 227u) << path;
  LasFrame f{};
  if (b.size() < 227) return f;
  auto at = [&](size_t o) {
    double v;
    std::memcpy(&v, b.data() + o, 8);
    return v;
  };
  for (int k = 0; k < 3; ++k) f.offset[k] = at(155 + 8 * k), f.max[k] = at(179 + 16 * k), f.min[k] = at(187 + 16 * k);
  return f;
}

// A point's original coordinates in LAS millimetres (both files are written at the 1 mm scale).
std::tuple<long long, long long, long long> mm(const cc::Map& m, size_t i) {
  const Eigen::Vector3d p = m.toOriginal(m.points[i]);
  return {std::llround(p.x() * 1000), std::llround(p.y() * 1000), std::llround(p.z() * 1000)};
}

TEST(CliFilter, DropClassesMakesASoilFreeScanInTheOriginalFrame) {
  // The guide's recipe: the floor of a generated lettuce-pots scan (class 2) dropped, every other point kept where
  // it was. The counts and coordinates to expect come from the input file itself.
  const std::string d = cc::test::scratchDir("cli_filter_classes") + "/";
  std::string out;
  ASSERT_EQ(runCli(d, "synth lettuce-pots --points 20000 --seed 3 --out " + d + "pots.las", out), 0);
  const cc::Map in = cc::readMap(d + "pots.las");
  ASSERT_TRUE(in.hasClassification());
  std::multiset<std::tuple<long long, long long, long long>> expected;
  std::map<int, size_t> classes;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < in.size(); ++i) {
    ++classes[in.classification[i]];
    if (in.classification[i] == 2) continue;
    expected.insert(mm(in, i));
    const Eigen::Vector3d p = in.toOriginal(in.points[i]);
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  ASSERT_GT(classes[2], 1000u);  // the floor is there to drop
  ASSERT_GT(expected.size(), 1000u);
  ASSERT_EQ(runCli(d, "filter " + d + "pots.las " + d + "plants.las --drop-classes 2", out), 0) << slurpFile(d + "err.txt");
  EXPECT_NE(slurpFile(d + "err.txt").find("drop classes 2: removed " + std::to_string(classes[2]) + " of " +
                                          std::to_string(in.size()) + " points"),
            std::string::npos)
      << slurpFile(d + "err.txt");
  const cc::Map kept = cc::readMap(d + "plants.las");
  ASSERT_EQ(kept.size(), in.size() - classes[2]);
  std::multiset<std::tuple<long long, long long, long long>> got;
  std::map<int, size_t> keptClasses;
  for (size_t i = 0; i < kept.size(); ++i) got.insert(mm(kept, i)), ++keptClasses[kept.classification[i]];
  EXPECT_EQ(keptClasses.count(2), 0u);
  for (const auto& [c, n] : classes)
    if (c != 2) EXPECT_EQ(keptClasses[c], n) << "class " << c;
  EXPECT_TRUE(got == expected) << "the points kept moved or changed";
  // The header: the input file's own LAS offset (a LAS written from a LAS keeps its grid, so no coordinate moves;
  // not recentred on the points kept), bounds those of the points kept.
  const LasFrame b = lasFrame(d + "plants.las"), source = lasFrame(d + "pots.las");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(b.offset[k], source.offset[k]) << "axis " << k;
    EXPECT_NEAR(b.min[k], lo[k], 1e-6) << "axis " << k;
    EXPECT_NEAR(b.max[k], hi[k], 1e-6) << "axis " << k;
  }
}

TEST(CliFilter, DropClassesByHand) {
  // 2,500 grid points of class 2, the ten lifted points of class 5, three more of class 7 beside the grid.
  const std::string d = cc::test::scratchDir("cli_filter_classes_hand") + "/";
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) pts.emplace_back(kX0 + 0.02 * i, kY0 + 0.02 * j, 100.0);
  for (int k = 0; k < 10; ++k) pts.emplace_back(kX0 + 0.1 * k, kY0 + 0.05 * k, 101.0 + 0.2 * k);
  for (int k = 0; k < 3; ++k) pts.emplace_back(kX0 - 1 - k, kY0, 99.0);
  cc::Map m = cc::mapFromOriginal(pts);
  m.classification.assign(2500, 2);
  m.classification.insert(m.classification.end(), 10, 5);
  m.classification.insert(m.classification.end(), 3, 7);
  cc::writeMap(m, d + "c.las");
  cc::writeMap(cc::mapFromOriginal(pts), d + "plain.ply");
  std::string out;
  ASSERT_EQ(runCli(d, "filter " + d + "c.las " + d + "a.laz --drop-classes 2,7", out), 0) << slurpFile(d + "err.txt");
  EXPECT_EQ(pointsIn(d + "a.laz"), 10u);
  EXPECT_NEAR(topZ(d + "a.laz"), 102.8, 1e-3);
  // Repeated, in the order given.
  ASSERT_EQ(runCli(d, "filter " + d + "c.las " + d + "b.las --drop-classes 7 --drop-classes 5", out), 0);
  EXPECT_EQ(pointsIn(d + "b.las"), 2500u);
  const std::string err = slurpFile(d + "err.txt");
  EXPECT_LT(err.find("drop classes 7: removed 3 of 2513"), err.find("drop classes 5: removed 10 of 2510")) << err;
  // A class nobody holds removes nothing.
  ASSERT_EQ(runCli(d, "filter " + d + "c.las " + d + "n.las --drop-classes 6", out), 0);
  EXPECT_EQ(pointsIn(d + "n.las"), 2513u);
  const std::string o = d + "out.las";
  struct Case {
    std::string args;
    int code;
  };
  for (const Case& c : {Case{d + "c.las --drop-classes 256", 1}, Case{d + "c.las --drop-classes 2.5", 1},
                        Case{d + "c.las --drop-classes -1", 1}, Case{d + "c.las --drop-classes ground", 1},
                        Case{d + "c.las --drop-classes 2,5,7", 3}, Case{d + "plain.ply --drop-classes 2", 2}}) {
    EXPECT_EQ(runCli(d, "filter " + c.args + " " + o, out), c.code) << c.args << ": " << slurpFile(d + "err.txt");
    EXPECT_FALSE(slurpFile(d + "err.txt").empty()) << c.args;
    EXPECT_FALSE(std::filesystem::exists(o)) << c.args;
  }
}

TEST(CliFilter, BadInputIsRefusedAndNothingIsWritten) {
  const std::string d = cc::test::scratchDir("cli_filter_bad") + "/";
  const std::string in = gridWithOutliers(d);
  std::string out;
  const std::string o = d + "out.las";
  struct Case {
    const char* args;
    int code;
  };
  for (const Case& c :
       {Case{"--outliers 5000,2", 1}, Case{"--outliers 20", 1}, Case{"--outliers none", 1}, Case{"--outliers 2.5,1", 1},
        Case{"--outliers 20,-1", 1}, Case{"--outliers 3,0x", 1}, Case{"--outliers 3x", 1},
        Case{"--outliers 3,-2x", 1}, Case{"--radius-outliers 0,3", 1}, Case{"--radius-outliers nan,3", 1},
        Case{"--voxel nan", 1}, Case{"--voxel 0", 1}, Case{"--crop 1,2,3", 1}, Case{"--crop 1,2,0,0", 1}, Case{"", 1},
        Case{"--crop 0,0,100,1,1,101", 3}, Case{"--radius-outliers 0.001,3", 3}}) {
    EXPECT_EQ(runCli(d, "filter " + in + " " + o + " " + c.args, out), c.code)
        << c.args << ": " << slurpFile(d + "err.txt");
    EXPECT_FALSE(slurpFile(d + "err.txt").empty()) << c.args;
    EXPECT_FALSE(std::filesystem::exists(o)) << c.args;
  }
  EXPECT_EQ(runCli(d, "filter " + d + "none.las " + o + " --voxel 0.1", out), 2);
}

}  // namespace

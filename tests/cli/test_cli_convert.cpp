// End-to-end: cropcloud-cli convert --voxel and --crop on a small lattice whose results are counted by hand.
#include <gtest/gtest.h>

#include "core/test_util.h"
#include "cropcloud/io.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;

// 20 x 20 points at x = 500000.05 + 0.1 i, y = 5000000.05 + 0.1 j, z = 100.05: the map's offset is
// (500000, 5000000, 100), so local x = 0.05 + 0.1 i and voxels (aligned to the local origin) can be counted.
std::string writeLattice(const std::string& dir) {
  std::vector<Eigen::Vector3d> pts;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) pts.emplace_back(500000.05 + 0.1 * i, 5000000.05 + 0.1 * j, 100.05);
  const std::string path = dir + "/lattice.las";
  cc::writeMap(cc::mapFromOriginal(pts), path);
  return path;
}

TEST(CliConvert, VoxelGridCountsAndCentroidsByHand) {
  const std::string dir = cc::test::scratchDir("cli_convert_voxel");
  const std::string in = writeLattice(dir);
  std::string out;
  ASSERT_EQ(runCli(dir, "convert " + in + " " + dir + "/v.las --voxel 0.2", out), 0) << slurpFile(dir + "/err.txt");
  // floor((0.05 + 0.1 i) / 0.2) = floor(0.25 + 0.5 i): i = 0,1 -> 0; 2,3 -> 1; ... -> 10 voxels per axis, each
  // holding a 2 x 2 block whose centroid is at local 0.1 + 0.2 c.
  const cc::Map v = cc::readMap(dir + "/v.las");
  ASSERT_EQ(v.size(), 100u);
  const cc::Bounds b = cc::originalBounds(v);
  EXPECT_NEAR(b.min.x(), 500000.1, 1e-3);
  EXPECT_NEAR(b.min.y(), 5000000.1, 1e-3);
  EXPECT_NEAR(b.max.x(), 500000.1 + 0.2 * 9, 1e-3);
  EXPECT_NEAR(b.max.y(), 5000000.1 + 0.2 * 9, 1e-3);
  EXPECT_NEAR(b.min.z(), 100.05, 1e-3);
  // Ordered x fastest: the second voxel is one step along x.
  EXPECT_NEAR(v.toOriginal(v.points[1]).x(), 500000.3, 1e-3);
  EXPECT_NEAR(v.toOriginal(v.points[1]).y(), 5000000.1, 1e-3);
  // 0.5 m voxels: floor(0.1 + 0.2 i) -> i 0..4 in voxel 0, ..., 4 voxels per axis of 5 points each.
  ASSERT_EQ(runCli(dir, "convert " + in + " " + dir + "/v5.las --voxel 0.5", out), 0);
  EXPECT_EQ(cc::readMap(dir + "/v5.las").size(), 16u);
}

TEST(CliConvert, CropKeepsTheBoxByHand) {
  const std::string dir = cc::test::scratchDir("cli_convert_crop");
  const std::string in = writeLattice(dir);
  std::string out;
  // x in [0.3, 0.97] keeps i = 3..9 (7 columns), y in [0.3, 0.77] keeps j = 3..7 (5 rows): 35 points.
  ASSERT_EQ(runCli(dir, "convert " + in + " " + dir + "/c.las --crop 500000.3 5000000.3 500000.97 5000000.77", out), 0)
      << slurpFile(dir + "/err.txt");
  const cc::Map c = cc::readMap(dir + "/c.las");
  ASSERT_EQ(c.size(), 35u);
  const cc::Bounds b = cc::originalBounds(c);
  EXPECT_NEAR(b.min.x(), 500000.35, 1e-3);
  EXPECT_NEAR(b.max.x(), 500000.95, 1e-3);
  EXPECT_NEAR(b.min.y(), 5000000.35, 1e-3);
  EXPECT_NEAR(b.max.y(), 5000000.75, 1e-3);
  // Crop then voxel: the 35 points in 0.2 m voxels, floor(0.25 + 0.5 i) for i 3..9 -> voxels 1..4 along x
  // (i = 3 | 4,5 | 6,7 | 8,9) and for j 3..7 -> voxels 1..3 along y (3 | 4,5 | 6,7): 4 x 3 = 12.
  ASSERT_EQ(runCli(dir, "convert " + in + " " + dir + "/cv.las --crop 500000.3 5000000.3 500000.97 5000000.77 "
                   "--voxel 0.2", out), 0);
  EXPECT_EQ(cc::readMap(dir + "/cv.las").size(), 12u);
}

TEST(CliConvert, BadCropAndVoxelAreUsageErrors) {
  const std::string dir = cc::test::scratchDir("cli_convert_bad");
  const std::string in = writeLattice(dir);
  std::string out;
  EXPECT_EQ(runCli(dir, "convert " + in + " " + dir + "/x.las --crop 500001 5000000 500000 5000001", out), 1);
  EXPECT_EQ(runCli(dir, "convert " + in + " " + dir + "/x.las --voxel -0.1", out), 1);
  EXPECT_EQ(runCli(dir, "convert " + in + " " + dir + "/x.las --crop 1 2 3", out), 1);
  EXPECT_EQ(runCli(dir, "convert " + dir + "/none.las " + dir + "/x.las --voxel 0.2", out), 2);
  // A crop box beside the lattice leaves nothing to down-sample: a clear input error, not an empty file.
  EXPECT_EQ(runCli(dir, "convert " + in + " " + dir + "/x.las --crop 400000 4000000 400001 4000001 --voxel 0.2", out),
            2);
}

}  // namespace

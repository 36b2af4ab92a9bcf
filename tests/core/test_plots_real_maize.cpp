// Plot detection on the field maize TLS scan of ../shared/data/real (one plot of three rows, 40 plants, no plot
// gaps): the folded canopy profile of the 12.9 m axis has its phase on a trough, where the half-maximum walk gave
// an extent of -6e12 m and every run ended in "no canopy point falls in a grid cell". Whatever grid the detector
// settles on, it must be made of real cells that hold the canopy.
#include <gtest/gtest.h>

#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/plots.h"
#include "test_util.h"

using namespace cc;

TEST(PlotsRealMaize, DetectionGivesCellsOfPositiveSize) {
  CC_REQUIRE_SHARED(real, "real");
  const Map map = readMap(real + "/maize-field-tls/pointcnn_test.txt");
  const GroundModel ground = fitGroundByName(map, allIndices(map), "local");
  for (const auto& [rows, cols] : {std::pair{0, 0}, std::pair{1, 3}}) {
    PlotDetectParams p;
    p.rows = rows, p.cols = cols;
    PlotDetection d;
    ASSERT_NO_THROW(d = detectPlots(map, ground, p)) << rows << " x " << cols;
    EXPECT_GT(d.grid.plotLengthM, 0.05);
    EXPECT_GT(d.grid.plotWidthM, 0.05);
    EXPECT_LT(d.grid.plotLengthM, 20);  // the scan is 4.2 x 12.9 m
    EXPECT_LT(d.grid.plotWidthM, 20);
    if (rows > 0) EXPECT_EQ(d.grid.rows * d.grid.cols, 3);
  }
}

// detectStemPeaks on hand-built clouds: dense stem cores become plants at their centres, thin leaves and a small
// fragment do not, UTM-sized coordinates survive, bad parameters are usage errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cropcloud/cluster.h"
#include "cropcloud/error.h"

using namespace cc;

namespace {

const Eigen::Vector3d kOrigin(500000.0, 5000000.0, 100.0);

// A stem: 40 points on a 6 mm ring around (x, y), rising 10 cm; a leaf: 8 points from 3.5 to 7 cm towards +y.
void addPlant(std::vector<Eigen::Vector3d>& pts, double x, double y) {
  for (int k = 0; k < 40; ++k) {
    const double a = 2 * M_PI * k / 40;
    pts.push_back(kOrigin + Eigen::Vector3d(x + 0.006 * std::cos(a), y + 0.006 * std::sin(a), 0.0025 * k));
  }
  for (int k = 0; k < 8; ++k) pts.push_back(kOrigin + Eigen::Vector3d(x, y + 0.035 + 0.005 * k, 0.08));
}

}  // namespace

TEST(ClusterStemPeaks, FindsStemsIgnoresLeavesAndFragments) {
  std::vector<Eigen::Vector3d> pts;
  addPlant(pts, 0.0, 0.0);
  addPlant(pts, 0.15, 0.0);
  for (int k = 0; k < 6; ++k) pts.push_back(kOrigin + Eigen::Vector3d(0.40 + 0.001 * k, 0.20, 0.05));  // fragment
  const Map m = mapFromOriginal(pts);
  StemPeakParams p;
  p.plantingDistanceM = 0.15;
  const StemPeaks r = detectStemPeaks(m, allIndices(m), p);
  ASSERT_EQ(r.positions.size(), 2u);
  EXPECT_EQ(r.rejectedWeak, 1u);
  std::vector<double> xs = {r.positions[0].x() - kOrigin.x(), r.positions[1].x() - kOrigin.x()};
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(xs[0], 0.0, 0.005);
  EXPECT_NEAR(xs[1], 0.15, 0.005);
  for (const auto& q : r.positions) EXPECT_NEAR(q.y() - kOrigin.y(), 0.0, 0.005);
  // Each plant keeps its own 48 points (stem and leaf); the fragment belongs to none.
  ASSERT_EQ(r.members.size(), 2u);
  EXPECT_EQ(r.members[0].size(), 48u);
  EXPECT_EQ(r.members[1].size(), 48u);
}

TEST(ClusterStemPeaks, RejectsBadParameters) {
  std::vector<Eigen::Vector3d> pts;
  addPlant(pts, 0.0, 0.0);
  const Map m = mapFromOriginal(pts);
  StemPeakParams p;
  p.plantingDistanceM = 0;
  EXPECT_THROW(detectStemPeaks(m, allIndices(m), p), Error);
  p = {};
  p.suppressFraction = 1.5;
  EXPECT_THROW(detectStemPeaks(m, allIndices(m), p), Error);
  p = {};
  p.coreRadiusM = std::nan("");
  EXPECT_THROW(detectStemPeaks(m, allIndices(m), p), Error);
  EXPECT_THROW(detectStemPeaks(m, Indices{}, StemPeakParams{}), Error);
}

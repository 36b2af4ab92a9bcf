// The LAS grid of written maps (issue 14): a fixed 1 mm kept 2,821 of the 338,450 distinct points of a seedling
// scanned at 0.1 mm. A source LAS keeps its own scale and offset through a subset; other maps get a scale that
// merges no distinct point and keeps 1 % of the median spacing; the int32 range bounds it. Truths: the points and
// grids built here.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/units.h"

namespace cc {
namespace {

// 300,000 points on a 15 mm-radius sphere (a seedling's head) and a 2 mm stem: about 0.1 mm apart, in metres.
std::vector<Eigen::Vector3d> seedling(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d at(431234.567, 5412345.678, 212.345);
  for (int i = 0; i < 300000; ++i) {
    if (i % 10 == 0) {
      const double a = 2 * M_PI * u(rng);
      pts.push_back(at + Eigen::Vector3d(0.001 * std::cos(a), 0.001 * std::sin(a), 0.06 * u(rng)));
    } else {
      pts.push_back(at + Eigen::Vector3d(0, 0, 0.075) + 0.015 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
    }
  }
  return pts;
}

size_t distinctOriginal(const Map& m) {
  std::set<std::tuple<double, double, double>> s;
  for (const auto& p : m.points) {
    const Eigen::Vector3d o = m.toOriginal(p);
    // Compared on a 1 nm grid: the float noise of re-reading is far below it, any real merge far above.
    s.insert({std::round(o.x() * 1e9), std::round(o.y() * 1e9), std::round(o.z() * 1e9)});
  }
  return s.size();
}

TEST(LasScale, ASubMillimetreScanKeepsItsDistinctPoints) {
  const Map m = mapFromOriginal(seedling(11));
  const size_t distinct = distinctOriginal(m);
  ASSERT_GT(distinct, 299000u);
  const std::string dir = test::scratchDir("las_scale_seedling");
  const LasQuantization q = writeLas(m, dir + "/s.las");
  EXPECT_EQ(q.origin, LasQuantization::Origin::Chosen);
  EXPECT_LT(q.scale.x(), 1e-5);
  EXPECT_EQ(q.mergedPoints, 0u);
  EXPECT_TRUE(q.note.empty()) << q.note;
  const Map r = readLas(dir + "/s.las");
  ASSERT_EQ(r.size(), m.size());
  EXPECT_GE(double(distinctOriginal(r)), 0.999 * double(distinct));
  // The error stays below 1 % of the median spacing, measured here from the written points against the input.
  const double spacing = medianPointSpacing(m);
  EXPECT_GT(spacing, 2e-5);
  EXPECT_LT(spacing, 2e-4);
  double worst = 0;
  for (size_t i = 0; i < m.size(); ++i)
    worst = std::max(worst, (r.toOriginal(r.points[i]) - m.toOriginal(m.points[i])).norm());
  EXPECT_LT(worst, 0.01 * spacing);
  // What the old fixed 1 mm grid did to the same scan (the bug): most points merged.
  WriteOptions mm;
  mm.lasScale = 0.001;
  writeLas(m, dir + "/mm.las", mm);
  EXPECT_LT(double(distinctOriginal(readLas(dir + "/mm.las"))), 0.1 * double(distinct));
}

TEST(LasScale, ASourceGridSurvivesASubsetAndAnotherWrite) {
  // A source LAS on an unusual grid: quarter-millimetre x/y, 0.1 mm z, offsets with fractions.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> ix(0, 400000), iz(0, 200000);
  const Eigen::Vector3d scale(0.00025, 0.00025, 0.0001), offset(500000.5, 5000000.125, 99.75);
  std::vector<Eigen::Vector3d> pts;
  std::vector<Eigen::Vector3i> ints;
  for (int i = 0; i < 5000; ++i) {
    ints.emplace_back(ix(rng), ix(rng), iz(rng));
    pts.push_back(offset + ints.back().cast<double>().cwiseProduct(scale));
  }
  Map m = mapFromOriginal(pts);
  m.lasScale = scale;
  m.lasOffset = offset;
  const std::string dir = test::scratchDir("las_scale_source");
  EXPECT_EQ(writeLas(m, dir + "/a.las").origin, LasQuantization::Origin::Source);
  const Map a = readLas(dir + "/a.las");
  EXPECT_EQ(a.lasScale, scale);
  EXPECT_EQ(a.lasOffset, offset);
  Indices half;
  for (uint32_t i = 0; i < a.size(); i += 2) half.push_back(i);
  const Map sub = a.subset(half);
  const LasQuantization q = writeLas(sub, dir + "/b.las");
  EXPECT_EQ(q.origin, LasQuantization::Origin::Source);
  const Map b = readLas(dir + "/b.las");
  EXPECT_EQ(b.lasScale, scale);
  EXPECT_EQ(b.lasOffset, offset);
  ASSERT_EQ(b.size(), half.size());
  // The same integers on the same grid (the local floats carry a few um of noise, far below half a step).
  for (size_t k = 0; k < half.size(); ++k) {
    const Eigen::Vector3d steps = (b.toOriginal(b.points[k]) - offset).cwiseQuotient(scale);
    ASSERT_EQ(Eigen::Vector3i(steps.array().round().cast<int>()), ints[half[k]]) << "point " << half[k];
    ASSERT_LT((steps - steps.array().round().matrix()).cwiseAbs().maxCoeff(), 0.05) << "point " << half[k];
  }
}

TEST(LasScale, CoarseMapsGetOneMillimetreAndCloseTwinsAreKeptApart) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 100; ++i) pts.push_back({10.0 * i, 5.0 * (i % 7), 0.5 * (i % 3)});
  const Map coarse = mapFromOriginal(pts);
  const LasQuantization q = lasQuantizationFor(coarse);
  EXPECT_DOUBLE_EQ(q.scale.x(), 0.001);  // never coarser than 1 mm, however sparse
  // Two points 0.03 mm apart in a sparse map: the scale goes finer until they stay two.
  pts.push_back(pts[3] + Eigen::Vector3d(0.00003, 0.00002, 0));
  const Map twins = mapFromOriginal(pts);
  const LasQuantization t = lasQuantizationFor(twins);
  EXPECT_LE(t.scale.x(), 0.00005);  // 0.1 mm steps would still hold both in one cell
  EXPECT_EQ(t.mergedPoints, 0u);
  const std::string path = test::scratchDir("las_scale_twins") + "/t.las";
  writeLas(twins, path);
  EXPECT_EQ(distinctOriginal(readLas(path)), pts.size());
}

TEST(LasScale, TheInt32RangeBoundsTheScaleAndSaysWhatItCosts) {
  // 1,500 km of extent: the int32 integers allow about 0.7 mm steps, so twins 0.1 mm apart must merge.
  std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {0.0001, 0, 0}, {1500000, 0, 0}, {700000, 0, 0}};
  const Map m = mapFromOriginal(pts);
  const LasQuantization q = lasQuantizationFor(m);
  EXPECT_GE(q.scale.x(), 1500000 / 2147483647.0);
  EXPECT_LE(q.scale.x(), 0.001);
  EXPECT_EQ(q.mergedPoints, 1u);
  EXPECT_FALSE(q.note.empty());
  // Past 2^31 mm the map cannot be written at all: refused, as before.
  const Map far = mapFromOriginal({{0, 0, 0}, {3.0e6, 0, 0}});
  EXPECT_EQ(test::errorKindOf([&] { writeLas(far, test::scratchDir("las_scale_far") + "/f.las"); }),
            ErrorKind::Processing);
}

TEST(LasScale, ARequestedScaleIsUsedAsGiven) {
  const Map m = mapFromOriginal(seedling(2));
  WriteOptions o;
  o.lasScale = 0.0005;
  const LasQuantization q = lasQuantizationFor(m, o);
  EXPECT_EQ(q.origin, LasQuantization::Origin::Requested);
  EXPECT_DOUBLE_EQ(q.scale.z(), 0.0005);
  EXPECT_EQ(describeLasScale(q), "0.0005 m");
}

}  // namespace
}  // namespace cc

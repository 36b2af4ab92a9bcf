// Seed 000's pasture growth on the synthetic pasture at weeks 1-4: growth per percentile against the generator's
// truth (the p99 of the sward's noiseless heights above the soil, week by week), and the errors a user can hit.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/synth.h"

using namespace cc;

namespace {
ErrorKind kindOf(const std::function<void()>& f) { return test::errorKindOf(f); }

Region swardRegion(const PastureScene& s) {
  Region r;
  r.id = "sward";
  r.polygons.push_back({Ring(s.region.begin(), s.region.end()), {}});
  return r;
}

PastureScene week(int w) {
  PastureParams p;
  p.week = w;
  return makePasture(p);
}

struct Weeks {
  std::vector<PastureScene> scenes;
  GrowthTable table;
};

const Weeks& fourWeeks() {
  static const Weeks w = [] {
    Weeks out;
    std::vector<DateHeights> perDate;
    for (int k = 1; k <= 4; ++k) {
      out.scenes.push_back(week(k));
      perDate.push_back(pastureHeightsOnMap(out.scenes.back().map, {swardRegion(out.scenes.back())}, {},
                                            "week" + std::to_string(k)));
    }
    const PastureGrowthParams defaults;
    out.table = assembleGrowth({"sward"}, growthStatisticNames(defaults.percentiles),
                               {"week1", "week2", "week3", "week4"},
                               {"2024-05-15", "2024-05-22", "2024-05-29", "2024-06-05"}, perDate);
    return out;
  }();
  return w;
}
}  // namespace

TEST(GrowthPasture, StatisticNamesFollowTheSeedsTable) {
  EXPECT_EQ(growthStatisticNames({50, 75, 90, 95, 97.5, 99, 99.5}),
            (std::vector<std::string>{"max", "mean", "p50", "p75", "p90", "p95", "p97_5", "p99", "p99_5"}));
}

TEST(GrowthPasture, P99GrowthWithinOneCentimetreOfTruth) {
  const Weeks& w = fourWeeks();
  const size_t p99 = w.table.statisticIndex("p99");
  EXPECT_TRUE(std::isnan(w.table.growth(0, 0, p99)));
  double worst = 0;
  for (size_t d = 1; d < 4; ++d) {
    const double truth = w.scenes[d].p99HeightM - w.scenes[d - 1].p99HeightM;
    const double err = w.table.growth(d, 0, p99) - truth;
    EXPECT_NEAR(err, 0, 0.01) << "weeks " << d << "-" << d + 1 << ": truth " << truth;
    worst = std::max(worst, std::abs(err));
  }
  std::cout << "[ pasture  ] worst p99 growth error " << worst * 100 << " cm\n";
}

TEST(GrowthPasture, MeanGrowthMatchesTheGeneratorsWeeklyStep) {
  const Weeks& w = fourWeeks();
  const size_t mean = w.table.statisticIndex("mean");
  for (size_t d = 1; d < 4; ++d) {
    const double truth = w.scenes[d].meanHeightM - w.scenes[d - 1].meanHeightM;
    EXPECT_NEAR(w.table.growth(d, 0, mean), truth, 0.005) << "weeks " << d << "-" << d + 1;
  }
}

TEST(GrowthPasture, PerimeterPlaneFollowsTheTiltedSoil) {
  const Weeks& w = fourWeeks();
  for (int d = 0; d < 4; ++d) {
    const auto& s = w.scenes[d];
    const GroundModel g = pastureHeightsOnMap(s.map, {swardRegion(s)}, {}, "m").grounds.at(0);
    // The band's grass stands 0-2 cm: the plane lies ~1 cm above the soil, parallel to it.
    EXPECT_NEAR(std::acos(g.normal.dot(s.groundPlane.head<3>())) * 180 / M_PI, 0, 0.05);
    const Eigen::Vector3f centre = s.map.toLocal({s.region[0].x() + 4.5, s.region[0].y() + 4.5, 0});
    const Eigen::Vector3d c(centre.x(), centre.y(), 0);
    const double soilZ = -(s.groundPlane.head<2>().dot(c.head<2>()) + s.groundPlane[3]) / s.groundPlane[2];
    EXPECT_NEAR(g.groundZAt(c.x(), c.y()) - soilZ, 0.01, 0.004);
  }
}

TEST(GrowthPasture, RegionOutsideTheMapIsAnInputError) {
  const PastureScene& s = fourWeeks().scenes[0];
  Region far = swardRegion(s);
  for (auto& v : far.polygons[0].outer) v.x() += 1000;
  EXPECT_EQ(kindOf([&] { pastureHeightsOnMap(s.map, {far}, {}, "w1.las"); }), ErrorKind::Input);
  try {
    pastureHeightsOnMap(s.map, {far}, {}, "w1.las");
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "w1.las");
    EXPECT_NE(e.problem().find("outside the map"), std::string::npos) << e.problem();
  }
}

TEST(GrowthPasture, EmptyRegionOrBandIsAnInputError) {
  const PastureScene& s = fourWeeks().scenes[0];
  const Region sward = swardRegion(s);
  Indices inside, band;
  for (uint32_t i = 0; i < s.map.size(); ++i) {
    const Eigen::Vector3d p = s.map.toOriginal(s.map.points[i]);
    (pointInPolygon(sward.polygons[0], p.x(), p.y()) ? inside : band).push_back(i);
  }
  // The sward without its perimeter: no band point to fit the plane to.
  EXPECT_EQ(kindOf([&] { pastureHeightsOnMap(s.map.subset(inside), {sward}, {}, "noband"); }), ErrorKind::Input);
  // The perimeter without its sward: nothing to measure inside the region.
  EXPECT_EQ(kindOf([&] { pastureHeightsOnMap(s.map.subset(band), {sward}, {}, "nosward"); }), ErrorKind::Input);
  PastureGrowthParams zero;
  zero.perimeterWidthM = 0;
  EXPECT_EQ(kindOf([&] { pastureHeightsOnMap(s.map, {sward}, zero, "m"); }), ErrorKind::Usage);
  Region two = sward;
  two.polygons.push_back(sward.polygons[0]);
  EXPECT_EQ(kindOf([&] { pastureHeightsOnMap(s.map, {two}, {}, "m"); }), ErrorKind::Usage);
}

TEST(GrowthPasture, DatesAndMapCountsAreChecked) {
  EXPECT_EQ(kindOf([] { validateGrowthDates({"a.las"}, {"2024-05-15"}); }), ErrorKind::Usage);
  EXPECT_EQ(kindOf([] { validateGrowthDates({"a.las", "b.las"}, {"2024-05-15"}); }), ErrorKind::Usage);
  EXPECT_EQ(kindOf([] { validateGrowthDates({"a.las", "b.las"}, {"2024-05-15", "2024-15-05"}); }), ErrorKind::Usage);
  EXPECT_EQ(kindOf([] { validateGrowthDates({"a.las", "b.las"}, {"2024-05-29", "2024-05-15"}); }), ErrorKind::Usage);
  EXPECT_EQ(validateGrowthDates({"a", "b", "c"}, {"2024-5-15", "2024-05-15", "2024-06-01"}),
            (std::vector<std::string>{"2024-05-15", "2024-05-15", "2024-06-01"}));
}

TEST(GrowthPasture, LongCsvHasOneRowPerRegionMapAndStatistic) {
  const GrowthTable& t = fourWeeks().table;
  const std::string csv = growthTableCsv(t);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "region_id,map,date,statistic,height,growth");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 9);
  EXPECT_NE(csv.find("\nsward,week1,2024-05-15,max,"), std::string::npos);
  EXPECT_NE(csv.find("\nsward,week1,2024-05-15,p99,"), std::string::npos);
  const size_t first = csv.find("\nsward,week1,2024-05-15,p99_5,");
  const std::string line = csv.substr(first + 1, csv.find('\n', first + 1) - first - 1);
  EXPECT_EQ(line.back(), ',') << line;  // growth is empty on the first date
}

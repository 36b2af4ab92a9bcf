// The project's dated maps and growth region: saved additively (old files load unchanged), checked on read, and
// turned into the growth requests `run` and the desktop app share.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/project.h"
#include "test_util.h"

using namespace cc;

TEST(GrowthProject, DatesAndRegionRoundTrip) {
  Project p;
  p.mapPaths = {"/data/w1.las", "/data/w2.las", "/data/w3.las"};
  p.mapDates = {"2024-05-15", "", "2024-06-05"};
  p.growthRegion = {{500001.5, 5000001.5}, {500010.644, 5000001.5}, {500010.644, 5000010.644}};
  const Project q = projectFromJson(projectToJson(p), "t");
  EXPECT_EQ(q.mapDates, p.mapDates);
  ASSERT_EQ(q.growthRegion.size(), 3u);
  EXPECT_EQ(q.growthRegion[1], p.growthRegion[1]);  // full precision: UTM millimetres survive
}

TEST(GrowthProject, FilesWithoutTheKeysLoadAsBefore) {
  const Project q = projectFromJson(R"({"schema_version": 1, "maps": ["/a.las", "/b.las"]})", "old.cropcloud");
  EXPECT_TRUE(q.mapDates.empty());
  EXPECT_TRUE(q.growthRegion.empty());
  EXPECT_TRUE(projectGrowthSubjects(q).empty());
  Project none;
  none.mapPaths = {"/a.las"};
  EXPECT_EQ(projectToJson(none).find("map_dates"), std::string::npos);  // nothing new written when unused
}

TEST(GrowthProject, BadDatesInTheFileAreInputErrors) {
  for (const char* bad : {R"({"schema_version":1,"maps":["/a.las"],"map_dates":["2024-02-30"]})",
                          R"({"schema_version":1,"maps":["/a.las"],"map_dates":["2024-05-15","2024-05-22"]})",
                          R"({"schema_version":1,"maps":["/a.las"],"map_dates":[20240515]})",
                          R"({"schema_version":1,"maps":["/a.las"],"growth_region":[[0,0],[1,1]]})"})
    test::expectProjectRejected(bad);
  // A short list is padded: maps added later have no date yet.
  const Project q = projectFromJson(R"({"schema_version":1,"maps":["/a.las","/b.las"],"map_dates":["2024-05-15"]})", "p");
  EXPECT_EQ(q.mapDates, (std::vector<std::string>{"2024-05-15", ""}));
}

TEST(GrowthProject, SubjectsNeedEveryMapDated) {
  Project p;
  p.mapPaths = {"/a.las", "/b.las"};
  p.growthRegion = {{0, 0}, {1, 0}, {1, 1}};
  p.trees.push_back({});
  EXPECT_TRUE(projectGrowthSubjects(p).empty());
  p.mapDates = {"2024-05-15", ""};
  EXPECT_TRUE(projectGrowthSubjects(p).empty());
  p.mapDates = {"2024-05-15", "2024-05-22"};
  EXPECT_EQ(projectGrowthSubjects(p), (std::vector<GrowthSubject>{GrowthSubject::Region, GrowthSubject::Trees}));
  p.parameters["growth_perimeter_width_m"] = 2.0;
  const GrowthRequest r = projectGrowthRequest(p, GrowthSubject::Region, {"/x/a.las", "/x/b.las"});
  EXPECT_EQ(r.pasture.perimeterWidthM, 2.0);
  EXPECT_EQ(r.mapNames, p.mapPaths);
  EXPECT_EQ(r.mapPaths[0], "/x/a.las");
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].polygons[0].outer.size(), 3u);
  EXPECT_TRUE(r.trees.empty());
}

TEST(GrowthProject, HandHeightsRoundTripWithGaps) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Project p;
  p.mapPaths = {"/w1.las", "/w2.las", "/w3.las"};
  p.mapHandHeightsM = {0.48, nan, 0.7411};
  const std::string text = projectToJson(p);
  EXPECT_NE(text.find("null"), std::string::npos);  // JSON has no NaN: a gap is written as null
  const Project q = projectFromJson(text, "t");
  ASSERT_EQ(q.mapHandHeightsM.size(), 3u);
  EXPECT_EQ(q.mapHandHeightsM[0], 0.48);
  EXPECT_TRUE(std::isnan(q.mapHandHeightsM[1]));
  EXPECT_EQ(q.mapHandHeightsM[2], 0.7411);
  EXPECT_TRUE(projectHandHeights(q).empty());  // one map lacks its hand measurement

  // Older files have no key; a project whose every cell is empty writes none.
  EXPECT_TRUE(projectFromJson(R"({"schema_version":1,"maps":["/a.las","/b.las"]})", "old").mapHandHeightsM.empty());
  p.mapHandHeightsM = {nan, nan, nan};
  EXPECT_EQ(projectToJson(p).find("map_hand_heights_m"), std::string::npos);
  // A short list is padded with gaps, like map_dates.
  const Project s = projectFromJson(R"({"schema_version":1,"maps":["/a.las","/b.las"],"map_hand_heights_m":[0.5]})", "p");
  ASSERT_EQ(s.mapHandHeightsM.size(), 2u);
  EXPECT_TRUE(std::isnan(s.mapHandHeightsM[1]));
  p.mapHandHeightsM = {0.48, 0.6817, 0.7411};
  EXPECT_EQ(projectHandHeights(projectFromJson(projectToJson(p), "t")), p.mapHandHeightsM);
}

TEST(GrowthProject, BadHandHeightsInTheFileAreInputErrors) {
  for (const char* bad : {R"({"schema_version":1,"maps":["/a.las"],"map_hand_heights_m":[0.5,0.6]})",
                          R"({"schema_version":1,"maps":["/a.las"],"map_hand_heights_m":["0.5"]})",
                          R"({"schema_version":1,"maps":["/a.las"],"map_hand_heights_m":[-0.1]})",
                          R"({"schema_version":1,"maps":["/a.las"],"map_hand_heights_m":0.5})"})
    test::expectProjectRejected(bad);
}

TEST(GrowthProject, EveryRegionIsComparedInOrder) {
  // Two regions, two dates, statistics max and mean; growth by hand: region a max 0.30 -> 0.50 (+0.20), mean
  // 0.10 -> 0.25 (+0.15); region b max 0.40 -> 0.46 (+0.06). Hand heights 0.20 -> 0.40 (+0.20).
  DateHeights d0, d1;
  d0.counts = d1.counts = {10, 10};
  d0.values = {{0.30, 0.10}, {0.40, 0.20}};
  d1.values = {{0.50, 0.25}, {0.46, 0.22}};
  const GrowthTable t = assembleGrowth({"a", "b"}, {"max", "mean"}, {"m1", "m2"}, {"2024-05-15", "2024-05-22"},
                                       {d0, d1});
  const std::vector<HandComparison> c = compareAllWithHand(t, {0.20, 0.40});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].regionId, "a");
  EXPECT_EQ(c[0].statistic, "max");
  EXPECT_EQ(c[1].statistic, "mean");
  EXPECT_EQ(c[2].regionId, "b");
  EXPECT_NEAR(c[0].percentDifference[0], 0.0, 1e-9);                            // 0.20 vs 0.20
  EXPECT_NEAR(c[1].percentDifference[0], 100.0 * 0.05 / 0.175, 1e-9);           // 0.15 vs 0.20
  EXPECT_NEAR(c[2].percentDifference[0], 100.0 * 0.14 / 0.13, 1e-9);            // 0.06 vs 0.20
  EXPECT_NEAR(c[2].meanAbsPercentDifference, 100.0 * 0.14 / 0.13, 1e-9);
}

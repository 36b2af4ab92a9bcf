// The project's dated maps and growth region: saved additively (old files load unchanged), checked on read, and
// turned into the growth requests `run` and the desktop app share.
#include <gtest/gtest.h>

#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/project.h"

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
                          R"({"schema_version":1,"maps":["/a.las"],"growth_region":[[0,0],[1,1]]})"}) {
    try {
      projectFromJson(bad, "p.cropcloud");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input) << bad;
      EXPECT_EQ(e.file(), "p.cropcloud");
    }
  }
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

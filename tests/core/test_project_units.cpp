// The project's map units (schema 2, issue 14): kept and read back, written only when set (so a project without
// them stays schema 1 for older readers), refused when malformed; numbers a project cannot hold (an overflow past
// a double, a count past an int) are bad input naming the file, not a crash.
#include <gtest/gtest.h>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/project.h"

namespace cc {
namespace {

TEST(ProjectUnits, MapUnitsRoundTripAndRaiseTheSchemaOnlyWhenSet) {
  Project p;
  p.mapPaths = {"a.ply", "b.ply"};
  const std::string plain = projectToJson(p);
  EXPECT_NE(plain.find("\"schema_version\": 1"), std::string::npos);
  EXPECT_EQ(plain.find("map_units"), std::string::npos);
  p.mapUnits = {"mm", ""};
  const std::string text = projectToJson(p);
  EXPECT_NE(text.find("\"schema_version\": 2"), std::string::npos);
  const Project back = projectFromJson(text, "p.cropcloud");
  EXPECT_EQ(back.mapUnits, (std::vector<std::string>{"mm", ""}));
  // An old project (schema 1, no units) opens with none.
  EXPECT_TRUE(projectFromJson("{\"schema_version\": 1, \"maps\": [\"a.las\"]}", "old.cropcloud").mapUnits.empty());
  // A short list is padded with "none" for the other maps.
  const Project shortList =
      projectFromJson("{\"schema_version\": 2, \"maps\": [\"a\", \"b\"], \"map_units\": [\"cm\"]}", "s.cropcloud");
  EXPECT_EQ(shortList.mapUnits, (std::vector<std::string>{"cm", ""}));
}

TEST(ProjectUnits, MalformedUnitsAreRefused) {
  test::expectProjectRejected("{\"schema_version\": 2, \"maps\": [\"a\"], \"map_units\": [\"inch\"]}");
  test::expectProjectRejected("{\"schema_version\": 2, \"maps\": [\"a\"], \"map_units\": [\"mm\", \"mm\"]}");
  test::expectProjectRejected("{\"schema_version\": 2, \"maps\": [\"a\"], \"map_units\": [3]}");
  test::expectProjectRejected("{\"schema_version\": 4, \"maps\": [\"a\"]}");
}

TEST(ProjectUnits, NumbersThatOverflowAreBadInput) {
  // Past a double: nlohmann throws out_of_range, which used to escape as a processing failure (exit 3).
  test::expectProjectRejected("{\"schema_version\": 1, \"maps\": [], \"active_furrow\": 1e999}");
  test::expectProjectRejected("{\"schema_version\": 1, \"maps\": [], \"offset\": [1e400, 0, 0]}");
  // Past an int, or past what an unsigned holds.
  test::expectProjectRejected("{\"schema_version\": 1, \"maps\": [], \"active_furrow\": 1e300}");
  test::expectProjectRejected("{\"schema_version\": 4294967297, \"maps\": []}");
  test::expectProjectRejected(
      "{\"schema_version\": 1, \"maps\": [], \"trees\": [{\"furrow\": 1e12, \"centre\": [0, 0], \"radius_m\": 1}]}");
  test::expectProjectRejected(
      "{\"schema_version\": 1, \"maps\": [], \"selections\": [{\"name\": \"A\", \"polygon\": [[0,0],[1,0],[1,1]], "
      "\"routine\": {\"clustering\": \"kmeans\", \"k\": 1e15}}]}");
}

}  // namespace
}  // namespace cc

// Dates of growth maps (ISO text, LAS header day/year) and seed 000's percent difference (tables 4.4 -> 4.5).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/io.h"
#include "test_util.h"

using namespace cc;

namespace {
ErrorKind kindOf(const std::function<void()>& f) { return test::errorKindOf(f); }

// A one-point LAS file whose header's creation day/year (bytes 90-93) are overwritten.
std::string lasWithDate(const std::string& dir, const std::string& name, uint16_t day, uint16_t year) {
  const std::string path = dir + "/" + name;
  writeMap(mapFromOriginal({{500000.0, 5000000.0, 100.0}, {500001.0, 5000001.0, 101.0}}), path);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(90);
  f.write(reinterpret_cast<const char*>(&day), 2);
  f.write(reinterpret_cast<const char*>(&year), 2);
  return path;
}
}  // namespace

TEST(GrowthDates, IsoDatesAreNormalised) {
  EXPECT_EQ(parseIsoDate("2024-05-15"), "2024-05-15");
  EXPECT_EQ(parseIsoDate("2024-5-9"), "2024-05-09");
  EXPECT_EQ(parseIsoDate(" 2024-06-12T10:30:00Z "), "2024-06-12");
  EXPECT_EQ(parseIsoDate("2024-02-29"), "2024-02-29");
}

TEST(GrowthDates, NonDatesAreUsageErrors) {
  for (const char* bad : {"", "15/05/2024", "2024-13-01", "2023-02-29", "2024-04-31", "2024-05", "24-05-15",
                          "2024-05-15x", "May 15th", "2024-0a-01"})
    EXPECT_EQ(kindOf([&] { parseIsoDate(bad); }), ErrorKind::Usage) << bad;
}

TEST(GrowthDates, DaysSinceEpochMatchCalendarArithmetic) {
  // Reference values from Python's datetime (date - date(1970, 1, 1)).days.
  EXPECT_EQ(daysSinceEpoch("1970-01-01"), 0);
  EXPECT_EQ(daysSinceEpoch("2000-03-01"), 11017);
  EXPECT_EQ(daysSinceEpoch("2024-05-15"), 19858);
  EXPECT_EQ(daysSinceEpoch("2024-05-29") - daysSinceEpoch("2024-05-15"), 14);
}

TEST(GrowthDates, LasHeaderDayAndYearGiveTheDate) {
  const std::string dir = test::scratchDir("growth_dates");
  EXPECT_EQ(lasCreationDate(lasWithDate(dir, "a.las", 136, 2024)), "2024-05-15");  // 2024 is a leap year
  EXPECT_EQ(lasCreationDate(lasWithDate(dir, "b.las", 365, 2023)), "2023-12-31");
  EXPECT_EQ(lasCreationDate(lasWithDate(dir, "c.las", 1, 2021)), "2021-01-01");
  EXPECT_EQ(lasCreationDate(lasWithDate(dir, "unset.las", 0, 0)), "");
  EXPECT_EQ(kindOf([&] { lasCreationDate(lasWithDate(dir, "bad.las", 366, 2023)); }), ErrorKind::Input);
  const std::string pcd = dir + "/a.pcd";
  writeMap(mapFromOriginal({{1.0, 2.0, 3.0}}), pcd);
  EXPECT_EQ(lasCreationDate(pcd), "");
  EXPECT_EQ(kindOf([&] { lasCreationDate(dir + "/missing.las"); }), ErrorKind::Input);
}

TEST(GrowthDates, PercentDifferenceReproducesSeedTable45) {
  // Seed 000 table 4.4 (growth, cm: hand then estimate) -> table 4.5 (%); the seed computed from unrounded values.
  EXPECT_NEAR(percentDifference(6.72, 20.17), 100.04, 0.1);   // 50th, week 1-2
  EXPECT_NEAR(percentDifference(1.49, 5.94), 119.76, 0.1);    // 50th, week 2-3
  EXPECT_NEAR(percentDifference(-2.58, -5.07), -65.11, 0.1);  // 50th, week 3-4: negative like the table
  EXPECT_NEAR(percentDifference(20.80, 20.17), 3.10, 0.1);    // 99th, week 1-2
  EXPECT_NEAR(percentDifference(13.34, 20.17), 40.72, 0.1);   // 90th, week 1-2
  EXPECT_TRUE(std::isnan(percentDifference(1.0, -1.0)));
}

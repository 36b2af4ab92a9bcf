// The growth table: heights per date assembled, consecutive differences, the long CSV and seed 000's comparison
// with hand measurements.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cropcloud/csv_format.h"
#include "cropcloud/error.h"
#include "cropcloud/growth.h"

namespace cc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string cell(double v, int decimals = 4) { return csvNumber(v, decimals); }

}  // namespace

double GrowthTable::growth(size_t date, size_t region, size_t stat) const {
  if (date == 0) return kNaN;
  return heights[date][region][stat] - heights[date - 1][region][stat];  // NaN propagates
}

size_t GrowthTable::statisticIndex(const std::string& name) const {
  for (size_t s = 0; s < statistics.size(); ++s)
    if (statistics[s] == name) return s;
  throwUsage("statistic", "the growth table has no statistic '" + name + "'");
}

std::vector<std::string> validateGrowthDates(const std::vector<std::string>& maps,
                                             const std::vector<std::string>& dates) {
  if (maps.size() < 2)
    throwUsage("MAPS", "growth needs at least two maps of the field (" + std::to_string(maps.size()) + " given)",
               "give the maps of every flight, in date order");
  if (dates.size() != maps.size())
    throwUsage("--dates", std::to_string(dates.size()) + " dates for " + std::to_string(maps.size()) + " maps",
               "give one date per map, in the maps' order");
  std::vector<std::string> out;
  for (size_t k = 0; k < dates.size(); ++k) {
    out.push_back(parseIsoDate(dates[k], "--dates (map " + maps[k] + ")"));
    if (k > 0 && out[k] < out[k - 1])
      throwUsage("--dates", "map " + maps[k] + " (" + out[k] + ") is dated before the map before it, " +
                                maps[k - 1] + " (" + out[k - 1] + ")",
                 "give the maps in date order: growth is measured between consecutive maps");
  }
  return out;
}

GrowthTable assembleGrowth(const std::vector<std::string>& regionIds, const std::vector<std::string>& statistics,
                           const std::vector<std::string>& maps, const std::vector<std::string>& dates,
                           const std::vector<DateHeights>& perDate) {
  if (maps.size() != dates.size() || maps.size() != perDate.size())
    throwUsage("growth", "maps, dates and measurements differ in number");
  GrowthTable t;
  t.regionIds = regionIds, t.statistics = statistics, t.maps = maps, t.dates = dates;
  for (const DateHeights& d : perDate) {
    if (d.values.size() != regionIds.size() || d.counts.size() != regionIds.size())
      throwProcessing("growth", "a map was measured over a different number of regions");
    for (const auto& row : d.values)
      if (row.size() != statistics.size()) throwProcessing("growth", "a region has the wrong number of statistics");
    t.heights.push_back(d.values);
    t.counts.push_back(d.counts);
  }
  return t;
}

std::string growthTableCsv(const GrowthTable& t) {
  std::ostringstream s;
  s << "region_id,map,date,statistic,height,growth\n";
  for (size_t r = 0; r < t.regionIds.size(); ++r)
    for (size_t d = 0; d < t.maps.size(); ++d)
      for (size_t k = 0; k < t.statistics.size(); ++k)
        s << csvField(t.regionIds[r]) << ',' << csvField(t.maps[d]) << ',' << t.dates[d] << ',' << t.statistics[k]
          << ',' << cell(t.height(d, r, k)) << ',' << cell(t.growth(d, r, k)) << '\n';
  return s.str();
}

double percentDifference(double estimate, double hand) {
  const double mean = 0.5 * (estimate + hand);
  if (mean == 0 || !std::isfinite(mean)) return kNaN;
  return 100.0 * std::abs(estimate - hand) / mean;
}

std::vector<HandComparison> compareWithHand(const GrowthTable& t, size_t region,
                                            const std::vector<double>& handHeightsM) {
  if (region >= t.regionIds.size()) throwUsage("region", "no such region in the growth table");
  if (handHeightsM.size() != t.dates.size())
    throwUsage("--hand", std::to_string(handHeightsM.size()) + " hand measurements for " +
                             std::to_string(t.dates.size()) + " maps",
               "give one hand-measured height per map, in the maps' order");
  for (double h : handHeightsM)
    if (!std::isfinite(h)) throwUsage("--hand", "a hand measurement is not a finite number");
  std::vector<HandComparison> out;
  for (size_t s = 0; s < t.statistics.size(); ++s) {
    HandComparison c;
    c.regionId = t.regionIds[region];
    c.statistic = t.statistics[s];
    double sumAbs = 0;
    size_t n = 0;
    for (size_t d = 1; d < t.dates.size(); ++d) {
      const double hand = handHeightsM[d] - handHeightsM[d - 1], est = t.growth(d, region, s);
      const double pd = percentDifference(est, hand);
      c.handGrowthM.push_back(hand);
      c.growthM.push_back(est);
      c.percentDifference.push_back(pd);
      if (std::isfinite(pd)) sumAbs += std::abs(pd), ++n;
    }
    c.meanAbsPercentDifference = n ? sumAbs / double(n) : kNaN;
    out.push_back(std::move(c));
  }
  return out;
}

std::string handComparisonCsv(const GrowthTable& t, const std::vector<HandComparison>& rows) {
  std::ostringstream s;
  // Every column means one thing: the summary row says so in "row" and spans the whole series.
  s << "region_id,statistic,row,from_date,to_date,hand_growth,growth,percent_difference\n";
  for (const HandComparison& c : rows) {
    for (size_t i = 0; i < c.growthM.size(); ++i)
      s << csvField(c.regionId) << ',' << c.statistic << ",interval," << t.dates[i] << ',' << t.dates[i + 1] << ','
        << cell(c.handGrowthM[i]) << ',' << cell(c.growthM[i]) << ',' << cell(c.percentDifference[i], 2) << '\n';
    s << csvField(c.regionId) << ',' << c.statistic << ",mean_abs," << t.dates.front() << ',' << t.dates.back()
      << ",,," << cell(c.meanAbsPercentDifference, 2) << '\n';
  }
  return s.str();
}

}  // namespace cc

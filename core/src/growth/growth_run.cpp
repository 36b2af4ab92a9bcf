// computeGrowth: the request validated up front (so a bad date fails before minutes of reading), then each map read
// and measured in turn, so only one map is in memory at a time.
#include "cropcloud/error.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/growth.h"
#include "cropcloud/io.h"
#include "cropcloud/plots.h"
#include "cropcloud/register.h"
#include "cropcloud/units.h"

namespace cc {
namespace {

// Maps one map's progress into its share of the whole run.
class ShareProgress : public Progress {
 public:
  ShareProgress(Progress& parent, double from, double to) : parent_(parent), from_(from), to_(to) {}
  void report(double fraction, std::string_view stage) override {
    parent_.report(from_ + fraction * (to_ - from_), stage);
  }
  bool cancelled() const override { return parent_.cancelled(); }

 private:
  Progress& parent_;
  double from_, to_;
};

int measuredKinds(const GrowthRequest& r) {
  return int(!r.regions.empty()) + int(!r.gridJson.empty()) + int(!r.trees.empty());
}

std::vector<TreeInput> treeInputs(const std::vector<TreeMark>& marks, const Map& map) {
  const std::vector<int> numbers = treeNumbers(marks);
  std::vector<TreeInput> in(marks.size());
  for (size_t k = 0; k < marks.size(); ++k) {
    in[k].furrow = marks[k].furrow;
    in[k].tree = numbers[k];
    in[k].centreLocal = marks[k].centre - map.offset.head<2>();
    in[k].radiusM = marks[k].radiusM;
  }
  return in;
}

bool zrefIsPlane(const ZRef& z) { return z.mode == ZRef::Mode::Level || z.mode == ZRef::Mode::Points; }

}  // namespace

std::vector<std::string> resolveGrowthDates(const GrowthRequest& r) {
  const std::vector<std::string>& names = r.mapNames.empty() ? r.mapPaths : r.mapNames;
  if (!r.dates.empty() || r.mapPaths.size() < 2) return validateGrowthDates(names, r.dates);
  std::vector<std::string> dates;
  for (const std::string& path : r.mapPaths) {
    const std::string d = lasCreationDate(path);
    if (d.empty())
      throwInput(path, "the map carries no date (only LAS/LAZ headers hold a creation date, and this one has none)",
                 "give every map's date with --dates D1,D2,...");
    dates.push_back(d);
  }
  return validateGrowthDates(names, dates);
}

GrowthTable computeGrowth(const GrowthRequest& r, Progress& progress) {
  const std::vector<std::string>& names = r.mapNames.empty() ? r.mapPaths : r.mapNames;
  if (names.size() != r.mapPaths.size()) throwUsage("growth", "one name per map is needed");
  if (measuredKinds(r) != 1)
    throwUsage("--region/--grid", "measure exactly one of: pasture regions, a plot grid, a tree set",
               "give --region REGION.geojson or --grid GRID.json");
  const std::vector<std::string> dates = resolveGrowthDates(r);
  if (!r.mapTransforms.empty() && r.mapTransforms.size() != r.mapPaths.size())
    throwUsage("growth", "one alignment transform per map is needed");
  if (!r.mapUnits.empty() && r.mapUnits.size() != r.mapPaths.size())
    throwUsage("growth", "one declared unit per map is needed");
  for (const std::string& u : r.mapUnits)
    if (!u.empty()) declaredLengthUnit(u);  // refused before any map is read
  PlotGrid grid;
  std::vector<std::string> ids, stats;
  if (!r.regions.empty()) {
    for (const Region& reg : r.regions) ids.push_back(reg.id);
    stats = growthStatisticNames(r.pasture.percentiles);
  } else if (!r.gridJson.empty()) {
    grid = plotGridFromJson(r.gridJson, "plot grid");
    validatePlotGrid(grid);
    for (const PlotCell& c : enabledPlots(grid)) ids.push_back(c.id);
    if (ids.empty()) throwUsage("--grid", "the plot grid has no enabled plot");
    stats = growthStatisticNames(r.plotPercentiles);
  } else {
    const std::vector<int> numbers = treeNumbers(r.trees);
    for (size_t k = 0; k < r.trees.size(); ++k)
      ids.push_back("F" + std::to_string(r.trees[k].furrow) + "T" + std::to_string(numbers[k]));
    stats = {"max"};
  }
  std::vector<DateHeights> perDate;
  const double n = double(r.mapPaths.size());
  for (size_t d = 0; d < r.mapPaths.size(); ++d) {
    ShareProgress share(progress, d / n, (d + 1) / n);
    ReadOptions read;
    if (!r.mapUnits.empty()) read.units = r.mapUnits[d];
    Map map = readMap(r.mapPaths[d], read, share);
    if (map.empty()) throwInput(r.mapPaths[d], "the map holds no points");
    if (!r.mapTransforms.empty() && r.mapTransforms[d] != Eigen::Matrix4d::Identity())
      map = transformMap(map, r.mapTransforms[d]);
    if (!r.regions.empty()) {
      const GroundModel zref = zrefIsPlane(r.zref) ? zrefPlane(r.zref, map) : GroundModel{};
      perDate.push_back(
          pastureHeightsOnMap(map, r.regions, r.pasture, names[d], share, zrefIsPlane(r.zref) ? &zref : nullptr));
    } else if (!r.gridJson.empty()) {
      perDate.push_back(plotHeightsOnMap(map, grid, r.groundMethod, r.plotPercentiles, share, r.zref, names[d]));
    } else {
      const GroundModel zref =
          groundForHeights(map, allIndices(map), r.zref, r.groundMethod, "tree heights on " + names[d], nullptr, share);
      perDate.push_back(treeHeightsOnMap(map, treeInputs(r.trees, map), zref, share));
    }
  }
  progress.check(1.0, "growth");
  return assembleGrowth(ids, stats, names, dates, perDate);
}

}  // namespace cc

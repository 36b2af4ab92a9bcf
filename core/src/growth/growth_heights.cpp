// One date's heights: seed 000's pasture (perimeter plane + region percentiles), a plot grid, or a tree set.
#include <algorithm>
#include <cmath>
#include <map>

#include "cropcloud/error.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/growth.h"
#include "cropcloud/heights.h"
#include "cropcloud/plots.h"

namespace cc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> statsRow(const HeightStats& s) {
  std::vector<double> row = {s.maxM, s.meanM};
  row.insert(row.end(), s.valuesM.begin(), s.valuesM.end());
  return row;
}

std::string spanText(const Bounds& b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "x %.2f..%.2f, y %.2f..%.2f", b.min.x(), b.max.x(), b.min.y(), b.max.y());
  return buf;
}

void checkRegion(const Region& r, const Bounds& mapBounds, const std::string& mapName) {
  if (r.polygons.size() != 1)
    throwUsage("--region", "region '" + r.id + "' has " + std::to_string(r.polygons.size()) +
                               " polygons; the perimeter method needs one outline per region",
               "give each sward as its own Polygon feature");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const auto& v : r.polygons.front().outer) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const bool apart = hi.x() < mapBounds.min.x() || lo.x() > mapBounds.max.x() || hi.y() < mapBounds.min.y() ||
                     lo.y() > mapBounds.max.y();
  if (apart) {
    Bounds rb;
    rb.min.head<2>() = lo, rb.max.head<2>() = hi;
    throwInput(mapName, "region '" + r.id + "' (" + spanText(rb) + ") lies outside the map (" + spanText(mapBounds) +
                            ")",
               "the region must be in the maps' original frame (the coordinates the map file holds)");
  }
}

}  // namespace

std::vector<std::string> growthStatisticNames(const std::vector<double>& percentiles) {
  std::vector<std::string> names = {"max", "mean"};
  for (double p : percentiles) names.push_back(percentileColumnName(p).substr(2));  // "h_p97_5" -> "p97_5"
  return names;
}

DateHeights pastureHeightsOnMap(const Map& map, const std::vector<Region>& regions, const PastureGrowthParams& params,
                                const std::string& mapName, Progress& progress, const GroundModel* zref) {
  if (!(params.perimeterWidthM > 0) || !std::isfinite(params.perimeterWidthM))
    throwUsage("--perimeter-width", "the perimeter band width must be a positive number of metres");
  if (regions.empty()) throwUsage("--region", "no region to measure");
  if (map.empty()) throwInput(mapName, "the map holds no points");
  const Bounds bounds = originalBounds(map);
  for (const Region& r : regions) checkRegion(r, bounds, mapName);
  const XYGridIndex index(map);
  HeightStatsParams hp;
  hp.percentiles = params.percentiles;
  DateHeights out;
  for (size_t k = 0; k < regions.size(); ++k) {
    const Region& r = regions[k];
    progress.check(double(k) / double(regions.size()), "pasture heights");
    const Indices idx = index.inRegion(r);
    if (idx.empty())
      throwInput(mapName, "region '" + r.id + "' holds no point of this map",
                 "check that the region outlines the sward of this field");
    if (zref) {
      GroundModel g = *zref;
      g.isGround.clear();
      const HeightStats s = regionHeights(map, idx, g, hp);
      out.counts.push_back(s.count);
      out.values.push_back(statsRow(s));
      out.grounds.push_back(std::move(g));
      continue;
    }
    PerimeterParams pp;
    pp.bandM = params.perimeterWidthM;
    pp.groundToleranceM = params.groundToleranceM;
    for (const auto& v : r.polygons.front().outer) pp.polygon.push_back(v - map.offset.head<2>());
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
    for (const auto& v : pp.polygon) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    Indices near;  // the band's candidates: the region's box grown by the band width
    index.forEachInBox(lo.x() - pp.bandM, lo.y() - pp.bandM, hi.x() + pp.bandM, hi.y() + pp.bandM,
                       [&](uint32_t i) { near.push_back(i); });
    std::sort(near.begin(), near.end());
    GroundModel g;
    try {
      g = fitPerimeterPlane(map, near, pp);
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::Cancelled || e.kind() == ErrorKind::Usage) throw;
      throwInput(mapName, "region '" + r.id + "': " + e.problem(),
                 "the mowed perimeter must be in the map: widen --perimeter-width or check the region; without soil "
                 "in the band, give the soil level with --zref");
    }
    const HeightStats s = regionHeights(map, idx, g, hp);
    g.isGround.clear();
    g.isGround.shrink_to_fit();
    out.counts.push_back(s.count);
    out.values.push_back(statsRow(s));
    out.grounds.push_back(std::move(g));
  }
  progress.check(1.0, "pasture heights");
  return out;
}

DateHeights plotHeightsOnMap(const Map& map, const PlotGrid& grid, const std::string& groundMethod,
                             const std::vector<double>& percentiles, Progress& progress, const ZRef& zref,
                             const std::string& mapName) {
  const GroundModel field =
      groundForHeights(map, allIndices(map), zref, groundMethod, "plot heights on " + mapName, nullptr, progress);
  PlotMeasureParams mp;
  mp.percentiles = percentiles;
  // The user's z-ref is the soil: heights above it, not above planes through the points near it.
  if (zref.mode == ZRef::Mode::Level || zref.mode == ZRef::Mode::Points) mp.groundMode = PlotGroundMode::FieldModel;
  const PlotTable table = measurePlots(map, grid, field, mp, progress);
  DateHeights out;
  for (const PlotMeasurement& m : table.plots) {
    std::vector<double> row = {m.hMax, m.hMean};
    for (size_t i = 0; i < percentiles.size(); ++i)
      row.push_back(i < m.hPercentiles.size() ? m.hPercentiles[i] : kNaN);
    out.counts.push_back(m.nHeightPoints);
    out.values.push_back(std::move(row));
  }
  return out;
}

DateHeights treeHeightsOnMap(const Map& map, const std::vector<TreeInput>& trees, const GroundModel& zref,
                             Progress& progress) {
  const XYGridIndex index(map);
  const OrchardResult res = measureOrchard(map, index, trees, zref, TreeParams{}, progress);
  std::map<std::pair<int, int>, const TreeResult*> byKey;
  for (const TreeResult& t : res.trees) byKey[{t.furrow, t.tree}] = &t;
  DateHeights out;
  for (const TreeInput& t : trees) {
    const TreeResult* r = byKey.at({t.furrow, t.tree});
    out.counts.push_back(r->cylinderPoints.size());
    out.values.push_back({r->canopyHeightM});
  }
  return out;
}

}  // namespace cc

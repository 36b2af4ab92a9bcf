// The growth requests a project implies; shared by `cropcloud-cli run` and the desktop app so both give one table.
#include <cmath>
#include <iterator>

#include "cropcloud/error.h"
#include "cropcloud/growth.h"
#include "cropcloud/project_tables.h"

namespace cc {

std::vector<GrowthSubject> projectGrowthSubjects(const Project& p) {
  if (p.mapPaths.size() < 2 || p.mapDates.size() != p.mapPaths.size()) return {};
  for (const std::string& d : p.mapDates)
    if (d.empty()) return {};
  std::vector<GrowthSubject> out;
  if (p.growthRegion.size() >= 3) out.push_back(GrowthSubject::Region);
  if (!p.plotGridJson.empty()) out.push_back(GrowthSubject::Plots);
  if (!p.trees.empty()) out.push_back(GrowthSubject::Trees);
  return out;
}

GrowthRequest projectGrowthRequest(const Project& p, GrowthSubject subject, const std::vector<std::string>& mapPaths) {
  if (mapPaths.size() != p.mapPaths.size()) throwUsage("growth", "one readable path per project map is needed");
  GrowthRequest r;
  r.mapPaths = mapPaths;
  r.mapNames = p.mapPaths;
  r.dates = p.mapDates;
  if (!p.mapTransforms.empty()) {
    if (p.mapTransforms.size() != p.mapPaths.size()) throwUsage("growth", "one alignment transform per map is needed");
    r.mapTransforms = p.mapTransforms;
  }
  if (!p.mapUnits.empty()) {
    if (p.mapUnits.size() != p.mapPaths.size()) throwUsage("growth", "one declared unit per map is needed");
    r.mapUnits = p.mapUnits;
  }
  // The project's one ground policy (project_tables.h): its level or picks on every map for every subject, else the
  // z-ref's model or the field ground fitted on each map.
  r.zref = p.zref;
  const std::string method = projectGroundMethod(p);
  r.groundMethod = method.empty() ? p.fieldGround : method;
  switch (subject) {
    case GrowthSubject::Region: {
      Region region;
      region.id = "region";
      region.polygons.push_back({p.growthRegion, {}});
      r.regions.push_back(std::move(region));
      r.pasture = projectPastureParams(p);
      break;
    }
    case GrowthSubject::Plots:
      r.gridJson = p.plotGridJson;
      break;
    case GrowthSubject::Trees:
      r.trees = p.trees;
      break;
  }
  return r;
}

std::string growthSubjectName(GrowthSubject subject) {
  switch (subject) {
    case GrowthSubject::Region: return "growth";
    case GrowthSubject::Plots: return "growth_plots";
    case GrowthSubject::Trees: return "growth_trees";
  }
  return "growth";
}

std::vector<double> projectHandHeights(const Project& p) {
  if (p.mapHandHeightsM.size() != p.mapPaths.size()) return {};
  for (double h : p.mapHandHeightsM)
    if (!std::isfinite(h)) return {};
  return p.mapHandHeightsM;
}

std::vector<HandComparison> compareAllWithHand(const GrowthTable& table, const std::vector<double>& handHeightsM) {
  std::vector<HandComparison> all;
  for (size_t r = 0; r < table.regionIds.size(); ++r) {
    std::vector<HandComparison> c = compareWithHand(table, r, handHeightsM);
    all.insert(all.end(), std::make_move_iterator(c.begin()), std::make_move_iterator(c.end()));
  }
  return all;
}

}  // namespace cc

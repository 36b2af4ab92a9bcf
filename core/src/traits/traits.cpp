#include "cropcloud/traits.h"

#include <cmath>

#include "cropcloud/error.h"

namespace cc {

PlantTraits plantTraits(const Map& map, const Indices& idx, const GroundModel& g, const PlantTraitsParams& p) {
  if (idx.empty()) throwUsage("plant", "a plant with no points has no traits");
  if (!std::isfinite(p.potHeightM)) throwUsage("pot-height", "the pot height is not finite");
  PlantTraits t;
  t.points = idx.size();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double hmax = -HUGE_VAL;
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(idx.size());
  for (uint32_t i : idx) {
    if (i >= map.size()) throwUsage("selection", "index " + std::to_string(i) + " is past the map's end");
    const Eigen::Vector3f& q = map.points[i];
    sum += q.cast<double>();
    hmax = std::max(hmax, g.heightOf(q));
    xy.emplace_back(q.x(), q.y());
  }
  t.position = sum / double(idx.size()) + map.offset;
  t.heightM = hmax - p.potHeightM;
  const auto hull = convexHull2D(std::move(xy));
  const FarthestPair fp = farthestPair(hull);
  t.crownWidthM = fp.distance;
  t.crownWidthA = fp.a + map.offset.head<2>();
  t.crownWidthB = fp.b + map.offset.head<2>();
  t.crownAreaM2 = polygonArea(hull);
  if (p.computeVolume) {
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(idx.size());
    for (uint32_t i : idx) pts.push_back(map.points[i].cast<double>());
    t.hullVolumeM3 = convexHullVolume(pts);
  }
  return t;
}

std::vector<PlantTraits> plantTraitsAll(const Map& map, const std::vector<Indices>& plants, const GroundModel& g,
                                        const PlantTraitsParams& p, Progress& progress) {
  std::vector<PlantTraits> out;
  out.reserve(plants.size());
  for (size_t k = 0; k < plants.size(); ++k) {
    progress.check(double(k) / double(plants.size()), "plant traits");
    out.push_back(plantTraits(map, plants[k], g, p));
  }
  return out;
}

}  // namespace cc

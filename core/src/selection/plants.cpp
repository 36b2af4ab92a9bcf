// The single-plant pipeline shared by `cropcloud-cli plants`, the Selection dock and `run` (see plants.h).
#include "cropcloud/plants.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cropcloud/error.h"
#include "filters/radix_sort.h"

namespace cc {
namespace {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g m", v);
  return buf;
}

std::vector<Indices> clusterCanopy(const Map& map, const Indices& canopy, const PlantDetectionParams& p,
                                   PlantDetection& out, Progress& progress) {
  switch (p.clustering) {
    case PlantClustering::StemPeaks: {
      StemPeakParams sp;
      sp.plantingDistanceM = p.plantingDistanceM;
      sp.minPoints = p.euclidean.minPoints;
      StemPeaks peaks = detectStemPeaks(map, canopy, sp, progress);
      out.stems = std::move(peaks.positions);
      return std::move(peaks.members);
    }
    case PlantClustering::KMeans: {
      const KMeansParams& kp = p.kmeans;
      if (kp.k < 1) throwUsage("k", "k-means needs k >= 1 (the number of plants)");
      if (size_t(kp.k) > canopy.size())
        throwUsage("k",
                   "k = " + std::to_string(kp.k) + " is larger than the " + std::to_string(canopy.size()) +
                       " points above the min height",
                   "lower k, lower the min height or enlarge the selection");
      if (p.kmeansSeedings < 1) throwUsage("k-means seedings", "at least one k-means seeding is needed");
      // One k-means++ seeding lands in a local minimum on about one generated lettuce scene in five (two touching
      // plants merged, a third split in two), with or without the outlier step: the lowest inertia of several
      // seedings (scikit-learn's n_init) is kept. Seeds seed, seed + 1, ...: reproducible.
      KMeansResult km;
      for (int r = 0; r < p.kmeansSeedings; ++r) {
        KMeansParams q = kp;
        q.seed = kp.seed + uint64_t(r);
        KMeansResult run = kMeans(map, canopy, q, progress);
        if (r == 0 || run.inertia < km.inertia) km = std::move(run);
      }
      std::vector<Indices> plants(size_t(kp.k));
      for (size_t i = 0; i < canopy.size(); ++i) plants[size_t(km.labels[i])].push_back(canopy[i]);
      return plants;
    }
    case PlantClustering::Euclidean: break;
  }
  const double tol = p.euclidean.toleranceM;
  if (std::isfinite(tol) && tol > 0) {
    const double share = shareWithNeighbourWithin(map, canopy, tol);
    if (share < 0.5)
      out.notes.push_back("the cluster tolerance " + metres(tol) + " is below the point spacing: only " +
                          std::to_string(int(std::lround(100 * share))) +
                          " % of the canopy points have another point that close, so plants fall apart into "
                          "fragments; use a tolerance of a few point spacings");
  }
  return euclideanClusters(map, canopy, p.euclidean, progress).clusters;
}

}  // namespace

Indices removePlantOutliers(const Map& map, const Indices& idx, const StatisticalOutlierParams& params,
                            Progress& progress) {
  if (params.k == 0) return idx;
  return statisticalOutlierRemoval(map, idx, params, progress);
}

PlantDetection detectPlants(const Map& map, const Indices& idx, const GroundModel& g, const PlantDetectionParams& p,
                            Progress& progress) {
  if (!std::isfinite(p.potHeightM) || p.potHeightM < 0)
    throwUsage("pot height", "the pot height must be a finite number of metres >= 0");
  if (!std::isfinite(p.canopyMinHeightM)) throwUsage("min height", "the canopy threshold must be a finite number");
  if (p.clustering == PlantClustering::StemPeaks && !(p.plantingDistanceM > 0))
    throwUsage("planting distance", "stem peaks need the nominal in-row planting distance (> 0 m)");
  if (!(p.plantingDistanceM >= 0) || !std::isfinite(p.plantingDistanceM))
    throwUsage("planting distance", "the planting distance must be a finite number of metres >= 0");
  PlantDetection out;
  out.canopyThresholdM = p.canopyThresholdM();
  Indices canopy;
  for (uint32_t i : idx)
    if (g.heightOf(map.points[i]) > out.canopyThresholdM) canopy.push_back(i);
  out.canopyPoints = canopy.size();
  if (canopy.empty())
    throwProcessing("plants", "no point stands higher than " + metres(out.canopyThresholdM) + " above the ground",
                    "lower the min height (--min-height), or say where the soil is (--zref, --zref-points)");
  progress.check(0.6, "clustering");
  std::vector<Indices> plants = clusterCanopy(map, canopy, p, out, progress);
  if (p.plantingDistanceM > 0 && p.clustering != PlantClustering::StemPeaks && !plants.empty()) {
    PlantingSplitParams sp;
    sp.plantingDistanceM = p.plantingDistanceM;
    sp.rowDirection = principalDirectionXY(map, canopy);
    sp.minPiecePoints = p.euclidean.minPoints;
    plants = splitByPlantingDistance(map, plants, sp);
  }
  progress.check(0.8, "plant traits");
  PlantTraitsParams tp;
  tp.potHeightM = p.potHeightM;
  tp.computeVolume = p.computeVolume;
  std::vector<PlantTraits> traits = plantTraitsAll(map, plants, g, tp, progress);
  std::vector<Eigen::Vector2d> positions;
  for (size_t k = 0; k < traits.size(); ++k)
    positions.push_back((out.stems.empty() ? traits[k].position : out.stems[k]).head<2>());
  const PlantOrder order = plantsAlongRows(positions);
  std::vector<Eigen::Vector3d> stems;
  for (size_t k : order.order) {
    out.plants.push_back(std::move(plants[k]));
    out.traits.push_back(traits[k]);
    if (!out.stems.empty()) stems.push_back(out.stems[k]);
  }
  out.stems = std::move(stems);
  return out;
}

double shareWithNeighbourWithin(const Map& map, const Indices& idx, double d, size_t maxSamples) {
  if (idx.size() < 2 || !(d > 0)) return idx.size() < 2 ? 0.0 : 1.0;
  // Cells of side d hashed (collisions only cost distance checks): a neighbour within d is in the 27 cells around.
  auto cellOf = [d](const Eigen::Vector3f& p, int dx = 0, int dy = 0, int dz = 0) {
    const uint64_t ix = uint64_t(int64_t(std::floor(p.x() / d)) + dx),
                   iy = uint64_t(int64_t(std::floor(p.y() / d)) + dy);
    const uint64_t iz = uint64_t(int64_t(std::floor(p.z() / d)) + dz);
    return (ix * 0x9E3779B97F4A7C15ull) ^ (iy * 0xC2B2AE3D27D4EB4Full) ^ (iz * 0x165667B19E3779F9ull);
  };
  std::vector<uint64_t> keys(idx.size());
  std::vector<uint32_t> order(idx.size());
  for (size_t k = 0; k < idx.size(); ++k) keys[k] = cellOf(map.points[idx[k]]), order[k] = uint32_t(k);
  detail::radixSortPairs(keys, order, 64);
  const size_t stride = std::max<size_t>(1, idx.size() / std::max<size_t>(maxSamples, 1));
  const double d2 = d * d;
  size_t samples = 0, near = 0;
  for (size_t s = 0; s < idx.size(); s += stride, ++samples) {
    const Eigen::Vector3f& q = map.points[idx[s]];
    bool found = false;
    for (int dz = -1; dz <= 1 && !found; ++dz)
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dx = -1; dx <= 1 && !found; ++dx) {
          const uint64_t key = cellOf(q, dx, dy, dz);
          for (auto it = std::lower_bound(keys.begin(), keys.end(), key); it != keys.end() && *it == key; ++it) {
            const size_t o = order[size_t(it - keys.begin())];
            if (o != s && (map.points[idx[o]] - q).cast<double>().squaredNorm() <= d2) {
              found = true;
              break;
            }
          }
        }
    near += found;
  }
  return double(near) / double(samples);
}

}  // namespace cc

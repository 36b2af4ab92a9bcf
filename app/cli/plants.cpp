// cropcloud-cli plants MAP [--tolerance 0.075] [--min-points 5] [--max-points N] [--kmeans K]
//   [--planting-distance D [--stem-peaks]] [--pot-height H] [--min-height H] [--ground METHOD] --table OUT.csv
// Single plants (seeds 001, 003, 004): ground, canopy points above a height, Euclidean clusters (or k-means with K
// plants when --kmeans is given: seed 001 split touching plants with K known), clusters spanning several nominal
// planting positions cut (seed 003, row direction = principal axis of the canopy), then per-plant traits; plants
// are numbered along the rows, row after row (plantsAlongRows).
// --stem-peaks: row crops with thin stems and spreading leaves (seed 004 maize) are found as XY density peaks at
// least half a planting distance apart instead; x, y are then the stem positions, not the point centroids.
#include <cmath>
#include <iostream>

#include "cli/common.h"
#include "cli/csv_out.h"
#include "cli/ground_args.h"
#include "cropcloud/cluster.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/traits.h"

namespace cc::cli {

void addPlants(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("plants", "Detect single plants and measure height, crown width, area, volume");
  struct Opts {
    std::string map, table, units;
    GroundArgs ground{"auto"};
    double tolerance = 0.075, plantingDistance = 0, potHeight = 0, minHeight = -1;
    size_t minPoints = 5, maxPoints = 0;
    int kmeans = 0;
    bool stemPeaks = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("MAP", o->map, "Point-cloud file")->required();
  cmd->add_option("--tolerance", o->tolerance, "Euclidean cluster distance, m (seed 003: 0.075)")
      ->capture_default_str();
  cmd->add_option("--min-points", o->minPoints, "Smallest plant cluster (seed 004: 5)")->capture_default_str();
  cmd->add_option("--max-points", o->maxPoints, "Largest plant cluster; 0 = no limit (seed 004: 1000)");
  cmd->add_option("--kmeans", o->kmeans, "Cluster the canopy into K plants with k-means instead (seed 001)");
  cmd->add_option("--planting-distance", o->plantingDistance,
                  "Cut clusters spanning several nominal positions this far apart along the row, m (seed 003)");
  cmd->add_flag("--stem-peaks", o->stemPeaks,
               "Plants = stem density peaks half a --planting-distance apart (row crops such as maize, seed 004)");
  cmd->add_option("--pot-height", o->potHeight, "Known pot height subtracted from plant heights, m (seed 001)");
  cmd->add_option("--min-height", o->minHeight,
                  "Canopy = points higher than this above ground, m (default: pot height + 0.02, else 0.05)");
  addGroundArgs(*cmd, o->ground, "Ground model the heights are measured above");
  cmd->add_option("--table", o->table, "Output CSV")->required();
  addUnitsOption(*cmd, o->units);
  cmd->callback([&run, o] {
    run = [o] {
      StderrProgress progress;
      if (o->kmeans < 0) throwUsage("--kmeans", "K must be at least 1");
      if (!(o->plantingDistance >= 0) || !std::isfinite(o->plantingDistance))
        throwUsage("--planting-distance", "the planting distance must be a finite number of metres > 0");
      if (!(o->potHeight >= 0) || !std::isfinite(o->potHeight))
        throwUsage("--pot-height", "the pot height must be a finite number of metres >= 0");
      if (!std::isfinite(o->minHeight)) throwUsage("--min-height", "the height threshold must be a finite number");
      if (o->stemPeaks && o->plantingDistance <= 0)
        throwUsage("--stem-peaks", "needs --planting-distance (the nominal in-row distance, m)");
      if (o->stemPeaks && o->kmeans > 0) throwUsage("--stem-peaks", "cannot be combined with --kmeans");
      const Map m = readMapIn(o->map, o->units, progress);
      if (m.empty()) throwInput(o->map, "the map holds no points");
      const GroundModel g = groundForHeights(m, o->ground, "plant heights", progress);
      const double minH = o->minHeight >= 0 ? o->minHeight : (o->potHeight > 0 ? o->potHeight + 0.02 : 0.05);
      Indices canopy;
      for (uint32_t i = 0; i < m.size(); ++i)
        if (g.heightOf(m.points[i]) > minH) canopy.push_back(i);
      if (canopy.empty())
        throwProcessing("plants", "no point is higher than " + num(minH, 3) + " m above the ground",
                        "lower --min-height, or say where the soil is with --zref or --zref-points");
      std::vector<Indices> plants;
      std::vector<Eigen::Vector3d> stemPositions;
      if (o->stemPeaks) {
        StemPeakParams sp;
        sp.plantingDistanceM = o->plantingDistance;
        sp.minPoints = o->minPoints;
        StemPeaks peaks = detectStemPeaks(m, canopy, sp, progress);
        plants = std::move(peaks.members);
        stemPositions = std::move(peaks.positions);
      } else if (o->kmeans > 0) {
        KMeansParams kp;
        kp.k = o->kmeans;
        // k-means++ lands in a local optimum that depends on sub-millimetre detail (on lettuce pots seeds 2 and 6 of
        // 6 merged two plants at a 1 mm LAS grid, others at a finer one): the best of 10 seeds by inertia, as
        // scikit-learn's n_init.
        KMeansResult km;
        for (uint64_t seed = 1; seed <= 10; ++seed) {
          kp.seed = seed;
          KMeansResult r = kMeans(m, canopy, kp, progress);
          if (seed == 1 || r.inertia < km.inertia) km = std::move(r);
        }
        plants.resize(kp.k);
        for (size_t i = 0; i < canopy.size(); ++i) plants[km.labels[i]].push_back(canopy[i]);
      } else {
        EuclideanClusterParams ep;
        ep.toleranceM = o->tolerance;
        ep.minPoints = o->minPoints;
        ep.maxPoints = o->maxPoints;
        ClusterSet cs = euclideanClusters(m, canopy, ep, progress);
        plants = std::move(cs.clusters);
      }
      if (o->plantingDistance > 0 && !o->stemPeaks && !plants.empty()) {
        PlantingSplitParams sp;
        sp.plantingDistanceM = o->plantingDistance;
        sp.rowDirection = principalDirectionXY(m, canopy);
        sp.minPiecePoints = o->minPoints;
        plants = splitByPlantingDistance(m, plants, sp);
      }
      PlantTraitsParams tp;
      tp.potHeightM = o->potHeight;
      const std::vector<PlantTraits> traits = plantTraitsAll(m, plants, g, tp, progress);
      std::vector<Eigen::Vector2d> positions;
      for (size_t k = 0; k < traits.size(); ++k)
        positions.push_back((stemPositions.empty() ? traits[k].position : stemPositions[k]).head<2>());
      const PlantOrder order = plantsAlongRows(positions);
      std::vector<std::vector<std::string>> rows;
      const TableDigits d = tableDigitsOf(m);
      for (size_t n = 0; n < order.order.size(); ++n) {
        const size_t k = order.order[n];
        const PlantTraits& t = traits[k];
        const Eigen::Vector3d& at = stemPositions.empty() ? t.position : stemPositions[k];
        rows.push_back({std::to_string(n + 1), num(at.x(), d.coordinate), num(at.y(), d.coordinate),
                        num(t.position.z(), d.coordinate), std::to_string(t.points), num(t.heightM, d.length),
                        num(t.crownWidthM, d.length), num(t.crownAreaM2, d.area), num(t.hullVolumeM3, d.volume)});
      }
      writeCsvRows(o->table,
                   {"plant_id", "x", "y", "z", "n_points", "height", "crown_width", "crown_area", "hull_volume"}, rows);
      std::cerr << "wrote " << rows.size() << " plants to " << o->table << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli

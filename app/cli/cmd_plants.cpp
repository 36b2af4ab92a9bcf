// cropcloud-cli plants MAP [--outliers K,Mx|K,SIGMA|none] [--tolerance 0.075] [--min-points 5] [--max-points N]
//   [--kmeans K] [--planting-distance D [--stem-peaks]] [--pot-height H] [--min-height H] [--ground METHOD]
//   --table OUT.csv
// Single plants (seeds 001, 003, 004) through the pipeline the GUI's Selection dock runs (plants.h): statistical
// outlier removal (default defaultPlantOutliers(), 3,4x: isolated points only), ground fitted on the points kept,
// canopy points above a height, Euclidean clusters (or k-means with K plants when --kmeans is given: seed 001 split
// touching plants with K known),
// clusters spanning several nominal planting positions cut (seed 003, row direction = principal axis of the
// canopy), then per-plant traits; plants are numbered along the rows, row after row (plantsAlongRows).
// --stem-peaks: row crops with thin stems and spreading leaves (seed 004 maize) are found as XY density peaks at
// least half a planting distance apart instead; x, y are then the stem positions, not the point centroids.
#include <cmath>
#include <iostream>

#include "cli/common.h"
#include "cli/csv_out.h"
#include "cli/filter_options.h"
#include "cli/ground_args.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "cropcloud/plants.h"
#include "cropcloud/project_tables.h"
#include "cropcloud/selection.h"

namespace cc::cli {

void addPlants(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("plants", "Detect single plants and measure height, crown width, area, volume");
  struct Opts {
    std::string map, table, units, outliers = formatOutlierOption(defaultPlantOutliers());
    GroundArgs ground{"auto"};
    double tolerance = 0.075, plantingDistance = 0, potHeight = 0, minHeight = -1;
    size_t minPoints = 5, maxPoints = 0;
    int kmeans = 0;
    bool stemPeaks = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("MAP", o->map, "Point-cloud file")->required();
  cmd->add_option("--outliers", o->outliers,
                  "Outlier removal first: mean distance to K neighbours above M x its median (K,Mx: isolated "
                  "strays only) or above mean + SIGMA sd (K,SIGMA: seed 001); none or 0 = off")
      ->capture_default_str();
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
      const StatisticalOutlierParams outliers = parseOutlierOption(o->outliers, "--outliers");
      const Map m = readMapIn(o->map, o->units, progress);
      if (m.empty()) throwInput(o->map, "the map holds no points");
      if (outliers.k > 0 && size_t(outliers.k) >= m.size())
        throwUsage("--outliers", "K = " + std::to_string(outliers.k) + " neighbours but the map holds only " +
                                     std::to_string(m.size()) + " points", "give a smaller K or --outliers none");
      const Indices kept = removePlantOutliers(m, allIndices(m), outliers, progress);
      if (outliers.k > 0)
        std::cerr << "outliers (" << outlierRuleText(outliers) << "): removed "
                  << m.size() - kept.size() << " of " << m.size() << " points\n";
      const GroundModel g = groundForHeights(m, o->ground, "plant heights", progress, kept);
      PlantDetectionParams pp;
      pp.clustering = o->stemPeaks ? PlantClustering::StemPeaks
                      : o->kmeans > 0 ? PlantClustering::KMeans : PlantClustering::Euclidean;
      pp.euclidean = {o->tolerance, o->minPoints, o->maxPoints};
      pp.kmeans.k = o->kmeans;
      pp.plantingDistanceM = o->plantingDistance;
      pp.potHeightM = o->potHeight;
      pp.canopyMinHeightM = o->minHeight;
      const PlantDetection found = detectPlants(m, kept, g, pp, progress);
      for (const std::string& note : found.notes) std::cerr << "note: " << note << "\n";
      writeTextFile(o->table, plantsCsv(found, mapTableDigits(m)));
      std::cerr << "wrote " << found.traits.size() << " plants to " << o->table << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli

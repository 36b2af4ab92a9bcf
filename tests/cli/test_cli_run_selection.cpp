// End-to-end: `cropcloud-cli run` recomputes the selections of a project (issue 5, tool 4). On a generated
// lettuce-pots scene (seed 001), a box over one strip of pots is checked against a hand computation of its
// statistics (points in the box, type-7 percentiles of z - floor - pot by a full sort) and its Euclidean plants
// against the generator's truth (one plant per pot, heights and crown widths); k-means on another strip gives K
// plants at the pots; a k larger than the points is a usage error with a message; an old project without
// routines still runs its other tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/test_util.h"
#include "cropcloud/io.h"
#include "cropcloud/project.h"
#include "cropcloud/synth.h"

namespace {

using cc::test::runCli;
using cc::test::slurpFile;
using cc::test::readCsvFile;

// Type-7 percentile by a full sort: the independent hand computation.
double percentileBySort(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (double(v.size()) - 1) * p / 100;
  const size_t lo = size_t(std::floor(h));
  return lo + 1 < v.size() ? v[lo] + (h - double(lo)) * (v[lo + 1] - v[lo]) : v[lo];
}

struct PotsFixture {
  cc::LettucePotsParams params;
  cc::LettucePotsScene scene;
  std::string dir;
  // Axis-aligned box (original frame) around strip s (0-based), half a strip spacing either side.
  std::vector<Eigen::Vector2d> stripBox(int s) const {
    double x0 = 1e300, x1 = -1e300;
    const double y = scene.plants[size_t(s * params.potsPerStrip)].centre.y();
    for (int k = 0; k < params.potsPerStrip; ++k) {
      x0 = std::min(x0, scene.plants[size_t(s * params.potsPerStrip + k)].centre.x());
      x1 = std::max(x1, scene.plants[size_t(s * params.potsPerStrip + k)].centre.x());
    }
    const double m = 0.5 * params.potSpacingM, h = 0.49 * params.stripSpacingM;
    return {{x0 - m, y - h}, {x1 + m, y - h}, {x1 + m, y + h}, {x0 - m, y + h}};
  }
};

PotsFixture makePots(const std::string& name) {
  PotsFixture f;
  f.dir = cc::test::scratchDir(name);
  f.params.potSpacingM = 0.45;  // crowns (<= 0.34 m) never touch: one cluster per pot
  f.params.common.points = 90000;
  f.params.common.seed = 5;
  f.scene = cc::makeLettucePots(f.params);
  cc::writeMap(f.scene.map, f.dir + "/pots.las");
  return f;
}

cc::Project potsProject(const PotsFixture& f) {
  cc::Project p;
  p.mapPaths = {"pots.las"};
  p.zref.mode = cc::ZRef::Mode::Level;
  p.zref.levelZ = f.scene.floorZ;
  return p;
}

TEST(CliRunSelection, StatisticsAndPlantsMatchHandComputationAndTruth) {
  const PotsFixture f = makePots("cli_run_selection");
  cc::Project p = potsProject(f);
  cc::SelectionShape strip1{"Strip 1", f.stripBox(0), {}};
  strip1.routine.heights = true;
  strip1.routine.clustering = cc::SelectionClustering::Euclidean;
  strip1.routine.euclidean.toleranceM = 0.015;
  strip1.routine.euclidean.minPoints = 20;
  strip1.routine.potHeightM = f.scene.potHeightM;
  cc::SelectionShape strip2{"Strip 2 k-means", f.stripBox(1), {}};
  strip2.routine.clustering = cc::SelectionClustering::KMeans;
  strip2.routine.kmeans.k = f.params.potsPerStrip;
  strip2.routine.potHeightM = f.scene.potHeightM;
  cc::SelectionShape untouched{"Not analysed", f.stripBox(2), {}};
  p.selections = {strip1, strip2, untouched};
  cc::saveProject(p, f.dir + "/pots.cropcloud");

  std::string out;
  ASSERT_EQ(runCli(f.dir, "run " + f.dir + "/pots.cropcloud --out " + f.dir + "/tables", out), 0)
      << slurpFile(f.dir + "/err.txt");
  const auto stats = readCsvFile(f.dir + "/tables/selection_stats.csv");
  ASSERT_EQ(stats.size(), 2u) << "one statistics row: only Strip 1 ran percentile heights";
  EXPECT_EQ(stats[0], (std::vector<std::string>{"selection", "n_points", "ground", "h_max", "h_mean", "h_p50",
                                                "h_p75", "h_p90", "h_p95", "h_p97_5", "h_p99", "h_p99_5"}));
  EXPECT_EQ(stats[1][0], "Strip 1");
  EXPECT_EQ(stats[1][2], "z-ref");

  // Hand computation on the map as the CLI reads it (LAS quantises coordinates).
  const cc::Map m = cc::readMap(f.dir + "/pots.las");
  const auto box = f.stripBox(0);
  std::vector<double> h;
  for (const auto& q : m.points) {
    const double x = q.x() + m.offset.x(), y = q.y() + m.offset.y();
    if (x > box[0].x() && x < box[1].x() && y > box[0].y() && y < box[2].y())
      h.push_back(q.z() + m.offset.z() - f.scene.floorZ - f.scene.potHeightM);
  }
  ASSERT_GT(h.size(), 1000u);
  EXPECT_EQ(std::stoul(stats[1][1]), h.size());
  double mean = 0;
  for (double v : h) mean += v / double(h.size());
  EXPECT_NEAR(std::stod(stats[1][3]), *std::max_element(h.begin(), h.end()), 1e-4);
  EXPECT_NEAR(std::stod(stats[1][4]), mean, 1e-4);
  const double ps[] = {50, 75, 90, 95, 97.5, 99, 99.5};
  for (size_t k = 0; k < 7; ++k) EXPECT_NEAR(std::stod(stats[1][5 + k]), percentileBySort(h, ps[k]), 1e-4) << ps[k];

  const auto plants = readCsvFile(f.dir + "/tables/selection_plants.csv");
  EXPECT_EQ(plants[0], (std::vector<std::string>{"selection", "plant_id", "x", "y", "z", "n_points", "height",
                                                 "crown_width", "crown_area", "hull_volume"}));
  // Rows of one selection, matched to the generator's pots of one strip.
  auto check = [&](const std::string& name, int strip, double heightTol, double widthTol) {
    std::vector<int> used(size_t(f.params.potsPerStrip), 0);
    int rows = 0;
    for (size_t r = 1; r < plants.size(); ++r) {
      if (plants[r][0] != name) continue;
      ++rows;
      const Eigen::Vector2d at(std::stod(plants[r][2]), std::stod(plants[r][3]));
      int best = -1;
      double bd = 0.06;
      for (int k = 0; k < f.params.potsPerStrip; ++k) {
        const double d = (f.scene.plants[size_t(strip * f.params.potsPerStrip + k)].centre - at).norm();
        if (d < bd) bd = d, best = k;
      }
      ASSERT_GE(best, 0) << name << " plant " << plants[r][1] << " is at no pot";
      ++used[size_t(best)];
      const cc::LettuceTruth& t = f.scene.plants[size_t(strip * f.params.potsPerStrip + best)];
      EXPECT_NEAR(std::stod(plants[r][6]), t.heightM, heightTol) << name << " plant " << plants[r][1];
      if (widthTol > 0) EXPECT_NEAR(std::stod(plants[r][7]), t.crownWidthM, widthTol) << name << " plant " << plants[r][1];
    }
    EXPECT_EQ(rows, f.params.potsPerStrip) << name;
    for (int u : used) EXPECT_EQ(u, 1) << name;
  };
  // Bars of the core's lettuce test (seed 001): height within 2 cm, crown width within 4 cm of the truth.
  check("Strip 1", 0, 0.02, 0.04);
  // k-means assigns every canopy point to a plant, so heights agree as well; widths are not its purpose.
  check("Strip 2 k-means", 1, 0.02, 0);
}

TEST(CliRunSelection, KLargerThanThePointsIsAUsageErrorWithAMessage) {
  const PotsFixture f = makePots("cli_run_selection_k");
  cc::Project p = potsProject(f);
  cc::SelectionShape s{"Tiny", f.stripBox(0), {}};
  s.routine.clustering = cc::SelectionClustering::KMeans;
  s.routine.kmeans.k = 1000000;
  p.selections = {s};
  cc::saveProject(p, f.dir + "/k.cropcloud");
  std::string out;
  EXPECT_EQ(runCli(f.dir, "run " + f.dir + "/k.cropcloud --out " + f.dir + "/tables", out), 1);
  const std::string err = slurpFile(f.dir + "/err.txt");
  EXPECT_NE(err.find("larger than"), std::string::npos) << err;
}

TEST(CliRunSelection, ProjectWithoutRoutinesStillLoadsAndNamesWhatIsMissing) {
  const PotsFixture f = makePots("cli_run_selection_old");
  // A project as written before selections carried routines (schema 1, no "routine" member).
  const std::string old = "{\"schema_version\": 1, \"maps\": [\"pots.las\"], \"selections\": [{\"name\": \"A\", "
                          "\"polygon\": [[0, 0], [1, 0], [1, 1]]}]}";
  const cc::Project p = cc::projectFromJson(old, "old.cropcloud");
  ASSERT_EQ(p.selections.size(), 1u);
  EXPECT_FALSE(p.selections[0].routine.any());
  EXPECT_EQ(p.selections[0].polygon.size(), 3u);
  cc::saveProject(p, f.dir + "/old.cropcloud");
  std::string out;
  EXPECT_EQ(runCli(f.dir, "run " + f.dir + "/old.cropcloud --out " + f.dir + "/tables", out), 2);
  EXPECT_NE(slurpFile(f.dir + "/err.txt").find("no analysed selection"), std::string::npos);
}

}  // namespace

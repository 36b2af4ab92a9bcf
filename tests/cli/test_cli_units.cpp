// End to end, issue 14: a scan in millimetres read with --units mm measures as the same scan in metres (lettuce
// pots of seed 001 against the generator's truth), `info --json` says the unit and where it came from, a CRS that
// says otherwise is refused, a project's map unit is read by `run`; convert keeps or chooses a LAS scale and prints
// it, prints a recentre shift that round-trips; align refuses to write an alignment that did not converge.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "core/test_util.h"
#include "cropcloud/eval.h"
#include "cropcloud/io.h"
#include "cropcloud/project.h"
#include "cropcloud/synth.h"
#include "cropcloud/units.h"

namespace {

using cc::test::readCsvFile;
using cc::test::runCli;
using cc::test::slurpFile;

// The map in millimetres, as a CSV (a file that cannot say its unit).
void writeInMillimetres(const cc::Map& m, const std::string& path) {
  cc::Map mm = m;
  for (auto& p : mm.points) p *= 1000.0f;
  mm.offset *= 1000.0;
  mm.lasScale.setZero();
  cc::writeMap(mm, path);
}

// Each plant of the truth matched to the nearest row of the table; RMSE of their heights.
double heightRmse(const cc::LettucePotsScene& truth, const cc::CsvTable& est) {
  const size_t ex = est.column("x"), ey = est.column("y"), eh = est.column("height");
  double s = 0;
  for (const cc::LettuceTruth& t : truth.plants) {
    double best = INFINITY, h = NAN;
    for (const auto& e : est.rows) {
      const double d = std::hypot(std::stod(e[ex]) - t.centre.x(), std::stod(e[ey]) - t.centre.y());
      if (d < best) best = d, h = std::stod(e[eh]);
    }
    EXPECT_LT(best, 0.05) << "plant " << t.id << " (original frame, metres)";
    s += std::pow(h - t.heightM, 2);
  }
  return std::sqrt(s / double(truth.plants.size()));
}

// Lettuce pots (seed 001) far enough apart that Euclidean clusters find one plant per pot, written in metres (LAS)
// and in millimetres (CSV): the same scan in two units.
cc::LettucePotsScene writePots(const std::string& d, unsigned seed) {
  cc::LettucePotsParams lp;
  lp.potSpacingM = 0.45;
  lp.common.points = 90000;
  lp.common.seed = seed;
  cc::LettucePotsScene s = cc::makeLettucePots(lp);
  cc::writeMap(s.map, d + "pots.las");
  writeInMillimetres(cc::readMap(d + "pots.las"), d + "pots_mm.csv");  // the LAS's points, scaled
  return s;
}

TEST(CliUnits, AMillimetreScanWithUnitsMmMeasuresAsInMetres) {
  const std::string d = cc::test::scratchDir("cli_units_mm") + "/";
  const cc::LettucePotsScene s = writePots(d, 8);
  std::string out;
  const std::string args = " --ground local --tolerance 0.015 --min-points 20 --pot-height 0.12 --table ";
  ASSERT_EQ(runCli(d, "plants " + d + "pots_mm.csv --units mm" + args + d + "mm.csv", out), 0)
      << slurpFile(d + "err.txt");
  const cc::CsvTable mm = cc::readCsvTable(d + "mm.csv");
  EXPECT_EQ(mm.rows.size(), s.plants.size());
  // Seed 001's bar (issue 3): heights within 1.5 cm RMSE of the generator's, as for the scene in metres.
  EXPECT_LT(heightRmse(s, mm), 0.015);
  ASSERT_EQ(runCli(d, "plants " + d + "pots.las" + args + d + "m.csv", out), 0) << slurpFile(d + "err.txt");
  const cc::CsvTable m = cc::readCsvTable(d + "m.csv");
  ASSERT_EQ(m.rows.size(), mm.rows.size());
  // The same points up to float rounding: the same plants, heights within 2 mm (a point at the clustering
  // tolerance may join a plant in one and not in the other).
  for (size_t r = 0; r < m.rows.size(); ++r)
    EXPECT_NEAR(std::stod(mm.rows[r][mm.column("height")]), std::stod(m.rows[r][m.column("height")]), 0.002);
  // Without --units the same file is read as metres: a 0.015 "m" tolerance is 0.015 mm, below the point spacing, so
  // the plants fall apart (issue 14's 4,111 "plants" for one): not the pots' table.
  const int raw = runCli(d, "plants " + d + "pots_mm.csv" + args + d + "raw.csv", out);
  EXPECT_TRUE(raw != 0 || cc::readCsvTable(d + "raw.csv").rows.size() != s.plants.size()) << slurpFile(d + "err.txt");

  ASSERT_EQ(runCli(d, "info --json --units mm " + d + "pots_mm.csv", out), 0);
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["unit"]["file"], "mm");
  EXPECT_EQ(j["unit"]["source"], "declared");
  EXPECT_EQ(j["unit"]["coordinates"], "m");
  // The bounds in metres: those of the LAS the millimetre file was made from.
  const cc::Bounds b = cc::originalBounds(cc::readMap(d + "pots.las"));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(j["bounds"]["min"][k].get<double>(), b.min[k], 1e-6);
    EXPECT_NEAR(j["bounds"]["max"][k].get<double>(), b.max[k], 1e-6);
  }
  ASSERT_EQ(runCli(d, "info --json " + d + "pots_mm.csv", out), 0);
  EXPECT_EQ(nlohmann::json::parse(out)["unit"]["source"], "assumed");
  EXPECT_EQ(runCli(d, "info --units inch " + d + "pots_mm.csv", out), 1);
}

TEST(CliUnits, ACrsUnitIsReportedAndAContradictingDeclarationRefused) {
  const std::string d = cc::test::scratchDir("cli_units_crs") + "/";
  cc::Map m = cc::mapFromOriginal({{1639600.0, 1454500.0, 7077.9}, {1639700.5, 1454600.25, 7100.0}});
  m.crs = "EPSG:2903; linear unit: US survey foot";
  cc::writeMap(m, d + "ft.las");
  std::string out;
  ASSERT_EQ(runCli(d, "info --json " + d + "ft.las", out), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["unit"]["source"], "crs");
  EXPECT_EQ(j["unit"]["file"], "US ft");
  EXPECT_EQ(runCli(d, "info --units mm " + d + "ft.las", out), 2);
  EXPECT_NE(slurpFile(d + "err.txt").find("US survey foot"), std::string::npos) << slurpFile(d + "err.txt");
  EXPECT_EQ(runCli(d, "ground --units m " + d + "ft.las --out " + d + "g.las", out), 2);
}

TEST(CliUnits, RunReadsTheProjectsMapUnit) {
  const std::string d = cc::test::scratchDir("cli_units_run") + "/";
  const cc::LettucePotsScene s = writePots(d, 6);
  const cc::Bounds b = cc::originalBounds(s.map);
  // A box 1 m beyond the map: every point inside it, whatever the rounding of either file.
  cc::SelectionShape all{"All",
                         {{b.min.x() - 1, b.min.y() - 1},
                          {b.max.x() + 1, b.min.y() - 1},
                          {b.max.x() + 1, b.max.y() + 1},
                          {b.min.x() - 1, b.max.y() + 1}},
                         {}};
  all.routine.heights = true;
  cc::Project metres;
  metres.mapPaths = {"pots.las"};
  metres.zref.mode = cc::ZRef::Mode::Level;
  metres.zref.levelZ = s.floorZ;
  metres.selections = {all};
  cc::Project mm = metres;
  mm.mapPaths = {"pots_mm.csv"};
  mm.mapUnits = {"mm"};
  cc::saveProject(metres, d + "m.cropcloud");
  cc::saveProject(mm, d + "mm.cropcloud");
  EXPECT_NE(slurpFile(d + "mm.cropcloud").find("\"schema_version\": 2"), std::string::npos);
  EXPECT_NE(slurpFile(d + "m.cropcloud").find("\"schema_version\": 1"), std::string::npos)
      << "a project without units stays readable by schema-1 readers";
  std::string out;
  ASSERT_EQ(runCli(d, "run " + d + "m.cropcloud --out " + d + "m", out), 0) << slurpFile(d + "err.txt");
  ASSERT_EQ(runCli(d, "run " + d + "mm.cropcloud --out " + d + "mm", out), 0) << slurpFile(d + "err.txt");
  const auto a = readCsvFile(d + "m/selection_stats.csv"), c = readCsvFile(d + "mm/selection_stats.csv");
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(a[1][1], c[1][1]) << "the same points";
  // The truth: the highest plant above the floor (its height above the pot rim plus the pot).
  double top = 0;
  for (const auto& p : s.plants) top = std::max(top, p.heightM + s.potHeightM);
  EXPECT_NEAR(std::stod(c[1][3]), top, 0.03);
  for (size_t k = 3; k < a[1].size(); ++k) EXPECT_NEAR(std::stod(c[1][k]), std::stod(a[1][k]), 2e-4) << a[0][k];
}

TEST(CliUnits, RecentrePrintsTheShiftInFullAndItAddsBack) {
  const std::string d = cc::test::scratchDir("cli_units_recentre") + "/";
  // The figures: the centre at 500018.771 / 5000015.440 / 100.612 (a 10 x 6 x 2 m block).
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j <= 60; ++j)
      for (int i = 0; i <= 100; ++i) pts.push_back({500013.771 + 0.1 * i, 5000012.440 + 0.1 * j, 99.612 + 1.0 * k});
  cc::writeMap(cc::mapFromOriginal(pts), d + "in.las");
  for (const std::string ext : {"las", "ply"}) {
    std::string out;
    ASSERT_EQ(runCli(d, "convert --recentre " + d + "in.las " + d + "c." + ext, out), 0) << slurpFile(d + "err.txt");
    const size_t at = out.find("subtracted ");
    ASSERT_NE(at, std::string::npos) << out;
    std::istringstream in(out.substr(at + 11));
    std::string tx, ty, tz;
    in >> tx >> ty >> tz;
    EXPECT_EQ(tx, "500018.771") << ext;
    EXPECT_EQ(ty, "5000015.44") << ext;
    EXPECT_EQ(tz, "100.612") << ext;
    const Eigen::Vector3d shift(std::stod(tx), std::stod(ty), std::stod(tz));
    const cc::Map c = cc::readMap(d + "c." + ext);
    ASSERT_EQ(c.size(), pts.size());
    for (size_t i = 0; i < pts.size(); i += 53)
      ASSERT_LT((c.toOriginal(c.points[i]) + shift - pts[i]).cwiseAbs().maxCoeff(), 2e-6) << ext << " point " << i;
  }
}

TEST(CliUnits, ConvertKeepsTheSourceScaleThroughCropAndVoxelAndPrintsIt) {
  const std::string d = cc::test::scratchDir("cli_units_scale") + "/";
  const Eigen::Vector3d scale(0.00025, 0.00025, 0.0001), offset(500000.5, 5000000.125, 99.75);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> ix(0, 40000), iz(0, 20000);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20000; ++i)
    pts.push_back(offset + Eigen::Vector3d(ix(rng) * scale.x(), ix(rng) * scale.y(), iz(rng) * scale.z()));
  cc::Map m = cc::mapFromOriginal(pts);
  m.lasScale = scale, m.lasOffset = offset;
  cc::writeMap(m, d + "in.las");
  std::string out;
  const std::string box = " --crop 500001 5000001 500007 5000008";
  ASSERT_EQ(runCli(d, "convert " + d + "in.las " + d + "crop.laz" + box, out), 0) << slurpFile(d + "err.txt");
  EXPECT_NE(slurpFile(d + "err.txt").find("copied unchanged, cropped"), std::string::npos) << slurpFile(d + "err.txt");
  const cc::Map crop = cc::readMap(d + "crop.laz");
  EXPECT_EQ(crop.lasScale, scale);
  EXPECT_EQ(crop.lasOffset, offset);
  size_t inside = 0;
  for (const auto& p : pts) inside += p.x() >= 500001 && p.x() <= 500007 && p.y() >= 5000001 && p.y() <= 5000008;
  EXPECT_EQ(crop.size(), inside);
  ASSERT_EQ(runCli(d, "convert " + d + "in.las " + d + "vox.las --voxel 0.5" + box, out), 0)
      << slurpFile(d + "err.txt");
  EXPECT_NE(slurpFile(d + "err.txt").find("LAS scale 0.00025 0.00025 0.0001 m (kept from the source LAS)"),
            std::string::npos)
      << slurpFile(d + "err.txt");
  const cc::Map vox = cc::readMap(d + "vox.las");
  EXPECT_EQ(vox.lasScale, scale);
  EXPECT_EQ(vox.lasOffset, offset);
  // A PLY scanned at 0.05 mm gets a finer grid than the old 1 mm, and says so.
  std::vector<Eigen::Vector3d> fine;
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 200; ++i) fine.push_back({10 + 0.00005 * i, 20 + 0.00005 * j, 0.00002 * ((i + j) % 3)});
  cc::writeMap(cc::mapFromOriginal(fine), d + "fine.ply");
  ASSERT_EQ(runCli(d, "convert " + d + "fine.ply " + d + "fine.las", out), 0) << slurpFile(d + "err.txt");
  const std::string err = slurpFile(d + "err.txt");
  const size_t at = err.find("LAS scale ");
  ASSERT_NE(at, std::string::npos) << err;
  EXPECT_LT(std::stod(err.substr(at + 10)), 1e-6) << err;  // 1 % of 0.05 mm, not the old 1 mm
  EXPECT_NE(err.find("(chosen: at most 1 mm, error below 1 % of the median point spacing"), std::string::npos) << err;
  const cc::Map back = cc::readMap(d + "fine.las");
  std::set<std::tuple<long, long, long>> distinct;
  for (const auto& p : back.points) {
    const Eigen::Vector3d o = back.toOriginal(p);
    distinct.insert({std::lround(o.x() * 1e7), std::lround(o.y() * 1e7), std::lround(o.z() * 1e7)});
  }
  EXPECT_EQ(distinct.size(), fine.size());
}

TEST(CliUnits, ANumberOverflowInAProjectIsBadInput) {
  const std::string d = cc::test::scratchDir("cli_units_overflow") + "/";
  std::ofstream(d + "p.cropcloud") << "{\"schema_version\": 1, \"maps\": [\"x.las\"], \"active_furrow\": 1e999}";
  std::string out;
  EXPECT_EQ(runCli(d, "run " + d + "p.cropcloud --out " + d + "t", out), 2) << slurpFile(d + "err.txt");
  EXPECT_NE(slurpFile(d + "err.txt").find("p.cropcloud"), std::string::npos) << slurpFile(d + "err.txt");
}

}  // namespace

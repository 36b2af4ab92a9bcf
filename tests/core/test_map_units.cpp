// Declared units (--units, the project's map unit): a file that cannot say its unit is converted to metres on read,
// a CRS that names another unit refuses the declaration; the map's scale (median point spacing) and what it
// decides: the GUI's millimetre question and the digits of tables. Truths are the generators' own coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/test_util.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/units.h"

namespace cc {
namespace {

// A plant-like blob: points on a 30 mm-radius sphere above a 60 x 60 mm pot top, in millimetres around (x0, y0,
// z0) mm.
std::vector<Eigen::Vector3d> plantInMillimetres(int n, Eigen::Vector3d at, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(-30, 30);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    if (i % 4 == 0) {
      pts.push_back(at + Eigen::Vector3d(u(rng), u(rng), 0));
      continue;
    }
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    pts.push_back(at + Eigen::Vector3d(0, 0, 56) + 30 * d.normalized());
  }
  return pts;
}

std::string writeAscii(const std::vector<Eigen::Vector3d>& pts, const std::string& name) {
  const std::string path = test::scratchDir("map_units_" + name) + "/" + name + ".xyz";
  writeMap(mapFromOriginal(pts), path);
  return path;
}

TEST(MapUnits, MillimetresDeclaredAreMetresOnRead) {
  const Eigen::Vector3d at(512345.5, 7654321.25, 1234.0);  // mm: original-frame precision must survive
  const std::vector<Eigen::Vector3d> mm = plantInMillimetres(20000, at, 3);
  const std::string path = writeAscii(mm, "mm");
  ReadOptions o;
  o.units = "mm";
  const Map m = readMap(path, o);
  ASSERT_EQ(m.size(), mm.size());
  EXPECT_EQ(m.unitSource, "declared");
  EXPECT_EQ(m.declaredUnit, "mm");
  const MapUnitInfo u = mapUnitInfo(m);
  EXPECT_EQ(u.fileUnit.symbol, "mm");
  EXPECT_EQ(u.heldSymbol, "m");
  for (size_t i = 0; i < m.size(); i += 97)
    ASSERT_LT((m.toOriginal(m.points[i]) - mm[i] / 1000.0).norm(), 1e-6) << "point " << i;
  // The blob is 86 mm tall: 0.086 m once read in its unit.
  const Bounds b = originalBounds(m);
  EXPECT_NEAR(b.max.z() - b.min.z(), 0.086, 0.001);
  // Undeclared, the same file is the 86 m "plant" of issue 14.
  const Map raw = readMap(path);
  EXPECT_EQ(raw.unitSource, "assumed");
  EXPECT_NEAR(originalBounds(raw).max.z() - originalBounds(raw).min.z(), 86, 1);
}

TEST(MapUnits, EveryDeclarableUnitScalesByItsMetres) {
  const std::vector<Eigen::Vector3d> pts = {{10, 20, 30}, {11, 21, 31}, {12.5, 20, 30}};
  const std::string path = writeAscii(pts, "all");
  const std::map<std::string, double> metres = {
      {"mm", 0.001}, {"cm", 0.01}, {"m", 1}, {"ft", 0.3048}, {"us-ft", 1200.0 / 3937.0}};
  for (const auto& [name, f] : metres) {
    ReadOptions o;
    o.units = name;
    const Map m = readMap(path, o);
    for (size_t i = 0; i < pts.size(); ++i)
      EXPECT_NEAR((m.toOriginal(m.points[i]) - pts[i] * f).norm(), 0, 1e-6) << name;
  }
  ReadOptions bad;
  bad.units = "inch";
  EXPECT_EQ(test::errorKindOf([&] { readMap(path, bad); }), ErrorKind::Usage);
}

TEST(MapUnits, ACrsUnitWinsOverADeclarationThatContradictsIt) {
  Map m = mapFromOriginal({{1639600.0, 1454500.0, 7077.9}, {1639700.5, 1454600.25, 7100.0}});
  m.crs = "EPSG:2903; linear unit: US survey foot";
  const std::string path = test::scratchDir("map_units_crs") + "/ft.las";
  writeLas(m, path);
  ReadOptions mmOpt;
  mmOpt.units = "mm";
  EXPECT_EQ(test::errorKindOf([&] { readMap(path, mmOpt); }), ErrorKind::Input);
  // The same unit as the CRS: accepted, and the map stays in its CRS's unit as without the flag.
  ReadOptions ft;
  ft.units = "us-ft";
  const Map r = readMap(path, ft);
  EXPECT_EQ(r.unitSource, "crs");
  EXPECT_NEAR(r.toOriginal(r.points[1]).x(), 1639700.5, 1e-3);
  EXPECT_EQ(mapUnitInfo(r).heldSymbol, "US ft");
  EXPECT_EQ(mapUnitInfo(readMap(path)).source, "crs");
}

TEST(MapUnits, DeclaredMillimetreLasKeepsItsIntegersInMetres) {
  // A LAS written in millimetres without a CRS: read as mm, its grid is the file's grid in metres.
  std::vector<Eigen::Vector3d> mm;
  for (int i = 0; i < 50; ++i) mm.push_back({1000.0 + 0.25 * i, 2000.0 + 0.5 * i, 300.0 + 0.125 * i});
  Map m = mapFromOriginal(mm);
  WriteOptions quarter;
  quarter.lasScale = 0.125;  // mm per integer
  const std::string dir = test::scratchDir("map_units_las");
  writeLas(m, dir + "/mm.las", quarter);
  ReadOptions o;
  o.units = "mm";
  const Map r = readMap(dir + "/mm.las", o);
  EXPECT_DOUBLE_EQ(r.lasScale.x(), 0.000125);
  writeLas(r, dir + "/m.las");
  const Map back = readLas(dir + "/m.las");
  EXPECT_DOUBLE_EQ(back.lasScale.x(), 0.000125);
  // The millimetre file's points in metres, to float noise (far below its 0.125 mm step).
  for (size_t i = 0; i < mm.size(); ++i)
    EXPECT_NEAR((back.toOriginal(back.points[i]) - mm[i] / 1000.0).norm(), 0, 1e-6);
}

TEST(MapUnits, MedianSpacingOfALatticeAndItsSlab) {
  std::vector<Eigen::Vector3d> pts;
  for (int j = 0; j < 300; ++j)
    for (int i = 0; i < 400; ++i) pts.push_back({0.01 * i, 0.01 * j, 0.001 * ((i * 7 + j * 3) % 5)});
  Map m = mapFromOriginal(pts);
  // Nearest neighbours on the grid: 1 cm in xy, z differs by at most 4 mm -> between 1 and 1.08 cm.
  const double s = medianPointSpacing(m);
  EXPECT_GE(s, 0.0099);
  EXPECT_LE(s, 0.0109);
  // The same map scanned twice: duplicates are not neighbours.
  Map twice = mapFromOriginal([&] {
    auto p = pts;
    p.insert(p.end(), pts.begin(), pts.end());
    return p;
  }());
  EXPECT_NEAR(medianPointSpacing(twice), s, 1e-6);
  // A slab of 5,000 of the 120,000 points measures the same spacing.
  EXPECT_NEAR(medianPointSpacing(m, 5000), s, 0.001);
  EXPECT_TRUE(std::isinf(medianPointSpacing(mapFromOriginal({{1, 2, 3}}))));
}

TEST(MapUnits, MillimetreScansLookLikeMillimetresFieldsDoNot) {
  const std::vector<Eigen::Vector3d> mm = plantInMillimetres(20000, {100, 200, 0}, 5);
  Map plant = mapFromOriginal(mm);
  EXPECT_TRUE(looksLikeMillimetres(plant, medianPointSpacing(plant)));
  // The same plant in metres is a plausible scan: no question.
  std::vector<Eigen::Vector3d> metres;
  for (const auto& p : mm) metres.push_back(p / 1000.0);
  Map plantM = mapFromOriginal(metres);
  EXPECT_FALSE(looksLikeMillimetres(plantM, medianPointSpacing(plantM)));
  // A field survey read as metres (flat, 5 cm spacing) and a tall-but-flat map do not either.
  std::vector<Eigen::Vector3d> field;
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 400; ++i) field.push_back({0.05 * i, 0.05 * j, 0.3 * std::sin(0.01 * i)});
  Map f = mapFromOriginal(field);
  EXPECT_FALSE(looksLikeMillimetres(f, medianPointSpacing(f)));
  // A georeferenced map, or one whose unit was declared, is never asked about.
  Map crs = plant;
  crs.crs = "EPSG:32633";
  EXPECT_FALSE(looksLikeMillimetres(crs, 1.0));
  Map declared = plant;
  applyDeclaredUnit(declared, "m");
  EXPECT_EQ(declared.unitSource, "declared");
  EXPECT_FALSE(looksLikeMillimetres(declared, 1.0));
}

TEST(MapUnits, TableDigitsGrowWithTheMapsScaleOnly) {
  const TableDigits field = tableDigits(0.02);
  EXPECT_EQ(field.coordinate, 3);
  EXPECT_EQ(field.length, 4);
  EXPECT_EQ(field.area, 5);
  EXPECT_EQ(field.volume, 6);
  EXPECT_EQ(tableDigits(0.001).coordinate, 3);   // 1 mm: a field map's 1 mm coordinates hold it
  EXPECT_EQ(tableDigits(0.0005).coordinate, 4);  // 0.5 mm: one more decimal
  EXPECT_EQ(tableDigits(0.0001).coordinate, 4);  // 0.1 mm plant scans: 0.1 mm coordinates ...
  EXPECT_EQ(tableDigits(0.0001).length, 5);      // ... and 10 um lengths
  EXPECT_EQ(tableDigits(0.00004).length, 6);
  EXPECT_EQ(tableDigits(INFINITY).length, 4);
  EXPECT_EQ(tableDigits(0).length, 4);
}

}  // namespace
}  // namespace cc

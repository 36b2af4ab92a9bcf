// Truth tables of the synthetic scenes, and the scene names the CLI accepts.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"

namespace cc {

namespace {

// 0.1 mm: finer than any truth the scenes carry, and UTM-sized values keep it in a double.
std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

void writeText(const std::string& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throwProcessing(path, "cannot create the truth file", "check that the folder exists and is writable");
    out << text;
    out.close();
    if (!out) throwProcessing(path, "writing the truth file failed (disk full?)");
  });
}

template <class Corners>
void corners(std::ostringstream& s, const Corners& c) {
  for (const auto& p : c) s << ',' << num(p.x()) << ',' << num(p.y());
}

}  // namespace

std::vector<std::string> synthSceneNames() {
  return {"wheat-plots", "orchard", "lettuce-pots", "pasture", "cabbage-strip", "maize-rows"};
}

void writeSynthTruthCsv(const WheatPlotsScene& scene, const std::string& path) {
  std::ostringstream s;
  s << "plot_id,row,col,center_x,center_y,height,p99_height,x1,y1,x2,y2,x3,y3,x4,y4,p99_points_height\n";
  for (const PlotTruth& t : scene.plots) {
    s << t.id << ',' << t.row << ',' << t.col << ',' << num(t.centre.x()) << ',' << num(t.centre.y()) << ','
      << num(t.heightM) << ',' << num(t.p99HeightM);
    corners(s, t.corners);
    s << ',' << num(t.p99PointsHeightM) << '\n';
  }
  writeText(path, s.str());
}

void writeSynthTruthCsv(const OrchardScene& scene, const std::string& path) {
  std::ostringstream s;
  s << "furrow,tree,x,y,height,crown_diameter\n";
  for (const TreeTruth& t : scene.trees)
    s << t.furrow << ',' << t.tree << ',' << num(t.centre.x()) << ',' << num(t.centre.y()) << ',' << num(t.heightM)
      << ',' << num(t.crownDiameterM) << '\n';
  writeText(path, s.str());
}

void writeSynthTruthCsv(const LettucePotsScene& scene, const std::string& path) {
  std::ostringstream s;
  s << "plant_id,x,y,height,crown_width\n";
  for (const LettuceTruth& t : scene.plants)
    s << t.id << ',' << num(t.centre.x()) << ',' << num(t.centre.y()) << ',' << num(t.heightM) << ','
      << num(t.crownWidthM) << '\n';
  writeText(path, s.str());
}

void writeSynthTruthCsv(const PastureScene& scene, const std::string& path) {
  std::ostringstream s;
  s << "week,mean_height,p99_height,x1,y1,x2,y2,x3,y3,x4,y4\n";
  s << scene.week << ',' << num(scene.meanHeightM) << ',' << num(scene.p99HeightM);
  corners(s, scene.region);
  s << '\n';
  writeText(path, s.str());
}

void writeSynthTruthCsv(const CabbageStripScene& scene, const std::string& path) {
  std::ostringstream s;
  s << "plant_id,row,x,y\n";
  for (size_t i = 0; i < scene.plants.size(); ++i)
    s << i + 1 << ',' << scene.plantRow[i] << ',' << num(scene.plants[i].x()) << ',' << num(scene.plants[i].y())
      << '\n';
  writeText(path, s.str());
}

void writeSynthTruthCsv(const MaizeRowsScene& scene, const std::string& path) {
  std::ostringstream s;
  s << "plant_id,row,x,y,z,height\n";
  for (size_t i = 0; i < scene.plants.size(); ++i) {
    const Eigen::Vector3d& p = scene.plants[i];
    s << i + 1 << ',' << scene.plantRow[i] << ',' << num(p.x()) << ',' << num(p.y()) << ',' << num(p.z()) << ','
      << num(scene.heightsM[i]) << '\n';
  }
  writeText(path, s.str());
}

}  // namespace cc

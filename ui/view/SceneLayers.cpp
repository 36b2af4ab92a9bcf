#include "view/SceneLayers.h"

#include <cmath>
#include <map>

#include "ProjectModel.h"

namespace cc::ui {

void drawZRef(const ProjectModel& model, Overlay& o) {
  o.clear();
  if (!model.hasMap()) return o.commit();
  const Map& map = *model.map();
  for (const auto& p : model.project().zref.points) o.marker(p - map.offset, colours::orange);
  if (const GroundModel* g = model.ground()) {
    const Bounds b = localBounds(map);
    // A wire grid (about 12 cells across) shows the plane without hiding the points below it.
    const double span = std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y());
    const double raw = span / 12, decade = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / decade > 5 ? 10 * decade : raw / decade > 2 ? 5 * decade : 2 * decade;
    auto at = [&](double x, double y) { return Eigen::Vector3d(x, y, g->groundZAt(x, y)); };
    const Rgb c{110, 170, 255};
    for (double x = b.min.x(); x <= b.max.x() + 1e-9; x += step) o.segment(at(x, b.min.y()), at(x, b.max.y()), c);
    for (double y = b.min.y(); y <= b.max.y() + 1e-9; y += step) o.segment(at(b.min.x(), y), at(b.max.x(), y), c);
  }
  o.commit();
}

void drawTrees(const ProjectModel& model, Overlay& o, double z) {
  o.clear();
  if (!model.hasMap()) return o.commit();
  const Eigen::Vector2d off = model.map()->offset.head<2>();
  const auto& trees = model.project().trees;
  const TreeMetrics& m = model.treeMetrics();
  auto at = [&](const Eigen::Vector2d& original) {
    const Eigen::Vector2d l = original - off;
    return Eigen::Vector3d(l.x(), l.y(), z);
  };
  for (size_t k = 0; k < trees.size(); ++k) {
    const bool selected = static_cast<int>(k) == model.selectedTree();
    o.cross(at(trees[k].centre), 0.3, colours::yellow);
    o.circle(at(trees[k].centre), trees[k].radiusM, selected ? colours::cyan : colours::red);
    if (k < m.trees.size()) {
      o.label(at(trees[k].centre) + Eigen::Vector3d(0.35, 0.2, 0),
              QString("F%1 T%2").arg(m.trees[k].furrow).arg(m.trees[k].tree));
    }
  }
  std::map<int, size_t> last;
  for (size_t k = 0; k < trees.size(); ++k) {
    auto it = last.find(trees[k].furrow);
    if (it != last.end()) o.dashed(at(trees[it->second].centre), at(trees[k].centre), 0.4, 0.3, colours::red);
    last[trees[k].furrow] = k;
  }
  const Rgb lineColour{225, 225, 225};
  for (size_t f = 0; f < m.furrows.size(); ++f) {
    const FurrowRow& fr = m.furrows[f];
    if (!fr.hasLine) continue;
    // Extend the line a little past the end trees, dotted as in seed 002.
    const Eigen::Vector2d u = (fr.lineEnd - fr.lineStart).normalized();
    o.dashed(at(fr.lineStart - 2.0 * u), at(fr.lineEnd + 2.0 * u), 0.12, 0.25, lineColour);
    if (f + 1 < m.furrows.size() && std::isfinite(fr.furrowToNextM) && m.furrows[f + 1].hasLine) {
      const FurrowRow& nx = m.furrows[f + 1];
      const Eigen::Vector2d mid = 0.5 * (fr.lineStart + fr.lineEnd);
      const Eigen::Vector2d v = (nx.lineEnd - nx.lineStart).normalized();
      const Eigen::Vector2d foot = nx.lineStart + (mid - nx.lineStart).dot(v) * v;
      o.dashed(at(mid), at(foot), 0.3, 0.2, colours::green);
      o.label(at(0.5 * (mid + foot)) + Eigen::Vector3d(0.3, 0, 0), QString("%1 m").arg(fr.furrowToNextM, 0, 'f', 2));
    }
  }
  o.commit();
}

void drawPlots(const ProjectModel& model, Overlay& o, double z) {
  o.clear();
  if (!model.hasMap() || !model.plotGrid()) return o.commit();
  const Eigen::Vector2d off = model.map()->offset.head<2>();
  auto at = [&](const Eigen::Vector2d& original) {
    const Eigen::Vector2d l = original - off;
    return Eigen::Vector3d(l.x(), l.y(), z);
  };
  std::string selectedId;
  const auto& plots = model.plotTable().plots;
  if (model.selectedPlot() >= 0 && model.selectedPlot() < static_cast<int>(plots.size()))
    selectedId = plots[model.selectedPlot()].cell.id;
  const Rgb disabledColour{140, 140, 140};
  for (const PlotCell& c : plotCells(*model.plotGrid())) {
    if (!c.enabled) {
      for (int k = 0; k < 4; ++k) o.dashed(at(c.corners[k]), at(c.corners[(k + 1) % 4]), 0.3, 0.3, disabledColour);
      o.dashed(at(c.corners[0]), at(c.corners[2]), 0.3, 0.3, disabledColour);
      o.dashed(at(c.corners[1]), at(c.corners[3]), 0.3, 0.3, disabledColour);
      o.label(at(c.centre), QString::fromStdString(c.id) + " off");
      continue;
    }
    std::vector<Eigen::Vector3d> ring;
    for (const Eigen::Vector2d& p : c.corners) ring.push_back(at(p));
    // The selected outline is drawn slightly higher so it stays on top of its neighbours' shared edges.
    if (c.id == selectedId) {
      for (auto& p : ring) p.z() += 0.02;
      o.polyline(ring, true, colours::cyan);
    } else {
      o.polyline(ring, true, colours::orange);
    }
    o.label(at(c.centre), QString::fromStdString(c.id));
  }
  o.commit();
}

}  // namespace cc::ui

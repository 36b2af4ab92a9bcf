// Which plots and trees the user's annotations fall on, and the table columns that follow from it.
#include "cropcloud/annotations.h"

#include <algorithm>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/plots.h"

namespace cc {

const char* const kAnnotationColumnNames[3] = {"annotations", "note", "flag"};

namespace {

// Positive when b lies to the left of the directed edge a0 -> a1.
double side(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = a1 - a0, d = b - a0;
  return e.x() * d.y() - e.y() * d.x();
}

Ring discRing(const Eigen::Vector2d& c, double r, int n) {
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    ring.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return ring;
}

bool polygonFallsOn(const Ring& annotation, const Ring& shape, double minFraction) {
  const double a = std::abs(ringArea(annotation)), s = std::abs(ringArea(shape));
  return overlapArea(annotation, shape) >= minFraction * std::min(a, s);
}

}  // namespace

double overlapArea(const Ring& subject, const Ring& convex) {
  if (subject.size() < 3 || convex.size() < 3) return 0;
  // Relative to one vertex: UTM-sized coordinates would lose their millimetres in the cross products.
  const Eigen::Vector2d o = convex.front();
  Ring clip, poly;
  for (const auto& p : convex) clip.push_back(p - o);
  for (const auto& p : subject) poly.push_back(p - o);
  if (ringArea(clip) < 0) std::reverse(clip.begin(), clip.end());
  for (size_t e = 0; e < clip.size() && !poly.empty(); ++e) {
    const Eigen::Vector2d& a0 = clip[e];
    const Eigen::Vector2d& a1 = clip[(e + 1) % clip.size()];
    Ring out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& p = poly[i];
      const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
      const double sp = side(a0, a1, p), sq = side(a0, a1, q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    poly = std::move(out);
  }
  return poly.size() < 3 ? 0 : std::abs(ringArea(poly));
}

void validateAnnotation(const Annotation& a) {
  for (const auto& v : a.vertices)
    if (!v.allFinite()) throwUsage("annotation", "a vertex is not finite");
  if (a.kind == "marker") {
    if (a.vertices.size() != 1) throwUsage("annotation", "a marker needs exactly one vertex");
  } else if (a.kind == "polygon") {
    if (a.vertices.size() < 3) throwUsage("annotation", "a polygon needs at least three vertices");
    if (std::abs(ringArea(a.vertices)) <= 0) throwUsage("annotation", "the polygon has no area");
  } else {
    throwUsage("annotation", "unknown kind '" + a.kind + "' (marker or polygon)");
  }
}

std::vector<std::vector<int>> annotationsOnPlots(const std::vector<Annotation>& annotations,
                                                 const std::vector<PlotCell>& cells,
                                                 const AnnotationMatchParams& params) {
  std::vector<std::vector<int>> on(cells.size());
  for (size_t c = 0; c < cells.size(); ++c) {
    const Ring box(cells[c].corners.begin(), cells[c].corners.end());
    for (size_t k = 0; k < annotations.size(); ++k) {
      const Annotation& a = annotations[k];
      if (a.vertices.empty()) continue;
      const bool hit = a.kind == "marker" ? pointInRing(box, a.vertices[0].x(), a.vertices[0].y())
                                          : polygonFallsOn(a.vertices, box, params.minOverlapFraction);
      if (hit) on[c].push_back(static_cast<int>(k));
    }
  }
  return on;
}

std::vector<std::vector<int>> annotationsOnTrees(const std::vector<Annotation>& annotations,
                                                 const std::vector<TreeMark>& trees,
                                                 const AnnotationMatchParams& params) {
  std::vector<std::vector<int>> on(trees.size());
  for (size_t t = 0; t < trees.size(); ++t) {
    const Ring disc = discRing(trees[t].centre, trees[t].radiusM, std::max(8, params.discSegments));
    for (size_t k = 0; k < annotations.size(); ++k) {
      const Annotation& a = annotations[k];
      if (a.vertices.empty()) continue;
      const bool hit = a.kind == "marker" ? (a.vertices[0] - trees[t].centre).norm() <= trees[t].radiusM
                                          : polygonFallsOn(a.vertices, disc, params.minOverlapFraction);
      if (hit) on[t].push_back(static_cast<int>(k));
    }
  }
  return on;
}

AnnotationColumns annotationColumns(const std::vector<Annotation>& annotations, const std::vector<int>& on,
                                    const ItemNote& own) {
  AnnotationColumns c;
  std::vector<std::string> seen;
  for (int k : on) {
    const std::string& label = annotations.at(static_cast<size_t>(k)).label;
    if (label.empty() || std::find(seen.begin(), seen.end(), label) != seen.end()) continue;
    if (!seen.empty()) c.labels += "; ";
    c.labels += label;
    seen.push_back(label);
  }
  c.note = own.note;
  c.flag = own.flagged ? "1" : "0";
  return c;
}

std::vector<AnnotationColumns> treeAnnotationColumns(const Project& project, const AnnotationMatchParams& params) {
  const auto on = annotationsOnTrees(project.annotations, project.trees, params);
  std::vector<AnnotationColumns> out;
  for (size_t t = 0; t < project.trees.size(); ++t)
    out.push_back(annotationColumns(project.annotations, on[t],
                                    ItemNote{project.trees[t].note, project.trees[t].flagged}));
  return out;
}

std::vector<AnnotationColumns> plotAnnotationColumns(const Project& project, const PlotTable& table,
                                                     const AnnotationMatchParams& params) {
  std::vector<PlotCell> cells;
  for (const PlotMeasurement& m : table.plots) cells.push_back(m.cell);
  const auto on = annotationsOnPlots(project.annotations, cells, params);
  std::vector<AnnotationColumns> out;
  for (size_t c = 0; c < cells.size(); ++c) {
    const auto it = project.plotNotes.find(cells[c].id);
    out.push_back(annotationColumns(project.annotations, on[c], it == project.plotNotes.end() ? ItemNote{} : it->second));
  }
  return out;
}

void joinAnnotations(PlotTable& table, const Project& project, const AnnotationMatchParams& params) {
  const auto cols = plotAnnotationColumns(project, table, params);
  const size_t base = table.designColumns.size();
  table.designColumns.insert(table.designColumns.end(), std::begin(kAnnotationColumnNames),
                             std::end(kAnnotationColumnNames));
  for (size_t i = 0; i < table.plots.size(); ++i) {
    std::vector<std::string>& d = table.plots[i].design;
    d.resize(base);
    d.insert(d.end(), {cols[i].labels, cols[i].note, cols[i].flag});
  }
}

}  // namespace cc

// Annotations of a field (issue 5 tool 5): markers and polygons with a label ("lodging", "missing plants",
// "flooded") and a note, placed by the user over the map; which plots and trees each one falls on, the columns they
// add to the plot and tree tables (the same text in the GUI and in `cropcloud-cli run`), and their GeoJSON export.
// All coordinates are in the map's ORIGINAL frame.
#pragma once
#include <string>
#include <vector>

#include "cropcloud/geo.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/project.h"

namespace cc {
struct PlotTable;

struct AnnotationMatchParams {
  // A polygon falls on a plot (or a tree's canopy disc) when their overlap covers at least this share of the smaller
  // of the two: a lodging polygon drawn over several plots tags each plot it mostly covers, and a small patch of
  // missing plants drawn inside one plot tags that plot, while a polygon grazing a neighbour's edge does not.
  double minOverlapFraction = 0.5;
  int discSegments = 96;  // a canopy disc as a regular polygon (area within 0.1 % of the circle's)
};

// The area of a ring (any simple polygon, either orientation) inside a convex ring, m^2 (Sutherland-Hodgman; the
// zero-width bridges it leaves for a concave subject add no area).
double overlapArea(const Ring& subject, const Ring& convex);
// Throws Usage when the annotation cannot be used: unknown kind, a marker without exactly one vertex, a polygon with
// fewer than 3 vertices or zero area, non-finite coordinates.
void validateAnnotation(const Annotation& a);

// For every cell (in the order given), the indices of the annotations on it, ascending: a marker inside the cell's
// box, a polygon overlapping it by the rule above.
std::vector<std::vector<int>> annotationsOnPlots(const std::vector<Annotation>& annotations,
                                                 const std::vector<PlotCell>& cells,
                                                 const AnnotationMatchParams& params = {});
// For every tree, the indices of the annotations on its canopy disc (centre, radiusM): a marker within the radius, a
// polygon overlapping the disc by the rule above.
std::vector<std::vector<int>> annotationsOnTrees(const std::vector<Annotation>& annotations,
                                                 const std::vector<TreeMark>& trees,
                                                 const AnnotationMatchParams& params = {});

// The three columns a plot or tree row gets: the labels of the annotations on it (distinct, in annotation order,
// joined by "; "; unlabelled annotations are skipped), its own note, and its flag ("1" or "0").
struct AnnotationColumns {
  std::string labels, note, flag;
};
extern const char* const kAnnotationColumnNames[3];  // "annotations", "note", "flag"
AnnotationColumns annotationColumns(const std::vector<Annotation>& annotations, const std::vector<int>& on,
                                    const ItemNote& own);
// One entry per tree of project.trees.
std::vector<AnnotationColumns> treeAnnotationColumns(const Project& project, const AnnotationMatchParams& params = {});
// One entry per plot of table.plots (its notes from project.plotNotes by plot id).
std::vector<AnnotationColumns> plotAnnotationColumns(const Project& project, const PlotTable& table,
                                                     const AnnotationMatchParams& params = {});
// Appends the three columns to table.designColumns and every plot's design values, so the wide CSV and the plots
// GeoJSON carry them (the GUI's CSV export and `run` both go through this).
void joinAnnotations(PlotTable& table, const Project& project, const AnnotationMatchParams& params = {});

// A FeatureCollection: a Point per marker, a Polygon per polygon (ring closed), properties id (1-based, in project
// order), kind, label, note. crs as in writeGeoJsonRegions. Full double precision.
std::string annotationsGeoJson(const std::vector<Annotation>& annotations, const std::string& crs = {});
void writeAnnotationsGeoJson(const std::vector<Annotation>& annotations, const std::string& path,
                             const std::string& crs = {});  // atomic

}  // namespace cc

// Regions of a field: polygons in the original frame (plots, a pasture sward, a user's lasso), read from and
// written to GeoJSON, and a 2D grid index of a map's points for fast region, circle and box queries (seeds 000,
// 002: per-plot heights, cylinders above trees). Polygons hold original-frame doubles; queries convert to local.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "cropcloud/map.h"
#include "cropcloud/progress.h"

namespace cc {

using Ring = std::vector<Eigen::Vector2d>;  // closed implicitly (last vertex need not repeat the first)

// One polygon with optional holes. Original frame (x, y), metres.
struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

// A GeoJSON feature reduced to what cropcloud uses: an id, one or more polygons, flat properties.
struct Region {
  std::string id;                 // property plot_id, id or name (first present), else the feature index
  std::vector<Polygon> polygons;  // a Polygon feature has one, a MultiPolygon several
  std::vector<std::pair<std::string, std::string>> properties;  // other properties, as JSON text
};

// Reads a GeoJSON FeatureCollection of Polygon/MultiPolygon features (a lone Feature or geometry is accepted).
// Throws Input errors naming the feature for anything else (points, lines, rings with < 3 vertices, NaN).
std::vector<Region> readGeoJsonRegions(const std::string& path);
// Writes regions as a FeatureCollection (atomically). properties values are written as strings unless they parse
// as JSON numbers. crs (the map's, when known) is written as a "crs" member of type "name" when it is an EPSG
// code or URN; other CRS text goes to a "crs_wkt" member.
void writeGeoJsonRegions(const std::vector<Region>& regions, const std::string& path, const std::string& crs = {});

// Even-odd point-in-polygon (holes excluded). Points on an edge count as inside or outside arbitrarily.
bool pointInRing(const Ring& ring, double x, double y);
bool pointInPolygon(const Polygon& poly, double x, double y);
// Signed area (counter-clockwise positive) and area centroid of a ring.
double ringArea(const Ring& ring);
Eigen::Vector2d ringCentroid(const Ring& ring);
// Area-weighted centroid of a region's outer rings (holes ignored), original frame.
Eigen::Vector2d regionCentroid(const Region& region);

// A 2D uniform grid over the (x, y) of a map's points (local frame), built once in O(n) (counting sort) and queried
// many times: the index object the GUI keeps while the user edits trees or plots. Holds 4 bytes per indexed
// point plus 4 per cell. The map must outlive the index and must not change.
class XYGridIndex {
 public:
  XYGridIndex() = default;
  // Indexes idx (all points when idx is null). cellM <= 0 picks a cell holding ~16 points on average.
  XYGridIndex(const Map& map, const Indices* idx = nullptr, double cellM = 0);

  // Calls f(pointIndex) for every indexed point with local x in [x0, x1] and y in [y0, y1].
  void forEachInBox(double x0, double y0, double x1, double y1, const std::function<void(uint32_t)>& f) const;
  // Indexed points within radius of (cx, cy) in XY (local frame), in ascending index order.
  Indices inCircle(double cx, double cy, double radiusM) const;
  // Indexed points inside the polygon (original frame), in grid-cell order (deterministic; sorting 3 M indices
  // for 120 plots would cost more than the lookup). inRegion merges several polygons in ascending index order.
  Indices inPolygon(const Polygon& polyOriginal) const;
  Indices inRegion(const Region& regionOriginal) const;

  size_t size() const { return order_.size(); }
  double cellM() const { return cell_; }

 private:
  const Map* map_ = nullptr;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> start_;  // nx*ny + 1 offsets into order_
  std::vector<uint32_t> order_;  // point indices grouped by cell
};

// Points of idx inside the polygon (original frame); a bbox prefilter then the ring test. For many regions over
// one map build an XYGridIndex once instead.
Indices pointsInPolygon(const Map& map, const Indices& idx, const Polygon& polyOriginal);

// The points of every region (original frame; a point inside any of a region's polygons, holes excluded, as
// pointsInPolygon decides) in one pass over the map, without an index: each cell of a raster over the regions
// knows the regions that cover it wholly and those whose edges cross it, and only points in crossed cells take the
// ring test. One Indices per region, ascending; a region with no polygon or no point gets an empty one. Parallel
// over parts of the map (threads 0 = every core), merged in point order: the result does not depend on threads.
// Throws Usage for a polygon with fewer than 3 vertices or a non-finite vertex.
std::vector<Indices> pointsInRegions(const Map& map, const std::vector<Region>& regionsOriginal,
                                     Progress& progress = noProgress(), unsigned threads = 0);

}  // namespace cc

#include "cropcloud/ground_quality.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cropcloud/error.h"
#include "ground/plane_fit.h"

namespace cc {
namespace {

double percentile(std::vector<double>& v, double pct) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(pct / 100.0 * double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

// Least-squares plane of 3-D points (centred for precision): unit normal facing +z, and the centroid.
bool bestPlane(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& normal, Eigen::Vector3d& centroid) {
  if (pts.size() < 3) return false;
  centroid = Eigen::Vector3d::Zero();
  for (const auto& p : pts) centroid += p;
  centroid /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - centroid) * (p - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (!(es.eigenvalues()(1) > 1e-18)) return false;  // collinear
  normal = es.eigenvectors().col(0);
  if (normal.z() < 0) normal = -normal;
  return true;
}

std::string percent(double share) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f %%", 100 * share);
  return b;
}

std::string degrees(double d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f deg", d);
  return b;
}

// Rises are measured between soil-bearing nodes this many cells apart: over 1 cell (2 point spacings) the noise of
// dense scans (5 cm on 2 cm cells) rises 1:1 between 6.6 % of the nodes of a synthetic wheat trial; over 3 cells the
// synthetic fields stay at or below 1.7 % at any density and noise tried, the real ALS files at 0, while the soil-free
// scans (segmented potted maize and lettuce, a field maize TLS scan, synthetic orchards and pots without their soil)
// read 9-33 %.
constexpr int kSteepStepNodes = 3;

// Share of soil-bearing nodes (nearest to a ground point) of a grid model that rise more than 1:1 to the soil-bearing
// node kSteepStepNodes further along x or y; tilt (optional) of the best plane through those nodes.
double gridSteepShare(const Map& map, const Indices& idx, const GroundModel& g, double* tiltDeg) {
  if (g.nx <= 0 || g.ny <= 0 || g.gridZ.empty()) return 0;
  std::vector<uint8_t> bearing(size_t(g.nx) * g.ny, 0);
  for (uint32_t i : idx) {
    if (i >= g.isGround.size() || !g.isGround[i]) continue;
    const auto& p = map.points[i];
    const int a = std::clamp(int(std::lround((p.x() - g.x0) / g.cellM)), 0, g.nx - 1);
    const int b = std::clamp(int(std::lround((p.y() - g.y0) / g.cellM)), 0, g.ny - 1);
    bearing[size_t(b) * g.nx + a] = 1;
  }
  // A rise counts when it is steeper than 1:1 and larger than the ground's own noise could make it.
  const int step = kSteepStepNodes;
  const double rise = std::max(step * g.cellM, 4 * g.residualRms);
  std::vector<Eigen::Vector3d> nodes;
  size_t pairs = 0, steep = 0;
  for (int b = 0; b < g.ny; ++b)
    for (int a = 0; a < g.nx; ++a) {
      const size_t k = size_t(b) * g.nx + a;
      if (!bearing[k]) continue;
      if (tiltDeg) nodes.emplace_back(g.x0 + a * g.cellM, g.y0 + b * g.cellM, g.gridZ[k]);
      for (const auto& [da, db] : {std::pair{step, 0}, std::pair{0, step}}) {
        if (a + da >= g.nx || b + db >= g.ny) continue;
        const size_t k2 = size_t(b + db) * g.nx + a + da;
        if (!bearing[k2]) continue;
        ++pairs;
        steep += std::abs(double(g.gridZ[k2]) - double(g.gridZ[k])) > rise;
      }
    }
  Eigen::Vector3d n, c;
  if (tiltDeg && bestPlane(nodes, n, c)) *tiltDeg = std::acos(std::clamp(std::abs(n.z()), 0.0, 1.0)) * 180 / M_PI;
  return pairs ? double(steep) / double(pairs) : 0.0;
}

// The outline's emptiness is read on cells of this many local point spacings (64 points a cell where the scan has
// points): wide enough that a scan with its soil leaves few cells empty (at most 0.3 % on the synthetic fields,
// 0-14 % on the real ALS tiles, whose empty cells are water and other unsampled patches), narrow enough to see the
// gaps between a plant's leaves (leaves 1.5-3 cm wide, sampled every mm).
constexpr double kOutlineCellSpacings = 8;
// The spacing is the local one, read on a kOutlineBlocks x kOutlineBlocks grid of blocks over the scan: a
// terrestrial scan from one station samples the soil every millimetre at its foot and every 10-30 cm at 12 m, and
// cells of 8 of its mean spacings left 92 % of a generated single-station maize field "empty".
constexpr int kOutlineBlocks = 16;

// Share of the scan's outline (the convex hull of the blocks holding points) that holds no point, by area: each
// block inside the outline counts by the share of its cells (kOutlineCellSpacings of its own spacing wide) that are
// empty, a block without a point counts whole. Soil is a continuous surface under and between the plants: a scan
// that has it holds points all over its outline. A scan whose soil was removed holds points only where the plants
// stand: the gaps between a segmented plant's leaves, or between the crowns of an orchard without its soil, are
// empty.
double outlineEmptyShare(const Map& map, const Indices& idx) {
  if (idx.size() < 3) return 0;
  float lox = INFINITY, loy = INFINITY, hix = -INFINITY, hiy = -INFINITY;
  for (uint32_t i : idx) {
    const auto& p = map.points[i];
    lox = std::min(lox, p.x()), hix = std::max(hix, p.x()), loy = std::min(loy, p.y()), hiy = std::max(hiy, p.y());
  }
  const double side = std::max({double(hix - lox), double(hiy - loy), 1e-9}) / kOutlineBlocks;
  const int nb = kOutlineBlocks;
  auto blockOf = [&](const Eigen::Vector3f& p) {
    const int bx = std::min(int((p.x() - lox) / side), nb - 1), by = std::min(int((p.y() - loy) / side), nb - 1);
    return size_t(by) * nb + size_t(bx);
  };
  std::vector<size_t> count(size_t(nb) * nb, 0);
  for (uint32_t i : idx) ++count[blockOf(map.points[i])];
  // A block's spacing: the area of its occupied sub-cells (kSub x kSub a block) over its points, so that a block half
  // filled (a leaf's edge, the rim of a hole) reads the spacing of its filled half; its cells are
  // kOutlineCellSpacings of them wide.
  constexpr int kSub = 16;
  std::vector<uint8_t> sub(count.size() * kSub * kSub, 0);
  auto local = [&](const Eigen::Vector3f& p, size_t b, int k) {
    const double u = (p.x() - lox) / side - double(b % nb), v = (p.y() - loy) / side - double(b / nb);
    return size_t(std::clamp(int(v * k), 0, k - 1)) * size_t(k) + size_t(std::clamp(int(u * k), 0, k - 1));
  };
  for (uint32_t i : idx) {
    const size_t b = blockOf(map.points[i]);
    sub[b * kSub * kSub + local(map.points[i], b, kSub)] = 1;
  }
  std::vector<int> cells(count.size());
  std::vector<size_t> first(count.size() + 1, 0);
  for (size_t b = 0; b < count.size(); ++b) {
    size_t filled = 0;
    for (size_t c = 0; c < size_t(kSub * kSub); ++c) filled += sub[b * kSub * kSub + c];
    const double spacing = count[b] ? side / kSub * std::sqrt(double(filled) / double(count[b])) : side;
    cells[b] = std::clamp(int(side / (kOutlineCellSpacings * spacing)), 1, 64);
    first[b + 1] = first[b] + size_t(cells[b]) * size_t(cells[b]);
  }
  std::vector<uint8_t> occ(first.back(), 0);
  for (uint32_t i : idx) {
    const auto& p = map.points[i];
    const size_t b = blockOf(p);
    occ[first[b] + local(p, b, cells[b])] = 1;
  }
  // Convex hull of the occupied blocks' indices (monotone chain, counter-clockwise).
  std::vector<Eigen::Vector2d> pts;
  for (int a = 0; a < nb; ++a)  // in (x, y) order, as the chain needs them
    for (int b = 0; b < nb; ++b)
      if (count[size_t(b) * nb + a]) pts.emplace_back(a, b);
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  if (pts.size() < 3) return 0;
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  if (hull.size() < 3) return 0;  // the occupied blocks lie on a line: no outline to be empty
  // Row by row, the hull's span in x; the blocks within it are inside the outline.
  double inside = 0, empty = 0;
  for (int b = 0; b < nb; ++b) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t e = 0; e < hull.size(); ++e) {
      const Eigen::Vector2d &p = hull[e], &q = hull[(e + 1) % hull.size()];
      if (b < std::min(p.y(), q.y()) || b > std::max(p.y(), q.y())) continue;
      const double x = p.y() == q.y() ? p.x() : p.x() + (b - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
      lo = std::min({lo, x, p.y() == q.y() ? q.x() : x}), hi = std::max({hi, x, p.y() == q.y() ? q.x() : x});
    }
    if (!(hi >= lo)) continue;
    for (int a = std::max(0, int(std::ceil(lo - 1e-9))); a <= std::min(nb - 1, int(std::floor(hi + 1e-9))); ++a) {
      const size_t blk = size_t(b) * nb + size_t(a);
      const size_t n = size_t(cells[blk]) * size_t(cells[blk]);
      size_t full = 0;
      for (size_t c = first[blk]; c < first[blk] + n; ++c) full += occ[c];
      inside += 1, empty += 1 - double(full) / double(n);
    }
  }
  return inside > 0 ? empty / inside : 0.0;
}

}  // namespace

GroundQuality assessGround(const Map& map, const Indices& idx, const GroundModel& g, const GroundSanityParams& sp,
                           Progress& progress, const GroundModel* lowestSurface) {
  GroundQuality q;
  q.method = g.method;
  q.points = idx.size();
  q.residualM = g.residualRms;
  if (idx.empty()) {
    q.problem = "no points to fit a ground to";
    return q;
  }
  auto isGround = [&](uint32_t i) { return i < g.isGround.size() && g.isGround[i]; };
  for (uint32_t i : idx) q.groundPoints += isGround(i);
  q.groundShare = double(q.groundPoints) / double(q.points);

  // Footprint: the XY bounding box in about 50 x 50 cells; where the points are, and where the ground is.
  float lox = INFINITY, loy = INFINITY, hix = -INFINITY, hiy = -INFINITY;
  for (uint32_t i : idx) {
    const auto& p = map.points[i];
    lox = std::min(lox, p.x()), hix = std::max(hix, p.x()), loy = std::min(loy, p.y()), hiy = std::max(hiy, p.y());
  }
  const double w = std::max(double(hix - lox), 0.0), h = std::max(double(hiy - loy), 0.0);
  const double cell = std::max({std::sqrt(w * h / 2500.0), std::max(w, h) / 200.0, 1e-9});
  const int nx = int(w / cell) + 1, ny = int(h / cell) + 1;
  std::vector<uint8_t> foot(size_t(nx) * ny, 0);
  for (uint32_t i : idx) {
    const auto& p = map.points[i];
    const size_t c =
        size_t(std::min(int((p.y() - loy) / cell), ny - 1)) * nx + std::min(int((p.x() - lox) / cell), nx - 1);
    foot[c] |= uint8_t(1 | (isGround(i) ? 2 : 0));
  }
  size_t occupied = 0, soil = 0;
  for (uint8_t f : foot) occupied += (f & 1), soil += (f >> 1) & 1;
  q.footprintShare = occupied ? double(soil) / double(occupied) : 0.0;

  // Heights of all points and the ground points' relief about their own best plane (sampled on big maps).
  const size_t stride = std::max<size_t>(1, idx.size() / 200000);
  std::vector<double> heights;
  std::vector<Eigen::Vector3d> groundPts;
  for (size_t k = 0; k < idx.size(); k += stride) {
    heights.push_back(g.heightOf(map.points[idx[k]]));
    if (isGround(idx[k])) groundPts.push_back(map.points[idx[k]].cast<double>());
  }
  const size_t gstride = std::max<size_t>(1, q.groundPoints / 200000);
  if (groundPts.size() < 1000 && q.groundPoints > groundPts.size()) {  // sparse ground: take every ground point
    groundPts.clear();
    size_t n = 0;
    for (uint32_t i : idx)
      if (isGround(i) && (n++ % gstride) == 0) groundPts.push_back(map.points[i].cast<double>());
  }
  size_t below = 0;
  for (double hh : heights) below += hh < -3 * g.residualRms;
  q.belowShare = heights.empty() ? 0.0 : double(below) / double(heights.size());
  q.heightP99M = percentile(heights, 99);
  Eigen::Vector3d n, c;
  if (bestPlane(groundPts, n, c)) {
    std::vector<double> dist;
    dist.reserve(groundPts.size());
    for (const auto& p : groundPts) dist.push_back(n.dot(p - c));
    q.reliefM = percentile(dist, 95) - percentile(dist, 5);
  }

  if (g.kind == GroundModel::Kind::Plane) {
    q.tiltDeg = std::acos(std::clamp(std::abs(g.normal.z()), 0.0, 1.0)) * 180 / M_PI;
  } else {
    q.steepShare = gridSteepShare(map, idx, g, &q.tiltDeg);
  }
  // The scan's lowest surface: the local model without its close-range settling (which centres the surface in the
  // noise and smooths away the steps of leaves and crowns the check looks for: the thresholds were measured on the
  // plain lowest surface), fitted here unless the caller has it.
  if (lowestSurface) {
    q.lowestSurfaceSteepShare = gridSteepShare(map, idx, *lowestSurface, nullptr);
  } else {
    q.lowestSurfaceSteepShare = gridSteepShare(map, idx, detail::fitLowestSurface(map, idx, progress), nullptr);
  }

  q.outlineEmptyShare = outlineEmptyShare(map, idx);

  const std::string name = "the " + g.method + " ground";
  if (q.groundPoints == 0)
    q.problem = name + " holds no point";
  else if (q.groundShare > sp.maxGroundShare)
    q.problem = name + " took " + percent(q.groundShare) + " of the points as ground: nothing stands above it";
  else if (g.kind == GroundModel::Kind::Plane && q.tiltDeg > sp.maxTiltDeg)
    q.problem = name + " is tilted " + degrees(q.tiltDeg) + " from level (more than " + degrees(sp.maxTiltDeg) +
                "): it lies on a wall or a plant, not on the soil";
  else if (g.kind == GroundModel::Kind::Grid && q.tiltDeg > sp.maxGridTiltDeg)
    q.problem = name + " is tilted " + degrees(q.tiltDeg) +
                " from level on the whole: it lies on a wall or an "
                "upright plant, not on the soil";
  else if (q.lowestSurfaceSteepShare > sp.maxSteepShare)
    q.problem = "no soil surface in the scan: its lowest points rise more than 1:1 at " +
                percent(q.lowestSurfaceSteepShare) +
                " of the places where they were found (leaves or crowns, not "
                "soil: a scan without soil?), so the " +
                g.method + " ground cannot be the soil under the plants";
  else if (q.outlineEmptyShare > sp.maxOutlineEmptyShare && q.reliefM > sp.minEmptyOutlineRelief * std::max(w, h))
    q.problem = "no soil surface in the scan: " + percent(q.outlineEmptyShare) +
                " of its outline holds no point (soil would fill the gaps between and around the plants: a "
                "segmented plant or a scan whose soil was removed?), so the " +
                g.method + " ground cannot be the soil under the plants";
  else if (q.steepShare > sp.maxSteepShare)
    q.problem = name + " rises more than 1:1 at " + percent(q.steepShare) +
                " of its nodes: it follows the plants, "
                "not the soil";
  else if (q.footprintShare < sp.minFootprintShare)
    q.problem = name + " found soil in only " + percent(q.footprintShare) + " of the map's footprint";
  else if (q.belowShare > sp.maxBelowShare)
    q.problem = percent(q.belowShare) + " of the points lie below " + name + ": it is not the lowest surface";
  return q;
}

void requireSoilGround(const GroundQuality& q, const std::string& context) {
  if (q.problem.empty()) return;
  throwProcessing(context, q.problem,
                  "say where the soil is: a level (--zref Z, in the map's original frame) or picked soil points "
                  "(--zref-points CSV with x,y,z; in the desktop app: the Z-ref panel), or try another ground method");
}

GroundModel fitSoilGround(const Map& map, const Indices& idx, const std::string& method, const std::string& context,
                          Progress& progress, const GroundSanityParams& params) {
  GroundModel g = fitGroundByName(map, idx, method, progress);
  requireSoilGround(assessGround(map, idx, g, params, progress), context);
  return g;
}

GroundModel groundForHeights(const Map& map, const Indices& idx, const ZRef& zref, const std::string& fallbackMethod,
                             const std::string& context, std::vector<std::string>* notes, Progress& progress) {
  if (zref.mode == ZRef::Mode::Level || zref.mode == ZRef::Mode::Points) {
    GroundModel g = zrefPlane(zref, map);
    if (notes && !idx.empty()) {
      size_t below = 0;
      double lo = INFINITY, hi = -INFINITY;
      for (uint32_t i : idx) {
        const double h = g.heightOf(map.points[i]);
        below += h < 0;
        lo = std::min(lo, h), hi = std::max(hi, h);
      }
      const double share = double(below) / double(idx.size());
      if (share > 0.5)
        notes->push_back(percent(share) +
                         " of the points lie below the z-ref: is it the soil level, in the map's "
                         "original frame and unit?");
      else if (lo > 0 && lo > hi - lo)
        notes->push_back("the z-ref lies " + std::to_string(lo) +
                         " below the lowest point, further than the map is "
                         "tall: is it in the map's original frame and unit?");
    }
    return g;
  }
  const std::string method =
      zref.mode == ZRef::Mode::Ground && !zref.groundMethod.empty() ? zref.groundMethod : fallbackMethod;
  return fitSoilGround(map, idx, method, context, progress);
}

std::string groundQualityJson(const GroundQuality& q) {
  nlohmann::json j = {{"tilt_deg", q.tiltDeg},
                      {"ground_share", q.groundShare},
                      {"residual_rms", q.residualM},
                      {"footprint_share", q.footprintShare},
                      {"steep_share", q.steepShare},
                      {"lowest_surface_steep_share", q.lowestSurfaceSteepShare},
                      {"below_share", q.belowShare},
                      {"relief", q.reliefM},
                      {"outline_empty_share", q.outlineEmptyShare},
                      {"height_p99", q.heightP99M}};
  return j.dump();
}

}  // namespace cc

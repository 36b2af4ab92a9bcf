// zref (seed 002) and perimeter (seed 000's pasture) plane models.
#include <algorithm>
#include <array>
#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "ground/plane_fit.h"

namespace cc {
namespace {

bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
    const auto &pa = poly[a], &pb = poly[b];
    if ((pa.y() > p.y()) != (pb.y() > p.y()) &&
        p.x() < (pb.x() - pa.x()) * (p.y() - pa.y()) / (pb.y() - pa.y()) + pa.x())
      in = !in;
  }
  return in;
}

double distanceToOutline(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double best = INFINITY;
  for (size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
    const Eigen::Vector2d e = poly[a] - poly[b];
    const double len2 = e.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - poly[b]).dot(e) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (poly[b] + t * e - p).norm());
  }
  return best;
}

void checkTolerance(double tol) {
  if (!(tol > 0) || !std::isfinite(tol)) throwUsage("--tolerance", "the ground tolerance must be positive");
}

}  // namespace

GroundModel groundFromPicks(const Map& map, const Indices& idx, const std::vector<Eigen::Vector3d>& picks,
                            double groundToleranceM) {
  const std::string stage = "zref";
  checkTolerance(groundToleranceM);
  if (picks.empty()) throwUsage("--zref-points", "no z-ref points were picked", "pick at least one ground point");
  for (const auto& p : picks)
    if (!p.allFinite()) throwUsage("--zref-points", "a picked point has a NaN or infinite coordinate");
  GroundModel g;
  if (picks.size() < 3) {
    double z = 0;
    for (const auto& p : picks) z += p.z();
    g = planeModel(Eigen::Vector3d::UnitZ(), -z / double(picks.size()), stage);
  } else {
    const detail::LsqPlane lsq = detail::fitLsqPlane(picks, stage);
    g = planeModel(lsq.normal, lsq.d, stage);
  }
  detail::finishByTolerance(g, map, idx, groundToleranceM);
  return g;
}

GroundModel groundFromLevel(const Map& map, const Indices& idx, double zLocal, double groundToleranceM) {
  if (!std::isfinite(zLocal)) throwUsage("--zref", "the level z-ref is not a finite number");
  checkTolerance(groundToleranceM);
  GroundModel g = planeModel(Eigen::Vector3d::UnitZ(), -zLocal, "zref");
  detail::finishByTolerance(g, map, idx, groundToleranceM);
  return g;
}

GroundModel fitPerimeterPlane(const Map& map, const Indices& idx, const PerimeterParams& params,
                              Progress& progress) {
  const std::string stage = "perimeter";
  detail::requireSelection(map, idx, stage);
  checkTolerance(params.groundToleranceM);
  if (params.polygon.size() < 3) throwUsage("--polygon", "the perimeter polygon needs at least 3 vertices");
  for (const auto& v : params.polygon)
    if (!v.allFinite()) throwUsage("--polygon", "a polygon vertex is not finite");
  if (!(params.bandM > 0) || !std::isfinite(params.bandM))
    throwUsage("--band", "the perimeter band width must be a positive number of metres");
  Indices band;
  for (size_t k = 0; k < idx.size(); ++k) {
    if (k % 65536 == 0) progress.check(double(k) / idx.size(), "perimeter band");
    const Eigen::Vector2d p = map.points[idx[k]].head<2>().cast<double>();
    if (!insidePolygon(params.polygon, p) && distanceToOutline(params.polygon, p) <= params.bandM)
      band.push_back(idx[k]);
  }
  if (band.size() < 3)
    throwProcessing(stage, "only " + std::to_string(band.size()) + " points lie in the perimeter band",
                    "check that the polygon is in the map's frame and the band is wide enough");
  // A band is the soil around the sward only where it surrounds it: points on a few sides (or on the outline of
  // a map cropped to the region, where rounding puts some outside) give a plane through a corner.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& v : params.polygon) centre += v;
  centre /= double(params.polygon.size());
  constexpr int kSectors = 12;
  std::array<size_t, kSectors> perSector{};
  for (uint32_t i : band) {
    const Eigen::Vector2d d = map.points[i].head<2>().cast<double>() - centre;
    const int s = std::clamp(int((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * kSectors), 0, kSectors - 1);
    ++perSector[size_t(s)];
  }
  const size_t minPerSector = std::max<size_t>(3, band.size() / (10 * kSectors));
  const int covered = int(std::count_if(perSector.begin(), perSector.end(), [&](size_t n) { return n >= minPerSector; }));
  if (covered < kSectors / 2)
    throwProcessing(stage, "the perimeter band holds soil on " + std::to_string(covered) + " of " +
                               std::to_string(kSectors) + " sides around the region (" + std::to_string(band.size()) +
                               " points): it does not surround it",
                    "the map must hold the mowed band around the region; without it give the soil level (--zref)");
  const detail::LsqPlane lsq = detail::fitLsqPlane(map, band, stage);
  GroundModel g = planeModel(lsq.normal, lsq.d, stage);
  Indices ground;
  for (uint32_t i : band)
    if (std::abs(g.heightOf(map.points[i])) <= params.groundToleranceM) ground.push_back(i);
  detail::finishModel(g, map, ground);
  return g;
}

}  // namespace cc

#include "view/GrowthLayer.h"

#include <algorithm>
#include <cmath>

#include "ProjectModel.h"
#include "cropcloud/geo.h"
#include "cropcloud/growth.h"

namespace cc::ui {
namespace {
// The ring pushed outwards by w (mitred corners, capped at 3 w so a sharp spike stays on screen): the band's outer
// edge. Exact for convex regions; for concave ones a guide, since the band itself is a distance test.
std::vector<Eigen::Vector2d> grown(const Ring& ring, double w) {
  const double sign = ringArea(ring) >= 0 ? 1.0 : -1.0;  // outward is to the right of a counter-clockwise edge
  const size_t n = ring.size();
  std::vector<Eigen::Vector2d> out;
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = ring[(k + n - 1) % n], b = ring[k], c = ring[(k + 1) % n];
    auto normal = [&](const Eigen::Vector2d& e) {
      const double len = e.norm();
      return Eigen::Vector2d(sign * e.y() / len, -sign * e.x() / len);
    };
    const Eigen::Vector2d n1 = normal(b - a), n2 = normal(c - b);
    Eigen::Vector2d m = n1 + n2;
    const double len = m.norm();
    if (len < 1e-9 || !std::isfinite(len)) {
      out.push_back(b + w * n1);
      continue;
    }
    m /= len;
    const double cosHalf = std::max(m.dot(n1), 1.0 / 3.0);
    out.push_back(b + (w / cosHalf) * m);
  }
  return out;
}
}  // namespace

void drawGrowthRegion(const ProjectModel& model, Overlay& o, double z) {
  o.clear();
  const auto& region = model.project().growthRegion;
  if (!model.hasMap() || region.size() < 3) return o.commit();
  const Eigen::Vector2d off = model.map()->offset.head<2>();
  auto at = [&](const Eigen::Vector2d& original) {
    const Eigen::Vector2d l = original - off;
    return Eigen::Vector3d(l.x(), l.y(), z);
  };
  std::vector<Eigen::Vector3d> ring;
  for (const auto& v : region) ring.push_back(at(v));
  o.polyline(ring, true, colours::white);
  const double w = projectPastureParams(model.project()).perimeterWidthM;
  const std::vector<Eigen::Vector2d> band = grown(region, w);
  for (size_t k = 0; k < band.size(); ++k)
    o.dashed(at(band[k]), at(band[(k + 1) % band.size()]), 0.25, 0.2, colours::white);
  o.label(at(ringCentroid(region)), QObject::tr("growth region"));
  o.commit();
}

}  // namespace cc::ui

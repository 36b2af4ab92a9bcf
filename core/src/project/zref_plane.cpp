// The project's z-ref (original frame) turned into the ground helper's zref models (local frame).
#include "cropcloud/error.h"
#include "cropcloud/project.h"

namespace cc {

GroundModel zrefPlane(const ZRef& zref, const Map& map) {
  // No indices: the GUI and CLI only need the plane here, not the per-point ground flags.
  if (zref.mode == ZRef::Mode::Level) return groundFromLevel(map, {}, zref.levelZ - map.offset.z());
  if (zref.mode != ZRef::Mode::Points)
    throwUsage("zref", "the z-ref is not a level or picked points", "pick ground points or type a level");
  std::vector<Eigen::Vector3d> local;
  for (const auto& p : zref.points) local.push_back(p - map.offset);
  return groundFromPicks(map, {}, local);
}

}  // namespace cc

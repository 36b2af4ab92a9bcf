#include "tools/ZRefTool.h"

#include <algorithm>
#include <vector>

#include "ProjectModel.h"
#include "commands/ProjectCommands.h"

namespace cc::ui {

ZRefTool::ZRefTool(ProjectModel* model, QObject* parent) : Tool(parent), model_(model) {}

bool ZRefTool::press(const ViewEvent& ev) {
  if (!model_->hasMap() || !ev.valid) return false;
  int64_t id = ev.onPoint && !ev.topView ? ev.pointIndex : -1;
  if (ev.topView) {
    const double radius = std::max(0.25, 6 * ev.worldPerPixel);
    id = model_->loaded().index->lowestInDisc(ev.world.x(), ev.world.y(), radius);
  }
  if (id < 0) {
    emit message(tr("No map point under the click: click on the ground."));
    return true;
  }
  const Map& map = *model_->map();
  Eigen::Vector3d picked = map.toOriginal(map.points[static_cast<size_t>(id)]);
  if (ev.topView) {
    // The lowest point alone is biased low by the range noise: take the median of the ground layer near the
    // click (points within 0.25 m of the lowest) at the clicked x, y.
    const double radius = std::max(0.25, 6 * ev.worldPerPixel);
    const float low = map.points[static_cast<size_t>(id)].z();
    std::vector<float> zs;
    model_->loaded().index->forEachInDisc(ev.world.x(), ev.world.y(), radius, [&](uint32_t i) {
      if (map.points[i].z() <= low + 0.25f) zs.push_back(map.points[i].z());
    });
    std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
    picked = Eigen::Vector3d(ev.world.x(), ev.world.y(), zs[zs.size() / 2]) + map.offset;
  }
  ZRef z = model_->project().zref;
  if (z.mode != ZRef::Mode::Points) z = ZRef{ZRef::Mode::Points, 0, {}, {}};
  z.points.push_back(picked);
  model_->undoStack()->push(new SetZRefCommand(model_, z, std::nullopt, tr("Pick z-ref point")));
  state_ = State::Placing;
  return true;
}

bool ZRefTool::release(const ViewEvent&) {
  state_ = State::Idle;
  return true;
}

}  // namespace cc::ui

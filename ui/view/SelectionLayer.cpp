#include "view/SelectionLayer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ProjectModel.h"
#include "cropcloud/geo.h"
#include "jobs/SelectionResults.h"
#include "view/CloudView.h"
#include "view/ScenePresenter.h"

namespace cc::ui {
namespace {
const Rgb kOutline{255, 90, 220}, kTint{255, 120, 230};

// Distinct plant colours (golden-angle hues, bright so they read over any colour mode).
Rgb plantColour(size_t k) {
  const double h = std::fmod(0.13 + k * 0.618033988749895, 1.0) * 6;
  const int i = static_cast<int>(h);
  const double f = h - i, v = 1.0, s = 0.75, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i % 6) {
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    case 5: r = v, g = p, b = q; break;
    default: break;
  }
  return {static_cast<unsigned char>(r * 255), static_cast<unsigned char>(g * 255), static_cast<unsigned char>(b * 255)};
}

std::string polygonKey(const std::vector<Eigen::Vector2d>& poly) {
  std::string k;
  char buf[64];
  for (const auto& v : poly) std::snprintf(buf, sizeof buf, "%.17g,%.17g;", v.x(), v.y()), k += buf;
  return k;
}
}  // namespace

SelectionLayer::SelectionLayer(ProjectModel* model, SelectionResults* results, CloudView* view, ScenePresenter* scene,
                               QObject* parent)
    : QObject(parent), model_(model), results_(results), view_(view), scene_(scene), outlines_(2.0), plants_(2.0) {
  outlines_.attach(view_->renderer());
  plants_.attach(view_->renderer());
  scene_->addPaintPass([this](const Map& m, unsigned char* rgb) { paint(m, rgb); });
  auto changed = [this] {
    redraw();
    scene_->requestRecolour();
  };
  connect(model_, &ProjectModel::selectionsChanged, this, changed);
  connect(model_, &ProjectModel::selectedSelectionChanged, this, changed);
  connect(results_, &SelectionResults::resultsChanged, this, changed);
  connect(model_, &ProjectModel::mapChanged, this, [this, changed] {
    inside_.clear();
    changed();
  });
}

void SelectionLayer::setLayerVisible(const QString& id, bool on) {
  if (id == "selections") selectionsShown_ = on, outlines_.setVisible(on);
  else if (id == "clusters") clustersShown_ = on, plants_.setVisible(on);
  else return;
  scene_->requestRecolour();
  view_->requestRender();
}

const Indices& SelectionLayer::pointsOf(int index) {
  if (auto r = results_->result(index)) return r->points;
  const auto& poly = model_->project().selections[index].polygon;
  const std::string k = polygonKey(poly);
  auto it = inside_.find(k);
  if (it == inside_.end()) {
    const Map& m = *model_->map();
    it = inside_.emplace(k, poly.size() >= 3 ? pointsInPolygon(m, allIndices(m), Polygon{poly, {}}) : Indices{}).first;
  }
  return it->second;
}

void SelectionLayer::paint(const Map& map, unsigned char* rgb) {
  const auto& sel = model_->project().selections;
  for (int k = 0; k < static_cast<int>(sel.size()); ++k) {
    if (selectionsShown_) {
      // A tint, not a flat colour, so heights stay readable; the current selection is tinted more strongly.
      const int w = k == model_->selectedSelection() ? 55 : 30;
      for (uint32_t i : pointsOf(k)) {
        if (i >= map.size()) continue;
        for (int c = 0; c < 3; ++c) rgb[3 * i + c] = static_cast<unsigned char>((rgb[3 * i + c] * (100 - w) + kTint[c] * w) / 100);
      }
    }
    auto r = results_->result(k);
    if (!clustersShown_ || !r) continue;
    for (size_t p = 0; p < r->plants.size(); ++p) {
      const Rgb c = plantColour(p);
      for (uint32_t i : r->plants[p])
        if (i < map.size()) std::copy(c.begin(), c.end(), rgb + 3 * i);
    }
  }
}

void SelectionLayer::redraw() {
  outlines_.clear();
  plants_.clear();
  if (model_->hasMap()) {
    const Map& m = *model_->map();
    const Eigen::Vector2d off = m.offset.head<2>();
    const double z = localBounds(m).max.z() + 0.06;
    auto at = [&](const Eigen::Vector2d& original, double dz = 0) {
      const Eigen::Vector2d l = original - off;
      return Eigen::Vector3d(l.x(), l.y(), z + dz);
    };
    const auto& sel = model_->project().selections;
    for (int k = 0; k < static_cast<int>(sel.size()); ++k) {
      const auto& poly = sel[k].polygon;
      if (poly.size() < 2) continue;
      const bool current = k == model_->selectedSelection();
      std::vector<Eigen::Vector3d> ring;
      for (const auto& v : poly) ring.push_back(at(v, current ? 0.01 : 0));
      outlines_.polyline(ring, true, current ? colours::cyan : kOutline);
      // The name sits at the top-left corner of the shape, where it does not cover the points inside.
      Eigen::Vector2d corner = poly.front();
      for (const auto& v : poly)
        if (v.y() > corner.y() + 1e-9 || (std::abs(v.y() - corner.y()) <= 1e-9 && v.x() < corner.x())) corner = v;
      outlines_.label(at(corner), QString::fromStdString(sel[k].name));
      auto r = results_->result(k);
      if (!r) continue;
      for (size_t p = 0; p < r->traits.size(); ++p) {
        const PlantTraits& t = r->traits[p];
        const double half = std::clamp(0.2 * t.crownWidthM, 0.01, 0.5);
        plants_.cross(at(t.position.head<2>(), 0.02), half, colours::white);
        plants_.label(at(t.position.head<2>(), 0.02), QString::number(p + 1));
      }
    }
  }
  outlines_.commit();
  plants_.commit();
  view_->requestRender();
}

}  // namespace cc::ui

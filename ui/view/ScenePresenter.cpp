#include "view/ScenePresenter.h"

#include <vtkUnsignedCharArray.h>

#include "ProjectModel.h"
#include "tools/Tool.h"
#include "view/CloudView.h"
#include "view/AnnotationLayer.h"
#include "view/GrowthLayer.h"
#include "view/SceneLayers.h"

namespace cc::ui {

ScenePresenter::ScenePresenter(ProjectModel* model, CloudView* view, QObject* parent)
    : QObject(parent), model_(model), view_(view), zref_(1.5), trees_(2.0), plots_(2.0), preview_(2.5) {
  zref_.attach(view_->renderer());
  trees_.attach(view_->renderer());
  plots_.attach(view_->renderer());
  connect(model_, &ProjectModel::plotGridChanged, this, &ScenePresenter::redrawOverlays);
  // The plot colouring follows the labels, which a job computes after each grid or map change.
  connect(model_, &ProjectModel::plotLabelsChanged, this, [this] {
    if (colourBy_ == ColourBy::Plot) recolour();
  });
  connect(model_, &ProjectModel::selectedPlotChanged, this, &ScenePresenter::redrawOverlays);
  annotations_.attach(view_->renderer());
  annotations_.setLabelColour({255, 140, 235});
  connect(model_, &ProjectModel::annotationsChanged, this, &ScenePresenter::redrawOverlays);
  connect(model_, &ProjectModel::selectedAnnotationChanged, this, &ScenePresenter::redrawOverlays);
  preview_.attach(view_->renderer());
  growth_.attach(view_->renderer());
  connect(model_, &ProjectModel::growthRegionChanged, this, &ScenePresenter::redrawOverlays);
  connect(model_, &ProjectModel::parametersChanged, this, &ScenePresenter::redrawOverlays);
  // Recolouring touches every point: coalesce bursts (a drag) into one pass.
  recolourTimer_.setSingleShot(true);
  recolourTimer_.setInterval(120);
  connect(&recolourTimer_, &QTimer::timeout, this, &ScenePresenter::recolour);
  connect(model_, &ProjectModel::mapChanged, this, &ScenePresenter::onMap);
  connect(model_, &ProjectModel::zrefChanged, this, [this] {
    updateMask();
    if (colourBy_ == ColourBy::Height) recolourTimer_.start();
    redrawOverlays();
  });
  connect(model_, &ProjectModel::treesChanged, this, [this] {
    // Recolouring a 20 M point map is not free: only when the green canopy points actually changed.
    if (model_->treeMetrics().canopyPointIds != paintedCanopy_) recolourTimer_.start();
    redrawOverlays();
  });
  connect(model_, &ProjectModel::selectedTreeChanged, this, &ScenePresenter::redrawOverlays);
}

void ScenePresenter::onMap() {
  const LoadedMap& m = model_->loaded();
  topZ_ = m.map ? localBounds(*m.map).max.z() : 0;
  view_->setMapData(m.map, m.geometry, m.index);
  recolour();
  updateMask();
  redrawOverlays();
  view_->resetView();
}

void ScenePresenter::setColourBy(ColourBy c) {
  colourBy_ = c;
  if (model_->hasMap()) recolour();
}

void ScenePresenter::flush() {
  if (recolourTimer_.isActive()) {
    recolourTimer_.stop();
    recolour();
  }
}

void ScenePresenter::recolour() {
  if (!model_->hasMap()) return;
  const Map& map = *model_->map();
  Colouring c = colourMap(map, colourBy_, &model_->heights(), &model_->plotLabels());
  unsigned char* rgb = c.rgb->GetPointer(0);
  for (uint32_t i : model_->treeMetrics().canopyPointIds) {
    // Metrics can still describe the previous map while a new one is being shown.
    if (i >= map.size()) continue;
    rgb[3 * i] = colours::green[0], rgb[3 * i + 1] = colours::green[1], rgb[3 * i + 2] = colours::green[2];
  }
  for (const PaintPass& pass : paintPasses_) pass(map, rgb);
  paintedCanopy_ = model_->treeMetrics().canopyPointIds;
  legendTitle_ = c.title;
  view_->setColouring(c);
}

void ScenePresenter::setHideBelow(bool on, double marginM) {
  hideBelow_ = on;
  marginM_ = marginM;
  updateMask();
}

void ScenePresenter::updateMask() {
  if (!model_->hasMap()) return;
  const auto& h = model_->heights();
  std::vector<uint8_t> mask;
  if (hideBelow_ && !h.empty()) {
    mask.resize(h.size());
    for (size_t i = 0; i < h.size(); ++i) mask[i] = h[i] >= marginM_;
  }
  view_->points().setVisibleMask(mask);
  emit pointCountChanged(view_->points().drawnCount(), model_->map()->size());
  view_->requestRender();
}

double ScenePresenter::overlayZ() const {
  return model_->hasMap() ? topZ_ + 0.05 : 0;
}

void ScenePresenter::redrawOverlays() {
  drawZRef(*model_, zref_);
  drawTrees(*model_, trees_, overlayZ());
  drawPlots(*model_, plots_, overlayZ());
  drawAnnotations(*model_, annotations_, overlayZ() + 0.02);
  drawGrowthRegion(*model_, growth_, overlayZ());
  preview_.clear();
  if (tool_) tool_->drawPreview(preview_, overlayZ() + 0.01);
  preview_.commit();
  view_->requestRender();
}

void ScenePresenter::setLayerVisible(const QString& id, bool on) {
  if (id == "map") view_->points().setVisible(on);
  if (id == "zref") zref_.setVisible(on);
  if (id == "trees") trees_.setVisible(on);
  if (id == "plots") plots_.setVisible(on);
  if (id == "annotations") annotations_.setVisible(on);
  if (id == "growth") growth_.setVisible(on);
  view_->requestRender();
}

void ScenePresenter::setTool(Tool* tool) {
  if (tool_) disconnect(tool_, nullptr, this, nullptr);
  tool_ = tool;
  if (tool_) connect(tool_, &Tool::previewChanged, this, &ScenePresenter::redrawOverlays);
  redrawOverlays();
}

}  // namespace cc::ui

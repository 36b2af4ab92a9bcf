// ScenePresenter: keeps the CloudView in step with the ProjectModel — map geometry, colouring (with the canopy
// points of marked trees painted green, seed 002), points hidden below the z-ref, and the overlay layers.
#pragma once
#include <QObject>
#include <QTimer>
#include <map>
#include <memory>

#include "view/Colouring.h"
#include "view/Overlay.h"

namespace cc::ui {
class CloudView;
class ProjectModel;
class Tool;

class ScenePresenter : public QObject {
  Q_OBJECT
 public:
  ScenePresenter(ProjectModel* model, CloudView* view, QObject* parent = nullptr);
  void setColourBy(ColourBy c);
  ColourBy colourBy() const { return colourBy_; }
  void setHideBelow(bool on, double marginM);
  void setLayerVisible(const QString& id, bool on);
  void setTool(Tool* tool);
  // Applies pending recolouring now (tests and screenshots want the final picture).
  void flush();
  const QString& legendTitle() const { return legendTitle_; }

 signals:
  void pointCountChanged(size_t drawn, size_t total);

 private:
  void onMap();
  void recolour();
  void updateMask();
  void redrawOverlays();
  double overlayZ() const;
  ProjectModel* model_;
  CloudView* view_;
  Tool* tool_ = nullptr;
  Overlay zref_, trees_, plots_, preview_;
  ColourBy colourBy_ = ColourBy::Elevation;
  bool hideBelow_ = false;
  double marginM_ = 0.15;
  double topZ_ = 0;  // highest local z of the map: a pass over 20 M points, so not redone for every overlay redraw
  QTimer recolourTimer_;
  QString legendTitle_;
  std::vector<uint32_t> paintedCanopy_;  // canopy points painted green by the last recolour
};

}  // namespace cc::ui

// ScenePresenter: keeps the CloudView in step with the ProjectModel — map geometry, colouring (with the canopy
// points of marked trees painted green, seed 002), points hidden below the z-ref, and the overlay layers.
#pragma once
#include <QObject>
#include <QTimer>
#include <functional>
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
  // Layers that tint map points (selections, clusters) paint over the colour mode after the trees' canopy.
  using PaintPass = std::function<void(const Map& map, unsigned char* rgb)>;
  void addPaintPass(PaintPass pass) { paintPasses_.push_back(std::move(pass)); }
  void requestRecolour() { recolourTimer_.start(); }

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
  Overlay annotations_{2.5};
  ColourBy colourBy_ = ColourBy::Elevation;
  bool hideBelow_ = false;
  double marginM_ = 0.15;
  QTimer recolourTimer_;
  QString legendTitle_;
  std::vector<PaintPass> paintPasses_;
};

}  // namespace cc::ui

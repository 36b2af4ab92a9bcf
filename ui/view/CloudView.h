// CloudView: the VTK widget. Draws the map layer and overlays, switches between a 3D orbit and an orthographic
// top (plan) view, shows axes, a scale bar and the colour legend, swaps in the decimated level of detail while the
// camera moves, picks world positions under the cursor and routes mouse/keys to the active tool.
#pragma once
#include <Eigen/Core>
#include <QVTKOpenGLNativeWidget.h>
#include <memory>
#include <vtkSmartPointer.h>

#include "cropcloud/map.h"
#include "tools/Tool.h"
#include "view/Colouring.h"
#include "view/PointLayer.h"
#include "view/ScaleBar.h"

#include <vtkRenderer.h>
class vtkScalarBarActor;
class vtkTextActor;
class vtkOrientationMarkerWidget;
class vtkInteractorStyle;
class vtkObject;

namespace cc::ui {
class PickIndex;

class CloudView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit CloudView(QWidget* parent = nullptr);
  ~CloudView() override;
  vtkRenderer* renderer() const { return renderer_; }
  PointLayer& points() { return points_; }

  void setMapData(std::shared_ptr<const Map> map, const PointGeometry& g, std::shared_ptr<const PickIndex> index);
  void setColouring(const Colouring& c);
  void setTopView(bool top);
  bool topView() const { return top_; }
  void resetView();
  void setPointSize(double px);
  void setTool(Tool* tool);
  Tool* tool() const { return tool_; }

  // Widget pixel of a local-frame world point, and the pick under a widget pixel.
  QPoint worldToWidget(const Eigen::Vector3d& local) const;
  ViewEvent pickAt(const QPoint& pixel) const;
  // Renders now and writes a PNG; false when the file could not be written.
  bool saveScreenshot(const QString& path);
  std::string scaleBarLabel() const { return scale_.label(); }
  // The colouring's note shown in the view's top-left corner ("" when none).
  QString notice() const;
  void requestRender();

 signals:
  void cursorMoved(const ViewEvent& where);
  void cameraMoving(bool moving);

 protected:
  bool event(QEvent* e) override;

 private:
  bool routeToTool(QEvent* e);
  void onStart(vtkObject*, unsigned long, void*);
  void onEnd(vtkObject*, unsigned long, void*);
  void onFrame(vtkObject*, unsigned long, void*);
  void applyCameraMode();
  // Share of the view's width (as a fraction of the half-width lens shift) kept free for the colour legend.
  static constexpr double kLegendMargin = 0.13;
  double legendMargin() const;
  double legendStripFor(const Colouring& c) const;
  void applyLegendMargin();
  // Pixels at the bottom of the view kept for the scale bar and its label.
  static constexpr double kScaleBarStripPx = 44;
  void fitPlanInView(const Bounds& b);
  void fitBoundsInView(const Bounds& b);
  double worldPerPixelAt(double depth) const;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkScalarBarActor> legend_;
  vtkSmartPointer<vtkTextActor> notice_;
  double legendStrip_ = kLegendMargin;
  vtkSmartPointer<vtkOrientationMarkerWidget> axes_;
  ScaleBar scale_;
  std::vector<vtkSmartPointer<vtkInteractorStyle>> styles_;
  PointLayer points_;
  std::shared_ptr<const Map> map_;
  std::shared_ptr<const PickIndex> index_;
  Tool* tool_ = nullptr;
  bool top_ = false, renderQueued_ = false, toolOwnsMouse_ = false;
};

}  // namespace cc::ui

// CloudView: the VTK widget that draws a map (one vtkPolyData of vertices, coloured by elevation).
#pragma once
#include <QVTKOpenGLNativeWidget.h>
#include <vtkSmartPointer.h>

#include "cropcloud/map.h"

class vtkRenderer;
class vtkActor;

namespace cc::ui {

class CloudView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit CloudView(QWidget* parent = nullptr);
  void showMap(const Map& map);
  void resetView();
  // Renders the current view into a PNG file; returns false when it could not be written.
  bool saveScreenshot(const QString& path);

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> cloudActor_;
};

}  // namespace cc::ui

// ScaleBar: a plan-view scale bar of a round length (1, 2 or 5 x 10^k m) about a sixth of the view wide, in the
// lower middle of the view. In 3D it is true at the focal point's depth.
#pragma once
#include <vtkSmartPointer.h>

class vtkActor2D;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace cc::ui {

class ScaleBar {
 public:
  ScaleBar();
  void attach(vtkRenderer* r);
  // metresPerPixel at the focal point; viewport size in pixels.
  void update(double metresPerPixel, int width, int height);

 private:
  vtkSmartPointer<vtkPolyData> bar_;
  vtkSmartPointer<vtkActor2D> actor_;
  vtkSmartPointer<vtkTextActor> text_;
};

}  // namespace cc::ui

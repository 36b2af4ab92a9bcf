// ScaleBar: a plan-view scale bar of a round length (1, 2 or 5 x 10^k map units) about a sixth of the view wide,
// in the lower middle of the view, labelled in the map's unit (m / cm / km, or ft for a map in feet). In 3D it is
// true at the focal point's depth.
#pragma once
#include <string>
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
  // The map's unit symbol ("m", "ft", "US ft"); metres get cm and km labels, other units their own symbol.
  void setUnit(const std::string& symbol) { unit_ = symbol; }
  // Map units per pixel at the focal point; viewport size in pixels.
  void update(double unitsPerPixel, int width, int height);
  std::string label() const { return label_; }

 private:
  vtkSmartPointer<vtkPolyData> bar_;
  vtkSmartPointer<vtkActor2D> actor_;
  vtkSmartPointer<vtkTextActor> text_;
  std::string unit_ = "m", label_;
};

}  // namespace cc::ui

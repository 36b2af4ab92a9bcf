// PointLayer: the map drawn as one vtkPolyData of vertices (bulk-built cell arrays), plus a decimated twin drawn
// while the camera moves so interaction stays fluid on 20 M points under software OpenGL (level of detail).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>
#include <vtkSmartPointer.h>

#include "cropcloud/map.h"

class vtkActor;
class vtkPolyData;
#include <vtkPoints.h>
class vtkUnsignedCharArray;
class vtkRenderer;

namespace cc::ui {

// Geometry built off the UI thread by the load job.
struct PointGeometry {
  vtkSmartPointer<vtkPoints> points;
  std::vector<uint32_t> lodSubset;  // fixed random subset of point ids for the moving camera
};
PointGeometry buildPointGeometry(const Map& map, size_t lodPoints);

class PointLayer {
 public:
  PointLayer();
  void attach(vtkRenderer* renderer);
  void setGeometry(const PointGeometry& g, size_t pointCount);
  void setColours(vtkUnsignedCharArray* rgb);
  // visible: per point flag (1 = drawn); empty = all points drawn.
  void setVisibleMask(const std::vector<uint8_t>& visible);
  void setInteracting(bool moving);
  void setPointSize(double px);
  void setVisible(bool on);
  const std::vector<uint8_t>& visibleMask() const { return visible_; }
  size_t drawnCount() const { return drawn_; }
  bool hasLod() const { return hasLod_; }

 private:
  void rebuildCells();
  vtkSmartPointer<vtkPolyData> full_, lod_;
  vtkSmartPointer<vtkActor> fullActor_, lodActor_;
  std::vector<uint32_t> lodSubset_;
  std::vector<uint8_t> visible_;
  size_t count_ = 0, drawn_ = 0;
  bool hasLod_ = false, moving_ = false, shown_ = true;
};

}  // namespace cc::ui

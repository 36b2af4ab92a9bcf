// Overlay: a drawable set of coloured line segments, markers and text labels in the map's local frame (crosses,
// circles, dashed and dotted lines of seed 002's tool). One instance = one vtkPolyData of lines + one label actor.
#pragma once
#include <Eigen/Core>
#include <QString>
#include <array>
#include <vector>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkActor2D;
class vtkPolyData;
class vtkRenderer;

namespace cc::ui {

using Rgb = std::array<unsigned char, 3>;
namespace colours {
constexpr Rgb red{230, 40, 40}, yellow{255, 220, 0}, green{40, 200, 70}, white{240, 240, 240},
    cyan{0, 220, 255}, orange{255, 150, 0}, black{0, 0, 0};
}

class Overlay {
 public:
  explicit Overlay(double lineWidth = 2.0);
  void attach(vtkRenderer* r);
  void clear();
  void segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb c);
  void cross(const Eigen::Vector3d& centre, double halfSize, Rgb c);
  void circle(const Eigen::Vector3d& centre, double radius, Rgb c, int segments = 72);
  void dashed(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double dash, double gap, Rgb c);
  void polyline(const std::vector<Eigen::Vector3d>& pts, bool closed, Rgb c);
  void label(const Eigen::Vector3d& at, const QString& text);
  void marker(const Eigen::Vector3d& at, Rgb c);  // a fat point (picked z-ref points)
  // Uploads what was added since clear() to VTK.
  void commit();
  void setVisible(bool on);
  // Colour of this overlay's labels (white by default), so one layer's text stands apart from another's.
  void setLabelColour(Rgb c);

 private:
  std::vector<Eigen::Vector3d> pts_;
  std::vector<std::array<int, 2>> segs_;
  std::vector<Rgb> segColour_;
  std::vector<Eigen::Vector3d> labelPts_, markerPts_;
  std::vector<Rgb> markerColour_;
  std::vector<QString> labels_;
  vtkSmartPointer<vtkPolyData> lines_, labelsPoly_, markers_;
  vtkSmartPointer<vtkActor> linesActor_, markersActor_;
  vtkSmartPointer<vtkActor2D> labelsActor_;
};

}  // namespace cc::ui

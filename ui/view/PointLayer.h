// PointLayer: the map drawn by two actors over compact point sets. While the camera moves a decimated level of
// detail is drawn; at rest on a large map the full-detail actor draws only the points that can show for this
// camera (view/OcclusionCull, worked out off the UI thread after each stop), which is the picture of every point
// for a fraction of the cost under software OpenGL. Small maps are simply drawn whole.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>
#include <vtkSmartPointer.h>

#include "cropcloud/map.h"

class vtkActor;
class vtkPolyData;
#include <vtkPoints.h>
class vtkFloatArray;
class vtkUnsignedCharArray;
class vtkRenderer;

namespace cc::ui {
struct CullView;

// Geometry built off the UI thread by the load job. points is a view of the map's own coordinates (no copy): the
// map must outlive it (LoadedMap holds both; PointLayer keeps the map it is given alive).
struct PointGeometry {
  vtkSmartPointer<vtkPoints> points;
  std::vector<uint32_t> lodSubset;  // fixed random subset of point ids for the moving camera
};
PointGeometry buildPointGeometry(const Map& map, size_t lodPoints);

class PointLayer {
 public:
  PointLayer();
  ~PointLayer();
  void attach(vtkRenderer* renderer);
  void setGeometry(const PointGeometry& g, size_t pointCount);
  // The same, keeping source (the map g views) alive for as long as the layer or its background work reads it.
  void setGeometry(const PointGeometry& g, std::shared_ptr<const Map> source);
  void setColours(vtkUnsignedCharArray* rgb);
  // visible: per point flag (1 = drawn); empty = all points drawn.
  void setVisibleMask(const std::vector<uint8_t>& visible);
  void setInteracting(bool moving);
  void setPointSize(double px);
  void setVisible(bool on);
  const std::vector<uint8_t>& visibleMask() const { return visible_; }
  size_t drawnCount() const { return drawn_; }
  bool hasLod() const { return hasLod_; }

  // Called just before every frame: picks the actor to draw and, at rest on a large map whose front-most points
  // for this camera are not known yet, draws the level of detail and starts working them out in the background.
  void prepareFrame(vtkRenderer* renderer);
  // Works out the front-most points for the renderer's camera now, so the next frame is full detail (screenshots).
  void prepareFullDetailNow(vtkRenderer* renderer);
  // Runs on the UI thread when background work has made full detail ready to draw (the view renders again).
  void setFullDetailReady(std::function<void()> f) { fullDetailReady_ = std::move(f); }
  // True when the last prepared frame drew full detail.
  bool fullDetailShown() const { return fullShown_; }
  // Off: at rest a large map draws every visible point (the reference picture; slow under software OpenGL).
  void setOcclusionCulling(bool on);
  // Points drawn in the last prepared frame (point ids), the candidates for picking; empty = every point.
  const std::vector<uint32_t>& drawnIds() const;
  // Points the full-detail actor drew in the last full-detail frame (for benchmarks and tests).
  size_t fullDetailDrawnCount() const;

 private:
  struct DrawSet;
  struct CullJob;
  using ViewKey = std::array<double, 28>;
  static ViewKey keyOf(vtkRenderer* r, double pointSizePx);
  static CullView cullViewOf(vtkRenderer* r, double pointSizePx);
  void rebuildLod();
  void rebuildSmall();
  void startCull(const ViewKey& key, const CullView& view);
  void installCull(std::vector<uint32_t> ids, vtkFloatArray* positions, const ViewKey& key, uint64_t version);
  void showActors();
  std::unique_ptr<DrawSet> full_, lod_;
  std::unique_ptr<CullJob> job_;
  std::shared_ptr<const Map> source_;
  vtkSmartPointer<vtkPoints> cloud_;
  vtkSmartPointer<vtkUnsignedCharArray> rgb_;
  std::vector<uint32_t> lodSubset_;
  std::vector<uint8_t> visible_;
  std::function<void()> fullDetailReady_;
  ViewKey fullKey_{};
  uint64_t version_ = 1, fullVersion_ = 0;
  double pointSizePx_ = 2;
  size_t count_ = 0, drawn_ = 0;
  bool hasLod_ = false, moving_ = false, shown_ = true, culling_ = true, fullShown_ = false;
};

}  // namespace cc::ui

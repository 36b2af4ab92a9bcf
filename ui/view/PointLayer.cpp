#include "view/PointLayer.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

namespace cc::ui {
namespace {

// One vertex cell per listed point, set in bulk (offsets 0..n, connectivity = ids) with 32-bit storage.
vtkSmartPointer<vtkCellArray> vertexCells(const std::vector<uint32_t>& ids) {
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  auto conn = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(ids.size() + 1));
  conn->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  int32_t* o = offsets->GetPointer(0);
  int32_t* c = conn->GetPointer(0);
  for (size_t i = 0; i < ids.size(); ++i) o[i] = static_cast<int32_t>(i), c[i] = static_cast<int32_t>(ids[i]);
  o[ids.size()] = static_cast<int32_t>(ids.size());
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, conn);
  return cells;
}

vtkSmartPointer<vtkActor> pointActor(vtkPolyData* poly) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(2);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

}  // namespace

PointGeometry buildPointGeometry(const Map& map, size_t lodPoints) {
  PointGeometry g;
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(map.size()));
  float* out = coords->GetPointer(0);
  for (size_t i = 0; i < map.size(); ++i) std::copy(map.points[i].data(), map.points[i].data() + 3, out + 3 * i);
  g.points = vtkSmartPointer<vtkPoints>::New();
  g.points->SetData(coords);
  if (map.size() > lodPoints) {
    // A fixed seed keeps the decimated picture the same from run to run.
    std::mt19937_64 rng(12345);
    std::vector<uint32_t> all(map.size());
    std::iota(all.begin(), all.end(), 0u);
    for (size_t i = 0; i < lodPoints; ++i) std::swap(all[i], all[i + rng() % (all.size() - i)]);
    all.resize(lodPoints);
    std::sort(all.begin(), all.end());
    g.lodSubset = std::move(all);
  }
  return g;
}

PointLayer::PointLayer()
    : full_(vtkSmartPointer<vtkPolyData>::New()), lod_(vtkSmartPointer<vtkPolyData>::New()) {
  fullActor_ = pointActor(full_);
  lodActor_ = pointActor(lod_);
  lodActor_->VisibilityOff();
}

void PointLayer::attach(vtkRenderer* r) {
  r->AddActor(fullActor_);
  r->AddActor(lodActor_);
}

void PointLayer::setGeometry(const PointGeometry& g, size_t n) {
  count_ = n;
  lodSubset_ = g.lodSubset;
  hasLod_ = !lodSubset_.empty();
  visible_.clear();
  full_->SetPoints(g.points);
  lod_->SetPoints(g.points);
  rebuildCells();
}

void PointLayer::setColours(vtkUnsignedCharArray* rgb) {
  rgb->SetName("colour");
  full_->GetPointData()->SetScalars(rgb);
  lod_->GetPointData()->SetScalars(rgb);
  full_->Modified();
  lod_->Modified();
}

void PointLayer::setVisibleMask(const std::vector<uint8_t>& visible) {
  visible_ = visible;
  rebuildCells();
}

void PointLayer::rebuildCells() {
  std::vector<uint32_t> ids;
  ids.reserve(count_);
  for (size_t i = 0; i < count_; ++i)
    if (visible_.empty() || visible_[i]) ids.push_back(static_cast<uint32_t>(i));
  drawn_ = ids.size();
  full_->SetVerts(vertexCells(ids));
  if (hasLod_) {
    std::vector<uint32_t> lodIds;
    for (uint32_t i : lodSubset_)
      if (visible_.empty() || visible_[i]) lodIds.push_back(i);
    lod_->SetVerts(vertexCells(lodIds));
  }
}

void PointLayer::setInteracting(bool moving) {
  moving_ = moving;
  fullActor_->SetVisibility(shown_ && !(moving_ && hasLod_));
  lodActor_->SetVisibility(shown_ && moving_ && hasLod_);
}

void PointLayer::setPointSize(double px) {
  fullActor_->GetProperty()->SetPointSize(px);
  // The sparse twin draws slightly larger points so the moving picture does not look washed out.
  lodActor_->GetProperty()->SetPointSize(px + 1);
}

void PointLayer::setVisible(bool on) {
  shown_ = on;
  setInteracting(moving_);
}

}  // namespace cc::ui

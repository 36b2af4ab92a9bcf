#include "view/PointLayer.h"

#include <QFutureWatcher>
#include <QtConcurrent>
#include <algorithm>
#include <cstring>
#include <numeric>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLActor.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include "view/OcclusionCull.h"

namespace cc::ui {
namespace {

// Points drawn while the camera moves, at most. bench_ui under Xvfb + llvmpipe: about 0.25 us per point on a quiet
// 2-core machine (400,000 points: ~100 ms), plus ~7 ms for the rest of the frame.
constexpr size_t kMovingPoints = 300000;

// Both actors report the whole map's bounds, so the camera's clipping range (and reset view) never depends on which
// subset happens to be drawn: a point that is drawn is never clipped, and the range stays put at rest.
class MapBoundsActor : public vtkOpenGLActor {
 public:
  static MapBoundsActor* New();
  vtkTypeMacro(MapBoundsActor, vtkOpenGLActor);
  using vtkOpenGLActor::GetBounds;
  double* GetBounds() override { return fixed_ ? bounds_ : vtkOpenGLActor::GetBounds(); }
  void setMapBounds(const double* b) {
    fixed_ = b != nullptr;
    if (b) std::copy(b, b + 6, bounds_);
  }

 private:
  bool fixed_ = false;
  double bounds_[6] = {0, 0, 0, 0, 0, 0};
};
vtkStandardNewMacro(MapBoundsActor);

uint64_t mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

const float* coordsOf(vtkPoints* p) {
  auto* f = vtkFloatArray::FastDownCast(p ? p->GetData() : nullptr);
  return f ? f->GetPointer(0) : nullptr;
}

vtkSmartPointer<vtkFloatArray> gatherPositions(const float* src, const std::vector<uint32_t>& ids) {
  auto pos = vtkSmartPointer<vtkFloatArray>::New();
  pos->SetNumberOfComponents(3);
  pos->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  if (!src) return pos;
  float* out = pos->GetPointer(0);
  for (size_t k = 0; k < ids.size(); ++k) std::memcpy(out + 3 * k, src + 3 * size_t(ids[k]), 3 * sizeof(float));
  return pos;
}

}  // namespace

// One actor drawing a compact copy of some of the map's points: sequential buffers and one poly-vertex cell are
// the cheapest thing for VTK to upload and for software OpenGL to draw.
struct PointLayer::DrawSet {
  vtkSmartPointer<vtkPolyData> poly = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<MapBoundsActor> actor = vtkSmartPointer<MapBoundsActor>::New();
  std::vector<uint32_t> ids;

  DrawSet() {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetPointSize(2);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
  }

  void set(std::vector<uint32_t> pointIds, vtkFloatArray* positions) {
    ids = std::move(pointIds);
    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetData(positions);
    auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
    auto conn = vtkSmartPointer<vtkTypeInt32Array>::New();
    conn->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
    std::iota(conn->GetPointer(0), conn->GetPointer(0) + ids.size(), 0);
    offsets->SetNumberOfValues(ids.empty() ? 1 : 2);
    offsets->SetValue(0, 0);
    if (!ids.empty()) offsets->SetValue(1, static_cast<int32_t>(ids.size()));
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, conn);
    poly->Initialize();
    poly->SetPoints(pts);
    poly->SetVerts(cells);
  }

  void recolour(vtkUnsignedCharArray* rgb, size_t mapSize) {
    if (!rgb || static_cast<size_t>(rgb->GetNumberOfTuples()) != mapSize) {
      poly->GetPointData()->SetScalars(nullptr);
      return;
    }
    auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
    c->SetName("colour");
    c->SetNumberOfComponents(3);
    c->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
    const unsigned char* src = rgb->GetPointer(0);
    unsigned char* out = c->GetPointer(0);
    for (size_t k = 0; k < ids.size(); ++k) std::memcpy(out + 3 * k, src + 3 * size_t(ids[k]), 3);
    poly->GetPointData()->SetScalars(c);
  }
};

// The background computation of the front-most points; at most one runs, the latest request waits its turn.
struct PointLayer::CullJob {
  struct Result {
    std::vector<uint32_t> ids;
    vtkSmartPointer<vtkFloatArray> positions;
    ViewKey key{};
    uint64_t version = 0;
  };
  QFutureWatcher<Result> watcher;
  bool running = false, pending = false;
  ViewKey runningKey{}, pendingKey{};
  uint64_t runningVersion = 0;
  CullView pendingView;
};

PointGeometry buildPointGeometry(const Map& map, size_t lodPoints) {
  PointGeometry g;
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points are packed xyz floats");
  // A view of the map's own local floats, not a copy (240 MB at 20 M points); VTK only ever reads it.
  if (!map.empty())
    coords->SetArray(const_cast<float*>(map.points.front().data()), static_cast<vtkIdType>(3 * map.size()), 1);
  g.points = vtkSmartPointer<vtkPoints>::New();
  g.points->SetData(coords);
  if (map.size() > lodPoints) {
    // Each point is kept when a hash of its index falls below the wanted fraction: a fixed, uniformly random subset
    // (the same from run to run) found in one sequential pass, without shuffling millions of indices.
    const uint64_t limit = static_cast<uint64_t>(static_cast<double>(lodPoints) / map.size() * 18446744073709551615.0);
    g.lodSubset.reserve(lodPoints + lodPoints / 50);
    for (size_t i = 0; i < map.size(); ++i)
      if (mix(i) < limit) g.lodSubset.push_back(static_cast<uint32_t>(i));
  }
  return g;
}

PointLayer::PointLayer() : full_(std::make_unique<DrawSet>()), lod_(std::make_unique<DrawSet>()),
                           job_(std::make_unique<CullJob>()) {
  lod_->actor->VisibilityOff();
  lod_->actor->GetProperty()->SetPointSize(3);
  QObject::connect(&job_->watcher, &QFutureWatcher<CullJob::Result>::finished, &job_->watcher, [this] {
    CullJob::Result r = job_->watcher.result();
    job_->running = false;
    installCull(std::move(r.ids), r.positions, r.key, r.version);
    if (job_->pending) {
      job_->pending = false;
      if (job_->pendingKey != r.key || r.version != version_) startCull(job_->pendingKey, job_->pendingView);
    }
  });
}

PointLayer::~PointLayer() = default;

void PointLayer::attach(vtkRenderer* r) {
  r->AddActor(full_->actor);
  r->AddActor(lod_->actor);
}

void PointLayer::setGeometry(const PointGeometry& g, std::shared_ptr<const Map> source) {
  const size_t n = source ? source->size() : 0;
  setGeometry(g, n);
  source_ = std::move(source);
}

void PointLayer::setGeometry(const PointGeometry& g, size_t n) {
  source_.reset();
  count_ = n;
  cloud_ = g.points;
  if (cloud_ && !coordsOf(cloud_)) {
    auto f = vtkSmartPointer<vtkPoints>::New();
    f->SetDataTypeToFloat();
    f->DeepCopy(cloud_);
    cloud_ = f;
  }
  lodSubset_ = g.lodSubset;
  hasLod_ = !lodSubset_.empty();
  visible_.clear();
  drawn_ = n;
  ++version_;
  const double* b = cloud_ && n ? cloud_->GetBounds() : nullptr;
  full_->actor->setMapBounds(b);
  lod_->actor->setMapBounds(b);
  rebuildLod();
  if (hasLod_ && culling_)
    full_->set({}, gatherPositions(nullptr, {}));
  else
    rebuildSmall();
  showActors();
}

void PointLayer::setColours(vtkUnsignedCharArray* rgb) {
  rgb_ = rgb;
  if (rgb_) rgb_->SetName("colour");
  full_->recolour(rgb_, count_);
  lod_->recolour(rgb_, count_);
}

void PointLayer::setVisibleMask(const std::vector<uint8_t>& visible) {
  if (visible == visible_) return;
  visible_ = visible;
  drawn_ = visible_.empty() ? count_ : static_cast<size_t>(std::count(visible_.begin(), visible_.end(), 1));
  ++version_;
  rebuildLod();
  if (!hasLod_ || !culling_) rebuildSmall();
  showActors();
}

void PointLayer::rebuildLod() {
  std::vector<uint32_t> ids;
  if (hasLod_) {
    ids.reserve(lodSubset_.size());
    for (uint32_t i : lodSubset_)
      if (visible_.empty() || visible_[i]) ids.push_back(i);
    // Every k-th of a random subset is still a random subset: thin it to what keeps a moving frame near 75 ms.
    if (ids.size() > kMovingPoints) {
      const double step = static_cast<double>(ids.size()) / kMovingPoints;
      for (size_t k = 0; k < kMovingPoints; ++k) ids[k] = ids[static_cast<size_t>(k * step)];
      ids.resize(kMovingPoints);
    }
  }
  const float* src = coordsOf(cloud_);
  if (!src) ids.clear();
  auto pos = gatherPositions(src, ids);
  lod_->set(std::move(ids), pos);
  lod_->recolour(rgb_, count_);
}

void PointLayer::rebuildSmall() {
  std::vector<uint32_t> ids;
  ids.reserve(drawn_);
  for (size_t i = 0; i < count_; ++i)
    if (visible_.empty() || visible_[i]) ids.push_back(static_cast<uint32_t>(i));
  const float* src = coordsOf(cloud_);
  if (!src) ids.clear();
  auto pos = gatherPositions(src, ids);
  full_->set(std::move(ids), pos);
  full_->recolour(rgb_, count_);
  fullKey_ = {};
  fullVersion_ = version_;
}

void PointLayer::setOcclusionCulling(bool on) {
  if (on == culling_) return;
  culling_ = on;
  ++version_;
  if (hasLod_) {
    if (culling_)
      full_->set({}, gatherPositions(nullptr, {}));
    else
      rebuildSmall();
  }
}

PointLayer::ViewKey PointLayer::keyOf(vtkRenderer* r, double pointSizePx) {
  ViewKey k{};
  vtkCamera* cam = r->GetActiveCamera();
  vtkMatrix4x4* v = cam->GetViewTransformMatrix();
  for (int i = 0; i < 16; ++i) k[i] = v->GetElement(i / 4, i % 4);
  const double* range = cam->GetClippingRange();
  const double* centre = cam->GetWindowCenter();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  r->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  const double rest[] = {cam->GetViewAngle(), cam->GetParallelScale(), double(cam->GetParallelProjection()),
                         range[0], range[1], centre[0], centre[1], double(w), double(h), pointSizePx,
                         cam->GetUseHorizontalViewAngle() ? 1.0 : 0.0, 0.0};
  std::copy(std::begin(rest), std::end(rest), k.begin() + 16);
  return k;
}

CullView PointLayer::cullViewOf(vtkRenderer* r, double pointSizePx) {
  CullView cv;
  vtkCamera* cam = r->GetActiveCamera();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  r->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  cv.widthPx = std::max(1, w);
  cv.heightPx = std::max(1, h);
  // The same matrices the OpenGL mapper asks the camera for.
  vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(double(cv.widthPx) / cv.heightPx, -1, 1);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) cv.worldToClip(i, j) = m->GetElement(i, j);
  vtkMatrix4x4* v = cam->GetViewTransformMatrix();
  for (int j = 0; j < 4; ++j) cv.eyeDepth[j] = -v->GetElement(2, j);
  cv.nearM = cam->GetClippingRange()[0];
  cv.farM = cam->GetClippingRange()[1];
  cv.parallel = cam->GetParallelProjection() != 0;
  cv.pointSizePx = pointSizePx;
  return cv;
}

void PointLayer::prepareFrame(vtkRenderer* r) {
  fullShown_ = false;
  if (!shown_) return showActors();
  if (hasLod_ && !moving_ && culling_) {
    const ViewKey key = keyOf(r, pointSizePx_);
    if (fullVersion_ == version_ && key == fullKey_)
      fullShown_ = true;
    else
      startCull(key, cullViewOf(r, pointSizePx_));
  } else {
    fullShown_ = !(hasLod_ && moving_);
  }
  showActors();
}

void PointLayer::prepareFullDetailNow(vtkRenderer* r) {
  if (!hasLod_ || !culling_) return;
  const ViewKey key = keyOf(r, pointSizePx_);
  if (fullVersion_ == version_ && key == fullKey_) return;
  const float* src = coordsOf(cloud_);
  if (!src) return;
  std::vector<uint32_t> ids = frontPoints(src, count_, visible_, cullViewOf(r, pointSizePx_));
  auto pos = gatherPositions(src, ids);
  const auto ready = std::move(fullDetailReady_);
  installCull(std::move(ids), pos, key, version_);
  fullDetailReady_ = ready;
}

void PointLayer::startCull(const ViewKey& key, const CullView& view) {
  if (job_->running) {
    job_->pending = job_->runningKey != key || job_->runningVersion != version_;
    job_->pendingKey = key;
    job_->pendingView = view;
    return;
  }
  job_->running = true;
  job_->runningKey = key;
  job_->runningVersion = version_;
  vtkSmartPointer<vtkPoints> cloud = cloud_;
  job_->watcher.setFuture(QtConcurrent::run(
      [cloud, source = source_, visible = visible_, n = count_, key, view, version = version_]() {
        CullJob::Result r;
        const float* src = coordsOf(cloud);
        r.ids = frontPoints(src, n, visible, view);
        r.positions = gatherPositions(src, r.ids);
        r.key = key;
        r.version = version;
        return r;
      }));
}

void PointLayer::installCull(std::vector<uint32_t> ids, vtkFloatArray* positions, const ViewKey& key,
                             uint64_t version) {
  if (version != version_ || !culling_ || !positions) return;
  full_->set(std::move(ids), positions);
  full_->recolour(rgb_, count_);
  fullKey_ = key;
  fullVersion_ = version;
  if (fullDetailReady_) fullDetailReady_();
}

void PointLayer::showActors() {
  const bool lod = hasLod_ && (moving_ || (culling_ && !fullShown_));
  full_->actor->SetVisibility(shown_ && !lod);
  lod_->actor->SetVisibility(shown_ && lod);
}

void PointLayer::setInteracting(bool moving) {
  moving_ = moving;
  if (moving_) fullShown_ = false;
  showActors();
}

void PointLayer::setPointSize(double px) {
  pointSizePx_ = px;
  full_->actor->GetProperty()->SetPointSize(px);
  // The sparse twin draws slightly larger points so the moving picture does not look washed out.
  lod_->actor->GetProperty()->SetPointSize(px + 1);
}

void PointLayer::setVisible(bool on) {
  shown_ = on;
  showActors();
}

const std::vector<uint32_t>& PointLayer::drawnIds() const {
  return hasLod_ && !fullShown_ ? lod_->ids : full_->ids;
}

size_t PointLayer::fullDetailDrawnCount() const { return full_->ids.size(); }

}  // namespace cc::ui

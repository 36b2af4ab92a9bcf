#include "view/CloudView.h"

#include <QElapsedTimer>
#include <QImage>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkObjectFactory.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "cropcloud/units.h"
#include "view/PickIndex.h"

namespace cc::ui {
namespace {

// Plan view: the left button pans instead of rotating, so the map stays north-up and orthographic.
class TopViewStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static TopViewStyle* New();
  vtkTypeMacro(TopViewStyle, vtkInteractorStyleTrackballCamera);
  void OnLeftButtonDown() override {
    FindPokedRenderer(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1]);
    if (CurrentRenderer) StartPan();
  }
  void OnLeftButtonUp() override {
    if (State == VTKIS_PAN) EndPan();
  }
  void OnMiddleButtonDown() override { OnLeftButtonDown(); }
  void OnMiddleButtonUp() override { OnLeftButtonUp(); }
};
vtkStandardNewMacro(TopViewStyle);

void styleText(vtkTextProperty* t, int size) {
  t->SetColor(0.95, 0.95, 0.95);
  t->SetFontSize(size);
  t->ShadowOn();
  t->ItalicOff();
  t->BoldOff();
}

// A long legend title ("Height above z-ref (US ft)") on two lines, broken at the space nearest its middle, so it
// stays inside the view's right edge above a legend a tenth of the view wide.
QString wrappedTitle(const QString& t) {
  if (t.size() <= 14) return t;
  int best = -1;
  for (int i = 0; i < t.size(); ++i)
    if (t[i] == ' ' && (best < 0 || std::abs(i - t.size() / 2) < std::abs(best - t.size() / 2))) best = i;
  if (best < 0) return t;
  QString w = t;
  w[best] = '\n';
  return w;
}

}  // namespace

CloudView::CloudView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // VTK defaults to an 8x multisampled framebuffer; under software OpenGL (Mesa llvmpipe) that multiplies the
  // cost of every one of millions of points by the sample count, so draw single-sampled.
  window->SetMultiSamples(0);
  setRenderWindow(window);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.10, 0.11, 0.13);
  renderer_->SetBackground2(0.30, 0.32, 0.36);
  renderer_->GradientBackgroundOn();
  window->AddRenderer(renderer_);
  points_.attach(renderer_);
  points_.setFullDetailReady([this] { requestRender(); });

  legend_ = vtkSmartPointer<vtkScalarBarActor>::New();
  legend_->SetNumberOfLabels(6);
  legend_->SetMaximumWidthInPixels(110);
  legend_->SetPosition(0.88, 0.12);  // room for the longest title, "Height above z-ref (m)"
  legend_->SetWidth(0.09);
  legend_->SetHeight(0.6);
  legend_->SetLabelFormat("%.2f");
  legend_->SetVerticalTitleSeparation(8);  // the title sat on the top label
  legend_->UnconstrainedFontSizeOn();
  styleText(legend_->GetTitleTextProperty(), 14);
  styleText(legend_->GetLabelTextProperty(), 12);
  legend_->SetAnnotationTextProperty(legend_->GetLabelTextProperty());
  legend_->VisibilityOff();
  renderer_->AddActor2D(legend_);

  // What the colouring could not show, and why ("RGB is all zero in this file"), top left.
  notice_ = vtkSmartPointer<vtkTextActor>::New();
  styleText(notice_->GetTextProperty(), 13);
  notice_->GetTextProperty()->SetVerticalJustificationToTop();
  notice_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  notice_->SetPosition(0.015, 0.975);
  notice_->VisibilityOff();
  renderer_->AddActor2D(notice_);

  scale_.attach(renderer_);
  // The scale bar follows every zoom: recompute it just before each frame.
  renderer_->AddObserver(vtkCommand::StartEvent, this, &CloudView::onFrame);

  auto* iren = interactor();
  for (vtkInteractorStyle* s : {static_cast<vtkInteractorStyle*>(vtkInteractorStyleTrackballCamera::New()),
                                static_cast<vtkInteractorStyle*>(TopViewStyle::New())}) {
    s->AddObserver(vtkCommand::StartInteractionEvent, this, &CloudView::onStart);
    s->AddObserver(vtkCommand::EndInteractionEvent, this, &CloudView::onEnd);
    styles_.push_back(vtkSmartPointer<vtkInteractorStyle>::Take(s));
  }
  iren->SetInteractorStyle(styles_[0]);

  auto axes = vtkSmartPointer<vtkAxesActor>::New();
  for (auto* cap : {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(), axes->GetZAxisCaptionActor2D()})
    styleText(cap->GetCaptionTextProperty(), 12);
  axes_ = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
  axes_->SetOrientationMarker(axes);
  axes_->SetInteractor(iren);
  axes_->SetViewport(0.0, 0.0, 0.14, 0.2);
  axes_->SetEnabled(1);
  axes_->InteractiveOff();
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
}

CloudView::~CloudView() = default;

void CloudView::onFrame(vtkObject*, unsigned long, void*) {
  vtkCamera* cam = renderer_->GetActiveCamera();
  const int* size = renderer_->GetSize();
  const double h = std::max(1, size[1]);
  const double mpp = cam->GetParallelProjection()
                         ? 2 * cam->GetParallelScale() / h
                         : 2 * std::tan(cam->GetViewAngle() * M_PI / 360.0) * cam->GetDistance() / h;
  scale_.update(mpp, size[0], size[1]);
  points_.prepareFrame(renderer_);
}

void CloudView::onStart(vtkObject*, unsigned long, void*) {
  points_.setInteracting(true);
  emit cameraMoving(true);
}

void CloudView::onEnd(vtkObject*, unsigned long, void*) {
  points_.setInteracting(false);
  emit cameraMoving(false);
  requestRender();
}

void CloudView::setMapData(std::shared_ptr<const Map> map, const PointGeometry& g,
                           std::shared_ptr<const PickIndex> index) {
  map_ = std::move(map);
  index_ = std::move(index);
  scale_.setUnit(map_ ? crsLengthUnit(map_->crs).symbol : "m");
  points_.setGeometry(g, map_);
  resetView();
}

void CloudView::setColouring(const Colouring& c) {
  points_.setColours(c.rgb);
  const double oldMargin = legendMargin();
  legendStrip_ = legendStripFor(c);
  legend_->SetVisibility(c.lut != nullptr);
  notice_->SetInput(c.note.toStdString().c_str());
  notice_->SetVisibility(!c.note.isEmpty());
  if (c.lut) {
    legend_->SetLookupTable(c.lut);
    legend_->SetTitle(wrappedTitle(c.title).toStdString().c_str());
    legend_->SetLabelFormat(c.labelFormat.toStdString().c_str());

  }
  // A wider strip: zoom out so the map keeps within the part of the view left free. A narrower one (no legend)
  // only re-centres it: zooming in would grow a tall map into the scale bar's strip.
  if (legendMargin() > oldMargin) renderer_->GetActiveCamera()->Zoom((1 - legendMargin()) / (1 - oldMargin));
  applyLegendMargin();
  requestRender();
}

double CloudView::legendStripFor(const Colouring& c) const {
  // Category names ("4 medium vegetation") are drawn left of the swatches, outside the bar's box: the strip must
  // hold them too, or they are written over the map's points.
  auto* lut = vtkLookupTable::SafeDownCast(c.lut);
  if (!lut || !lut->GetIndexedLookup()) return kLegendMargin;
  size_t longest = 0;
  for (vtkIdType k = 0; k < lut->GetNumberOfAnnotatedValues(); ++k)
    longest = std::max(longest, lut->GetAnnotation(k).size());
  const int* size = renderWindow()->GetSize();
  const double W = std::max(200, size[0] > 32 ? size[0] : width());
  const double labelPx = 7.5 * double(longest) + 16;  // 12 px text
  return std::clamp(1 - legend_->GetPosition()[0] + labelPx / W, kLegendMargin, 0.45);
}

QString CloudView::notice() const {
  return notice_->GetVisibility() ? QString::fromUtf8(notice_->GetInput() ? notice_->GetInput() : "") : QString();
}

double CloudView::legendMargin() const { return legend_->GetVisibility() ? legendStrip_ : 0.0; }

void CloudView::applyLegendMargin() {
  // A lens shift: the camera keeps its position and focal point (so rotating and picking are unchanged), but
  // the picture's centre moves left by half the legend's strip, which frees the strip for the legend.
  renderer_->GetActiveCamera()->SetWindowCenter(legendMargin(), 0);
}

void CloudView::setTopView(bool top) {
  top_ = top;
  applyCameraMode();
  resetView();
}

void CloudView::applyCameraMode() {
  interactor()->SetInteractorStyle(styles_[top_ ? 1 : 0]);
  renderer_->GetActiveCamera()->SetParallelProjection(top_);
}

void CloudView::resetView() {
  vtkCamera* cam = renderer_->GetActiveCamera();
  const bool hasMap = map_ && !map_->empty();
  const Bounds b = hasMap ? localBounds(*map_) : Bounds{};
  if (hasMap) {
    const Eigen::Vector3d c = (b.min + b.max) / 2;
    const double span = std::max({b.max.x() - b.min.x(), b.max.y() - b.min.y(), 1.0});
    cam->SetFocalPoint(c.data());
    if (top_) {
      cam->SetPosition(c.x(), c.y(), b.max.z() + 2 * span);
      cam->SetViewUp(0, 1, 0);
    } else {
      // An oblique view from the south, like standing at the field's edge.
      cam->SetPosition(c.x(), c.y() - 1.1 * span, c.z() + 0.8 * span);
      cam->SetViewUp(0, 0, 1);
    }
  }
  // The map's own box, not every actor's: overlays (a grid or markers far from the points) must not shrink it.
  if (hasMap) {
    double box[6] = {b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z()};
    renderer_->ResetCamera(box);
  } else {
    renderer_->ResetCamera();
  }
  applyLegendMargin();
  // ResetCamera fits the bounds to the vertical view angle; a view narrowed by docks (aspect below the 1.6 this
  // oblique framing was tuned on) would cut the field's sides off, so it zooms in less. The legend's strip on
  // the right is not room for the field.
  const double aspect =
      (1 - legendMargin()) * std::max(1.0, static_cast<double>(width())) / std::max(1, height());
  if (!top_) cam->Zoom(1.5 * std::min(1.0, aspect / 1.6));
  if (top_ && hasMap) fitPlanInView(b);
  if (!top_ && hasMap) fitBoundsInView(b);
  renderer_->ResetCameraClippingRange();
  requestRender();
}

void CloudView::fitPlanInView(const Bounds& b) {
  // The map fills the part of the view above the scale bar's strip and left of the legend, so neither covers
  // points (a long plot, taller than wide, reached the bottom edge under the bar).
  vtkCamera* cam = renderer_->GetActiveCamera();
  const int* size = renderWindow()->GetSize();
  const double W = std::max(32, size[0]), H = std::max(32, size[1]);
  const double freeW = W * (1 - legendMargin()), freeH = H - kScaleBarStripPx;
  const double perPixel = std::max((b.max.x() - b.min.x()) / (0.92 * freeW), (b.max.y() - b.min.y()) / (0.92 * freeH));
  if (!(perPixel > 0)) return;
  cam->SetParallelScale(0.5 * H * perPixel);
  // Down by half the strip: the map's centre sits in the middle of the free part.
  double fp[3], pos[3];
  cam->GetFocalPoint(fp), cam->GetPosition(pos);
  const double dy = 0.5 * kScaleBarStripPx * perPixel;
  cam->SetFocalPoint(fp[0], fp[1] - dy, fp[2]);
  cam->SetPosition(pos[0], pos[1] - dy, pos[2]);
}

void CloudView::fitBoundsInView(const Bounds& b) {
  // The zoom above fits the bounding sphere, which leaves a flat field small in the lower half of an oblique
  // view. Here the 8 corners of the map's box are projected and the camera panned and zoomed until their
  // outline fills the part of the view the legend leaves free (two rounds: perspective is not linear).
  vtkCamera* cam = renderer_->GetActiveCamera();
  const int* size = renderWindow()->GetSize();
  const double W = size[0], H = size[1];
  if (W < 32 || H < 32) return;  // not laid out yet: keep the sphere fit
  const double usableW = W * (1 - legendMargin());
  for (int round = 0; round < 2; ++round) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int c = 0; c < 8; ++c) {
      renderer_->SetWorldPoint(c & 1 ? b.max.x() : b.min.x(), c & 2 ? b.max.y() : b.min.y(),
                               c & 4 ? b.max.z() : b.min.z(), 1.0);
      renderer_->WorldToDisplay();
      double d[3];
      renderer_->GetDisplayPoint(d);
      x0 = std::min(x0, d[0]), x1 = std::max(x1, d[0]), y0 = std::min(y0, d[1]), y1 = std::max(y1, d[1]);
    }
    if (!(x1 > x0) || !(y1 > y0) || !std::isfinite(x0 + x1 + y0 + y1)) return;
    // Pan: the outline's centre onto the free part's centre, at the focal point's depth.
    double fp[3], pos[3], up[3];
    cam->GetFocalPoint(fp), cam->GetPosition(pos), cam->GetViewUp(up);
    const Eigen::Vector3d f(fp[0], fp[1], fp[2]), e(pos[0], pos[1], pos[2]), u0(up[0], up[1], up[2]);
    const Eigen::Vector3d dir = (f - e).normalized();
    const Eigen::Vector3d right = dir.cross(u0).normalized(), upv = right.cross(dir);
    const double perPixel = 2 * std::tan(cam->GetViewAngle() * M_PI / 360.0) * (f - e).norm() / H;
    const double dx = usableW / 2 - (x0 + x1) / 2, dy = (H + kScaleBarStripPx) / 2 - (y0 + y1) / 2;
    const Eigen::Vector3d shift = -(dx * right + dy * upv) * perPixel;
    const Eigen::Vector3d f2 = f + shift, e2 = e + shift;
    cam->SetFocalPoint(f2.data());
    cam->SetPosition(e2.data());
    cam->Zoom(std::clamp(std::min(0.92 * usableW / (x1 - x0), 0.88 * (H - kScaleBarStripPx) / (y1 - y0)), 0.5, 4.0));
  }
}

void CloudView::setPointSize(double px) {
  points_.setPointSize(px);
  requestRender();
}

void CloudView::setTool(Tool* tool) {
  if (tool_) tool_->deactivate();
  tool_ = tool;
  toolOwnsMouse_ = false;
  if (tool_) {
    tool_->activate();
    if (tool_->wantsTopView() && !top_) setTopView(true);
  }
}

void CloudView::requestRender() {
  if (renderQueued_) return;
  renderQueued_ = true;
  QTimer::singleShot(0, this, [this] {
    renderQueued_ = false;
    renderWindow()->Render();
  });
}

QPoint CloudView::worldToWidget(const Eigen::Vector3d& p) const {
  renderer_->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer_->WorldToDisplay();
  double d[3];
  renderer_->GetDisplayPoint(d);
  const double dpr = devicePixelRatioF();
  return QPoint(static_cast<int>(std::lround(d[0] / dpr)), static_cast<int>(std::lround(height() - d[1] / dpr)));
}

double CloudView::worldPerPixelAt(double depth) const {
  vtkCamera* cam = renderer_->GetActiveCamera();
  const double h = std::max(1, height());
  if (cam->GetParallelProjection()) return 2 * cam->GetParallelScale() / h;
  return 2 * std::tan(cam->GetViewAngle() * M_PI / 360.0) * depth / h;
}

ViewEvent CloudView::pickAt(const QPoint& px) const {
  ViewEvent ev;
  ev.pixel = px;
  ev.topView = top_;
  if (!map_ || map_->empty()) return ev;
  const double dpr = devicePixelRatioF();
  auto toWorld = [&](double zDisplay) {
    renderer_->SetDisplayPoint(px.x() * dpr, (height() - px.y()) * dpr, zDisplay);
    renderer_->DisplayToWorld();
    double w[4];
    renderer_->GetWorldPoint(w);
    return Eigen::Vector3d(w[0] / w[3], w[1] / w[3], w[2] / w[3]);
  };
  const Eigen::Vector3d nearP = toWorld(0.0), farP = toWorld(1.0);
  const std::vector<uint8_t>& visible = points_.visibleMask();
  if (top_) {
    ev.valid = true;
    ev.world = nearP;
    ev.worldPerPixel = worldPerPixelAt(0);
    if (index_) {
      int64_t best = -1;
      float z = std::numeric_limits<float>::lowest();
      index_->forEachInDisc(nearP.x(), nearP.y(), 4 * ev.worldPerPixel, [&](uint32_t i) {
        if ((visible.empty() || visible[i]) && map_->points[i].z() > z) z = map_->points[i].z(), best = i;
      });
      if (best >= 0) ev.onPoint = true, ev.pointIndex = best, ev.world.z() = z;
    }
    return ev;
  }
  // 3D: the visible point nearest the camera within a few pixels of the ray (the decimated subset is dense enough).
  const Eigen::Vector3d dir = (farP - nearP).normalized();
  const double pxAtUnit = worldPerPixelAt(1.0);
  double bestT = std::numeric_limits<double>::max();
  int64_t best = -1;
  auto test = [&](uint32_t i) {
    if (!visible.empty() && !visible[i]) return;
    const Eigen::Vector3d q = map_->points[i].cast<double>() - nearP;
    const double t = q.dot(dir);
    if (t <= 0 || t >= bestT) return;
    const double tol = 4 * pxAtUnit * t;
    if ((q - t * dir).squaredNorm() <= tol * tol) bestT = t, best = i;
  };
  // What the last frame drew: the front-most points at rest, the level of detail while moving.
  const std::vector<uint32_t>& drawn = points_.drawnIds();
  if (!drawn.empty())
    for (uint32_t i : drawn) test(i);
  else
    for (uint32_t i = 0; i < map_->size(); ++i) test(i);
  if (best >= 0) {
    ev.valid = ev.onPoint = true;
    ev.pointIndex = best;
    ev.world = map_->points[best].cast<double>();
    ev.worldPerPixel = pxAtUnit * bestT;
  }
  return ev;
}

bool CloudView::routeToTool(QEvent* e) {
  if (e->type() == QEvent::KeyPress) return tool_ && tool_->key(static_cast<QKeyEvent*>(e)->key());
  auto* me = static_cast<QMouseEvent*>(e);
  if (e->type() == QEvent::MouseMove) {
    static QElapsedTimer hover;
    const bool due = top_ || !hover.isValid() || hover.elapsed() > 40;
    if (!due && !toolOwnsMouse_) return false;
    hover.restart();
    ViewEvent ev = pickAt(me->pos());
    ev.modifiers = me->modifiers();
    emit cursorMoved(ev);
    return tool_ && tool_->move(ev) && toolOwnsMouse_;
  }
  if (!tool_ || me->button() != Qt::LeftButton) return false;
  ViewEvent ev = pickAt(me->pos());
  ev.button = me->button();
  ev.modifiers = me->modifiers();
  if (e->type() == QEvent::MouseButtonPress) {
    setFocus();
    toolOwnsMouse_ = tool_->press(ev);
    return toolOwnsMouse_;
  }
  if (e->type() == QEvent::MouseButtonDblClick) {
    toolOwnsMouse_ = tool_->doubleClick(ev);
    return toolOwnsMouse_;
  }
  if (e->type() == QEvent::MouseButtonRelease && toolOwnsMouse_) {
    toolOwnsMouse_ = false;
    tool_->release(ev);
    return true;
  }
  return false;
}

bool CloudView::event(QEvent* e) {
  switch (e->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::KeyPress:
      if (routeToTool(e)) return true;
      break;
    default:
      break;
  }
  return QVTKOpenGLNativeWidget::event(e);
}

bool CloudView::saveScreenshot(const QString& path) {
  // A screenshot is always full detail, even straight after a camera change.
  points_.prepareFullDetailNow(renderer_);
  renderWindow()->Render();
  const QImage img = grabFramebuffer();
  return !img.isNull() && img.save(path, "PNG");
}

}  // namespace cc::ui

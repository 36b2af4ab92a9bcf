#include "tools/PlotGridTool.h"

#include <cmath>

#include "ProjectModel.h"
#include "cropcloud/geo.h"
#include "view/Overlay.h"

namespace cc::ui {
namespace {
Eigen::Vector2d axisU(const PlotGrid& g) { return {std::cos(g.angleRad), std::sin(g.angleRad)}; }
Eigen::Vector2d axisV(const PlotGrid& g) { return {-std::sin(g.angleRad), std::cos(g.angleRad)}; }
double extentU(const PlotGrid& g) { return (g.cols - 1) * g.colPitchM + g.plotLengthM; }
double extentV(const PlotGrid& g) { return (g.rows - 1) * g.rowPitchM + g.plotWidthM; }
Eigen::Vector2d centreOf(const PlotGrid& g) {
  return g.origin + 0.5 * extentU(g) * axisU(g) + 0.5 * extentV(g) * axisV(g);
}
// The handle sits beyond the middle of the grid's far edge along the plot length, clear of the plots.
double handleDistanceM(const PlotGrid& g) { return std::max(1.5, 0.08 * extentU(g)); }
double handleRadiusM(const PlotGrid& g) { return std::max(0.3, 0.015 * std::max(extentU(g), extentV(g))); }
Eigen::Vector2d rotate(const Eigen::Vector2d& p, double a) {
  return {std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y()};
}
PlotGrid rotated(PlotGrid g, double da) {
  const Eigen::Vector2d c = centreOf(g);
  g.origin = c + rotate(g.origin - c, da);
  g.angleRad = std::remainder(g.angleRad + da, 2 * M_PI);
  // Nudges are offsets in the map frame: they turn with the grid so each box keeps its place within it.
  for (Eigen::Vector2d& n : g.nudges) n = rotate(n, da);
  return g;
}
}  // namespace

PlotGridTool::PlotGridTool(ProjectModel* model, QObject* parent) : Tool(parent), model_(model) {
  nudgeTimer_.setSingleShot(true);
  nudgeTimer_.setInterval(400);
  connect(&nudgeTimer_, &QTimer::timeout, this, &PlotGridTool::flushNudge);
  connect(model_, &ProjectModel::plotGridChanged, this, [this] {
    if (drag_ == Drag::None && !nudgeTimer_.isActive()) clearPending();
  });
}

Eigen::Vector2d PlotGridTool::toLocal(const Eigen::Vector2d& o) const { return o - model_->map()->offset.head<2>(); }

const PlotGrid* PlotGridTool::base() const {
  if (preview_) return &*preview_;
  return model_->plotGrid() ? &*model_->plotGrid() : nullptr;
}

std::optional<Eigen::Vector2d> PlotGridTool::centre() const {
  const PlotGrid* g = base();
  if (!g || !model_->hasMap()) return std::nullopt;
  return toLocal(centreOf(*g));
}

std::optional<Eigen::Vector2d> PlotGridTool::rotationHandle() const {
  const PlotGrid* g = base();
  if (!g || !model_->hasMap()) return std::nullopt;
  return toLocal(centreOf(*g) + (0.5 * extentU(*g) + handleDistanceM(*g)) * axisU(*g));
}

int PlotGridTool::cellAt(const PlotGrid& g, const Eigen::Vector2d& local) const {
  const Eigen::Vector2d p = local + model_->map()->offset.head<2>();
  const std::vector<PlotCell> cells = plotCells(g);
  for (size_t k = 0; k < cells.size(); ++k)
    if (pointInRing(Ring(cells[k].corners.begin(), cells[k].corners.end()), p.x(), p.y()))
      return (cells[k].row - 1) * g.cols + (cells[k].col - 1);
  return -1;
}

bool PlotGridTool::insideExtent(const PlotGrid& g, const Eigen::Vector2d& local) const {
  const Eigen::Vector2d d = local + model_->map()->offset.head<2>() - g.origin;
  const double u = d.dot(axisU(g)), v = d.dot(axisV(g));
  return u >= 0 && v >= 0 && u <= extentU(g) && v <= extentV(g);
}

void PlotGridTool::deactivate() {
  flushNudge();
  drag_ = Drag::None;
  Tool::deactivate();
  emit previewChanged();
}

void PlotGridTool::clearPending() {
  if (!preview_) return;
  preview_.reset();
  emit previewChanged();
}

bool PlotGridTool::press(const ViewEvent& ev) {
  const PlotGrid* g = base();
  if (!model_->hasMap() || !ev.valid || !g) return false;
  flushNudge();
  const Eigen::Vector2d p = ev.world.head<2>();
  pressLocal_ = p;
  pressPixel_ = ev.pixel;
  pressModifiers_ = ev.modifiers;
  handleGrabM_ = std::max(handleRadiusM(*g), 10 * ev.worldPerPixel);
  if ((p - *rotationHandle()).norm() <= handleGrabM_) {
    drag_ = Drag::Rotate;
  } else if (insideExtent(*g, p) || cellAt(*g, p) >= 0) {
    drag_ = Drag::Pending;
    cell_ = cellAt(*g, p);
  } else {
    return false;  // outside the grid the mouse pans the view
  }
  state_ = State::Dragging;
  start_ = *g;  // g may point into preview_: copy before anything replaces it
  preview_ = start_;
  return true;
}

PlotGrid PlotGridTool::dragged(const Eigen::Vector2d& p) const {
  PlotGrid g = start_;
  const Eigen::Vector2d delta = p - pressLocal_;  // a displacement: the same in the local and original frames
  if (drag_ == Drag::Move) {
    g.origin += delta;
  } else if (drag_ == Drag::Nudge) {
    g.normalise();
    g.nudges[static_cast<size_t>(cell_)] += delta;
  } else if (drag_ == Drag::Rotate) {
    const Eigen::Vector2d c = toLocal(centreOf(start_));
    const Eigen::Vector2d a = pressLocal_ - c, b = p - c;
    if (a.norm() > 1e-6 && b.norm() > 1e-6) g = rotated(g, std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  }
  return g;
}

bool PlotGridTool::move(const ViewEvent& ev) {
  if (drag_ == Drag::None || !ev.valid) return false;
  if (drag_ == Drag::Pending) {
    if ((ev.pixel - pressPixel_).manhattanLength() < 4) return true;
    drag_ = (pressModifiers_ & Qt::ShiftModifier) && cell_ >= 0 ? Drag::Nudge : Drag::Move;
  }
  preview_ = dragged(ev.world.head<2>());
  emit previewChanged();
  return true;
}

bool PlotGridTool::release(const ViewEvent& ev) {
  if (drag_ == Drag::None) return false;
  const Drag d = drag_;
  if (d != Drag::Pending && ev.valid) preview_ = dragged(ev.world.head<2>());
  drag_ = Drag::None;
  state_ = State::Idle;
  if (d == Drag::Pending) {
    preview_.reset();
    click();
  } else {
    if (d == Drag::Nudge) selectCell(cell_);  // so the arrow keys go on nudging the plot just dragged
    send(*preview_, d == Drag::Move ? tr("Move plot grid") : d == Drag::Rotate ? tr("Rotate plot grid") : tr("Nudge plot"));
  }
  emit previewChanged();
  return true;
}

void PlotGridTool::click() {
  if (cell_ < 0) return;
  PlotGrid g = start_;
  g.normalise();
  const int row = cell_ / g.cols + 1, col = cell_ % g.cols + 1;
  const QString id = QString::fromStdString(plotId(row, col, g.rows, g.cols));
  if (pressModifiers_ & Qt::ControlModifier) {
    const bool on = !g.enabled[static_cast<size_t>(cell_)];
    if (!on && enabledPlots(g).size() <= 1)
      return emit message(tr("%1 is the last enabled plot: a grid needs at least one.").arg(id));
    g.enabled[static_cast<size_t>(cell_)] = on;
    send(g, on ? tr("Enable plot %1").arg(id) : tr("Disable plot %1").arg(id));
    return;
  }
  if (!g.enabled[static_cast<size_t>(cell_)]) {
    model_->selectPlot(-1);
    return emit message(tr("%1 is disabled: Ctrl+click enables it.").arg(id));
  }
  selectCell(cell_);
}

void PlotGridTool::selectCell(int cell) {
  const PlotGrid* g = base();
  if (!g || cell < 0) return;
  const int row = cell / g->cols + 1, col = cell % g->cols + 1;
  const auto& plots = model_->plotTable().plots;
  for (size_t k = 0; k < plots.size(); ++k)
    if (plots[k].cell.row == row && plots[k].cell.col == col) return model_->selectPlot(static_cast<int>(k));
}

void PlotGridTool::send(PlotGrid g, const QString& text) {
  preview_ = g;
  emit gridEdited(g, text);
}

int PlotGridTool::selectedCell() const {
  const PlotGrid* g = base();
  const auto& plots = model_->plotTable().plots;
  const int sel = model_->selectedPlot();
  if (!g || sel < 0 || sel >= static_cast<int>(plots.size())) return -1;
  return (plots[sel].cell.row - 1) * g->cols + (plots[sel].cell.col - 1);
}

void PlotGridTool::flushNudge() {
  nudgeTimer_.stop();
  if (nudgeCell_ < 0) return;
  const int cell = nudgeCell_;
  nudgeCell_ = -1;
  const PlotGrid* g = base();
  if (!g || pendingNudge_.isZero()) return;
  PlotGrid n = *g;
  n.normalise();
  n.nudges[static_cast<size_t>(cell)] += pendingNudge_;
  pendingNudge_.setZero();
  send(n, tr("Nudge plot"));
}

bool PlotGridTool::key(int k) {
  if (k == Qt::Key_Escape && drag_ != Drag::None) {
    drag_ = Drag::None;
    state_ = State::Idle;
    preview_.reset();
    emit previewChanged();
    return true;
  }
  const int cell = selectedCell();
  if (cell < 0) return false;
  if (k == Qt::Key_Delete || k == Qt::Key_Backspace) {
    flushNudge();
    cell_ = cell;
    start_ = *base();
    pressModifiers_ = Qt::ControlModifier;
    click();
    return true;
  }
  Eigen::Vector2d step(0, 0);
  if (k == Qt::Key_Left) step.x() = -kNudgeStepM;
  else if (k == Qt::Key_Right) step.x() = kNudgeStepM;
  else if (k == Qt::Key_Up) step.y() = kNudgeStepM;
  else if (k == Qt::Key_Down) step.y() = -kNudgeStepM;
  else return false;
  if (nudgeCell_ != cell) flushNudge();
  nudgeCell_ = cell;
  pendingNudge_ += step;
  nudgeTimer_.start();
  emit previewChanged();
  return true;
}

void PlotGridTool::drawPreview(Overlay& o, double z) const {
  const PlotGrid* g = base();
  if (!g || !model_->hasMap()) return;
  auto at = [&](const Eigen::Vector2d& original) {
    const Eigen::Vector2d l = toLocal(original);
    return Eigen::Vector3d(l.x(), l.y(), z);
  };
  PlotGrid shown = *g;
  if (nudgeCell_ >= 0) {
    shown.normalise();
    shown.nudges[static_cast<size_t>(nudgeCell_)] += pendingNudge_;
  }
  if (preview_ || nudgeCell_ >= 0) {
    for (const PlotCell& c : plotCells(shown)) {
      std::vector<Eigen::Vector3d> ring;
      for (const Eigen::Vector2d& p : c.corners) ring.push_back(at(p));
      o.polyline(ring, true, c.enabled ? colours::white : Rgb{150, 150, 150});
    }
  }
  // The rotation handle: a spoke from the far edge's middle to a ring with a cross in it.
  const Eigen::Vector2d u = axisU(shown), c = centreOf(shown);
  const Eigen::Vector2d edge = c + 0.5 * extentU(shown) * u;
  const Eigen::Vector2d handle = edge + handleDistanceM(shown) * u;
  const double r = handleRadiusM(shown);
  o.segment(at(edge), at(handle - r * u), colours::yellow);
  o.circle(at(handle), r, colours::yellow, 36);
  o.cross(at(handle), 0.5 * r, colours::yellow);
  o.cross(at(c), 0.5 * r, colours::yellow);
}

}  // namespace cc::ui

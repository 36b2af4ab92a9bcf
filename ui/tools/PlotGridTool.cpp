#include "tools/PlotGridTool.h"

#include <cmath>

#include "ProjectModel.h"
#include "view/Overlay.h"

namespace cc::ui {
namespace {
// The handle sits beyond the middle of the grid's far side across the rows, clear of the plots (and of the colour
// legend at the view's right edge).
double handleDistanceM(const PlotGrid& g) { return std::max(1.0, 0.08 * gridExtent(g).y()); }
double handleRadiusM(const PlotGrid& g) { return std::max(0.3, 0.015 * gridExtent(g).maxCoeff()); }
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
  return toLocal(gridCentre(*g));
}

std::optional<Eigen::Vector2d> PlotGridTool::rotationHandle() const {
  const PlotGrid* g = base();
  if (!g || !model_->hasMap()) return std::nullopt;
  return toLocal(gridCentre(*g) + (0.5 * gridExtent(*g).y() + handleDistanceM(*g)) * gridAxisV(*g));
}

int PlotGridTool::cellAt(const PlotGrid& g, const Eigen::Vector2d& local) const {
  return cc::cellAt(g, local + model_->map()->offset.head<2>());
}

bool PlotGridTool::insideExtent(const PlotGrid& g, const Eigen::Vector2d& local) const {
  const Eigen::Vector2d uv = gridCoordinates(g, local + model_->map()->offset.head<2>()), e = gridExtent(g);
  return uv.x() >= 0 && uv.y() >= 0 && uv.x() <= e.x() && uv.y() <= e.y();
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
    const Eigen::Vector2d c = toLocal(gridCentre(start_));
    const Eigen::Vector2d a = pressLocal_ - c, b = p - c;
    if (a.norm() > 1e-6 && b.norm() > 1e-6) g = rotatedGrid(g, std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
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
  // A drag that ends where it began changes nothing: no edit would land to clear the preview.
  if (plotGridToJson(g) == model_->project().plotGridJson) {
    preview_.reset();
    return;
  }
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
  // The rotation handle: a spoke from the far side's middle to a ring with a cross in it.
  const Eigen::Vector2d v = gridAxisV(shown), c = gridCentre(shown);
  const Eigen::Vector2d edge = c + 0.5 * gridExtent(shown).y() * v;
  const Eigen::Vector2d handle = edge + handleDistanceM(shown) * v;
  const double r = handleRadiusM(shown);
  o.segment(at(edge), at(handle - r * v), colours::yellow);
  o.circle(at(handle), r, colours::yellow, 36);
  o.cross(at(handle), 0.5 * r, colours::yellow);
  o.cross(at(c), 0.5 * r, colours::yellow);
}

}  // namespace cc::ui

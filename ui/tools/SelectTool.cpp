#include "tools/SelectTool.h"

#include "ProjectModel.h"
#include "commands/SelectionCommands.h"
#include "cropcloud/geo.h"
#include "view/Overlay.h"

namespace cc::ui {
namespace {
// A press that moves less than this many pixels before its release is a click (a lasso vertex), not a box drag.
constexpr int kDragPixels = 6;
const Rgb kPreview{255, 90, 220};
}  // namespace

SelectTool::SelectTool(ProjectModel* model, QObject* parent) : Tool(parent), model_(model) {}

void SelectTool::deactivate() {
  mode_ = Mode::None;
  lasso_.clear();
  pressed_ = false;
  Tool::deactivate();
  emit previewChanged();
}

int SelectTool::selectionAt(const Eigen::Vector2d& p) const {
  const auto& sel = model_->project().selections;
  const Eigen::Vector2d o = p + model_->map()->offset.head<2>();
  // The last drawn (topmost) selection wins where selections overlap.
  for (int k = static_cast<int>(sel.size()) - 1; k >= 0; --k)
    if (sel[k].polygon.size() >= 3 && pointInRing(sel[k].polygon, o.x(), o.y())) return k;
  return -1;
}

bool SelectTool::press(const ViewEvent& ev) {
  if (!model_->hasMap() || !ev.valid) return false;
  pressed_ = true;
  pressPixel_ = ev.pixel;
  cursor_ = ev.world.head<2>();
  if (mode_ != Mode::Lasso) anchor_ = cursor_;
  state_ = State::Placing;
  return true;
}

bool SelectTool::move(const ViewEvent& ev) {
  if (!ev.valid || (mode_ == Mode::None && !pressed_)) return false;
  cursor_ = ev.world.head<2>();
  if (pressed_ && mode_ == Mode::None && (ev.pixel - pressPixel_).manhattanLength() > kDragPixels) {
    mode_ = Mode::Box;
    state_ = State::Dragging;
  }
  emit previewChanged();
  return true;
}

bool SelectTool::release(const ViewEvent& ev) {
  if (!pressed_) return false;
  pressed_ = false;
  if (ev.valid) cursor_ = ev.world.head<2>();
  if (mode_ == Mode::Box) {
    mode_ = Mode::None;
    state_ = State::Idle;
    const Eigen::Vector2d lo = anchor_.cwiseMin(cursor_), hi = anchor_.cwiseMax(cursor_);
    if ((hi - lo).minCoeff() > 0) add({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}});
    emit previewChanged();
    return true;
  }
  if (mode_ == Mode::None) {
    // A plain click inside an existing selection picks it; elsewhere it starts a lasso.
    const int hit = selectionAt(cursor_);
    if (hit >= 0) {
      model_->selectSelection(hit);
      state_ = State::Idle;
      return true;
    }
    mode_ = Mode::Lasso;
    lasso_ = {cursor_};
    emit message(tr("Lasso: click the next vertices; double-click or Enter closes it, Esc cancels."));
  } else if (lasso_.empty() || (lasso_.back() - cursor_).norm() > 1e-9) {
    lasso_.push_back(cursor_);
  }
  emit previewChanged();
  return true;
}

bool SelectTool::doubleClick(const ViewEvent& ev) {
  if (mode_ != Mode::Lasso) return false;
  // The first click of the double click already placed the last vertex.
  (void)ev;
  closeLasso();
  return true;
}

bool SelectTool::closeLasso() {
  if (mode_ != Mode::Lasso) return false;
  if (lasso_.size() < 3) {
    emit message(tr("A lasso needs at least 3 vertices."));
    return false;
  }
  std::vector<Eigen::Vector2d> poly = lasso_;
  mode_ = Mode::None;
  state_ = State::Idle;
  lasso_.clear();
  add(std::move(poly));
  emit previewChanged();
  return true;
}

void SelectTool::add(std::vector<Eigen::Vector2d> local) {
  SelectionShape s;
  s.name = nextSelectionName(model_->project());
  for (auto& v : local) s.polygon.push_back(v + model_->map()->offset.head<2>());
  model_->undoStack()->push(new AddSelectionCommand(model_, s));
  emit message(tr("%1 added: run percentiles or clustering on it in the Selection dock.").arg(QString::fromStdString(s.name)));
}

bool SelectTool::key(int k) {
  if (k == Qt::Key_Return || k == Qt::Key_Enter) return closeLasso() || mode_ == Mode::Lasso;
  if (k == Qt::Key_Escape && mode_ != Mode::None) {
    mode_ = Mode::None;
    lasso_.clear();
    pressed_ = false;
    state_ = State::Idle;
    emit previewChanged();
    return true;
  }
  if (k == Qt::Key_Backspace && mode_ == Mode::Lasso) {
    lasso_.pop_back();
    if (lasso_.empty()) mode_ = Mode::None, state_ = State::Idle;
    emit previewChanged();
    return true;
  }
  if ((k == Qt::Key_Delete || k == Qt::Key_Backspace) && model_->selectedSelection() >= 0) {
    model_->undoStack()->push(new RemoveSelectionCommand(model_, model_->selectedSelection()));
    return true;
  }
  return false;
}

void SelectTool::drawPreview(Overlay& o, double z) const {
  auto at = [z](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), z); };
  if (mode_ == Mode::Box) {
    const Eigen::Vector2d lo = anchor_.cwiseMin(cursor_), hi = anchor_.cwiseMax(cursor_);
    o.polyline({at(lo), at({hi.x(), lo.y()}), at(hi), at({lo.x(), hi.y()})}, true, kPreview);
  } else if (mode_ == Mode::Lasso && !lasso_.empty()) {
    std::vector<Eigen::Vector3d> ring;
    for (const auto& v : lasso_) ring.push_back(at(v));
    o.polyline(ring, false, kPreview);
    // The rubber band to the cursor and back to the first vertex shows the shape Enter would close.
    o.dashed(at(lasso_.back()), at(cursor_), 0.1, 0.08, kPreview);
    if (lasso_.size() >= 2) o.dashed(at(cursor_), at(lasso_.front()), 0.1, 0.08, kPreview);
    for (const auto& v : lasso_) o.marker(at(v), kPreview);
  }
}

}  // namespace cc::ui

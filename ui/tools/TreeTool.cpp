#include "tools/TreeTool.h"

#include <algorithm>

#include "ProjectModel.h"
#include "commands/ProjectCommands.h"
#include "view/Overlay.h"

namespace cc::ui {

TreeTool::TreeTool(ProjectModel* model, QObject* parent) : Tool(parent), model_(model) {}

Eigen::Vector2d TreeTool::local(const Eigen::Vector2d& o) const { return o - model_->map()->offset.head<2>(); }

int TreeTool::treeAt(const Eigen::Vector2d& p) const {
  const auto& trees = model_->project().trees;
  int best = -1;
  double bestD = 0;
  for (size_t k = 0; k < trees.size(); ++k) {
    const double d = (local(trees[k].centre) - p).norm();
    if (d <= trees[k].radiusM && (best < 0 || d < bestD)) best = static_cast<int>(k), bestD = d;
  }
  return best;
}

void TreeTool::deactivate() {
  drag_ = Drag::None;
  Tool::deactivate();
  emit previewChanged();
}

bool TreeTool::press(const ViewEvent& ev) {
  if (!model_->hasMap() || !ev.valid) return false;
  const Eigen::Vector2d p = ev.world.head<2>();
  const double grab = 8 * ev.worldPerPixel;
  const int sel = model_->selectedTree();
  const auto& trees = model_->project().trees;
  if (sel >= 0 && sel < static_cast<int>(trees.size())) {
    const double d = (local(trees[sel].centre) - p).norm();
    if (std::abs(d - trees[sel].radiusM) <= grab) {
      drag_ = Drag::Resize, dragIndex_ = sel, ++dragId_, state_ = State::Dragging;
      return true;
    }
  }
  const int hit = treeAt(p);
  if (hit >= 0) {
    model_->selectTree(hit);
    drag_ = Drag::Move, dragIndex_ = hit, ++dragId_, state_ = State::Dragging;
    grabOffset_ = local(trees[hit].centre) - p;
    return true;
  }
  model_->selectTree(-1);
  centre_ = p;
  radius_ = 0;
  state_ = State::Placing;
  emit previewChanged();
  return true;
}

bool TreeTool::move(const ViewEvent& ev) {
  if (!ev.valid || state_ == State::Idle) return false;
  const Eigen::Vector2d p = ev.world.head<2>();
  if (state_ == State::Placing) {
    radius_ = (p - centre_).norm();
    emit previewChanged();
    return true;
  }
  TreeMark t = model_->project().trees.at(dragIndex_);
  if (drag_ == Drag::Move) {
    t.centre = p + grabOffset_ + model_->map()->offset.head<2>();
  } else {
    t.radiusM = std::max(0.05, (p - local(t.centre)).norm());
  }
  model_->undoStack()->push(
      new EditTreeCommand(model_, dragIndex_, t, dragId_, drag_ == Drag::Move ? tr("Move tree") : tr("Resize tree")));
  return true;
}

bool TreeTool::release(const ViewEvent& ev) {
  if (state_ == State::Placing) {
    if (ev.valid) radius_ = (ev.world.head<2>() - centre_).norm();
    // A plain click (no drag) reuses the last radius, so a row of similar trees is quick to mark.
    if (radius_ < 4 * ev.worldPerPixel) radius_ = lastRadiusM_;
    lastRadiusM_ = radius_ = std::max(0.05, radius_);
    TreeMark t;
    t.furrow = model_->project().activeFurrow;
    t.centre = centre_ + model_->map()->offset.head<2>();
    t.radiusM = radius_;
    model_->undoStack()->push(new AddTreeCommand(model_, t));
  } else if (state_ == State::Dragging) {
    move(ev);
  }
  state_ = State::Idle;
  drag_ = Drag::None;
  emit previewChanged();
  return true;
}

bool TreeTool::newFurrow() {
  const auto& p = model_->project();
  const bool used = std::any_of(p.trees.begin(), p.trees.end(), [&](const TreeMark& t) {
    return t.furrow == p.activeFurrow;
  });
  if (!used) {
    emit message(tr("Furrow %1 has no tree yet: mark its trees before starting a new furrow.").arg(p.activeFurrow));
    return false;
  }
  model_->undoStack()->push(new SetActiveFurrowCommand(model_, p.activeFurrow + 1));
  emit message(tr("Furrow %1 started: click the centre of its first tree.").arg(p.activeFurrow + 1));
  return true;
}

bool TreeTool::key(int k) {
  if (k == Qt::Key_Space) return newFurrow(), true;
  if ((k == Qt::Key_Delete || k == Qt::Key_Backspace) && model_->selectedTree() >= 0) {
    model_->undoStack()->push(new RemoveTreeCommand(model_, model_->selectedTree()));
    return true;
  }
  if (k == Qt::Key_Escape && state_ == State::Placing) {
    state_ = State::Idle;
    emit previewChanged();
    return true;
  }
  return false;
}

void TreeTool::drawPreview(Overlay& o, double z) const {
  if (state_ != State::Placing) return;
  const Eigen::Vector3d c(centre_.x(), centre_.y(), z);
  o.cross(c, 0.3, colours::red);
  if (radius_ > 0) o.circle(c, radius_, colours::red);
}

}  // namespace cc::ui

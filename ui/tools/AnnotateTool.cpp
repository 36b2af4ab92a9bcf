#include "tools/AnnotateTool.h"

#include <cmath>

#include "ProjectModel.h"
#include "commands/AnnotationCommands.h"
#include "cropcloud/geo.h"
#include "view/Overlay.h"

namespace cc::ui {

AnnotateTool::AnnotateTool(ProjectModel* model, QObject* parent) : Tool(parent), model_(model) {}

Eigen::Vector2d AnnotateTool::toLocal(const Eigen::Vector2d& o) const { return o - model_->map()->offset.head<2>(); }

void AnnotateTool::setShape(Shape s) {
  if (s == shape_) return;
  drawing_.clear();
  state_ = State::Idle;
  shape_ = s;
  emit previewChanged();
}

void AnnotateTool::deactivate() {
  drawing_.clear();
  drag_ = Drag::None;
  Tool::deactivate();
  emit previewChanged();
}

int AnnotateTool::annotationAt(const Eigen::Vector2d& p, double grab, int* vertex) const {
  const auto& all = model_->project().annotations;
  const int sel = model_->selectedAnnotation();
  *vertex = -1;
  std::vector<int> order;
  if (sel >= 0 && sel < static_cast<int>(all.size())) order.push_back(sel);
  for (int k = static_cast<int>(all.size()) - 1; k >= 0; --k)
    if (k != sel) order.push_back(k);
  for (int k : order) {
    const Annotation& a = all[static_cast<size_t>(k)];
    for (size_t v = 0; v < a.vertices.size(); ++v)
      if ((toLocal(a.vertices[v]) - p).norm() <= grab) {
        if (a.kind == "polygon") *vertex = static_cast<int>(v);
        return k;
      }
    if (a.kind == "polygon") {
      const Eigen::Vector2d o = p + model_->map()->offset.head<2>();
      if (pointInRing(a.vertices, o.x(), o.y())) return k;
    }
  }
  return -1;
}

bool AnnotateTool::press(const ViewEvent& ev) {
  if (!model_->hasMap() || !ev.valid) return false;
  const Eigen::Vector2d p = ev.world.head<2>();
  pressLocal_ = cursor_ = p;
  pressPixel_ = ev.pixel;
  moved_ = false;
  swallowRelease_ = false;
  if (state_ == State::Placing) return true;  // the vertex goes in on release
  int vertex = -1;
  const int hit = annotationAt(p, 10 * ev.worldPerPixel, &vertex);
  if (hit >= 0) {
    model_->selectAnnotation(hit);
    drag_ = vertex >= 0 ? Drag::Vertex : Drag::Whole;
    dragIndex_ = hit, dragVertex_ = vertex, ++dragId_;
    startVertices_ = model_->project().annotations[static_cast<size_t>(hit)].vertices;
    state_ = State::Dragging;
    return true;
  }
  model_->selectAnnotation(-1);
  if (shape_ == Shape::Marker) {
    drag_ = Drag::Marker;
    state_ = State::Dragging;
  } else {
    drawing_ = {p};
    state_ = State::Placing;
    emit message(tr("Click the polygon's vertices; double-click or Enter closes it, Escape cancels."));
  }
  emit previewChanged();
  return true;
}

bool AnnotateTool::move(const ViewEvent& ev) {
  if (!ev.valid) return false;
  cursor_ = ev.world.head<2>();
  if (state_ == State::Placing) {
    emit previewChanged();
    return false;  // hovering while drawing: the rubber band follows, the camera still gets the event
  }
  if (drag_ != Drag::Vertex && drag_ != Drag::Whole) return drag_ != Drag::None;
  if (!moved_ && (ev.pixel - pressPixel_).manhattanLength() < 4) return true;
  moved_ = true;
  Annotation a = model_->project().annotations.at(static_cast<size_t>(dragIndex_));
  const Eigen::Vector2d delta = cursor_ - pressLocal_;
  a.vertices = startVertices_;
  if (drag_ == Drag::Vertex) a.vertices[static_cast<size_t>(dragVertex_)] += delta;
  else
    for (auto& v : a.vertices) v += delta;
  model_->undoStack()->push(new EditAnnotationCommand(
      model_, dragIndex_, a, drag_ == Drag::Vertex ? tr("Move vertex") : tr("Move annotation"), dragId_));
  return true;
}

bool AnnotateTool::release(const ViewEvent& ev) {
  if (swallowRelease_) {
    swallowRelease_ = false;
    return true;
  }
  const Eigen::Vector2d p = ev.valid ? ev.world.head<2>() : cursor_;
  if (state_ == State::Placing) {
    // The press that started the polygon already holds its first vertex.
    if (drawing_.size() > 1 || (p - drawing_.front()).norm() > 4 * ev.worldPerPixel) drawing_.push_back(p);
    emit previewChanged();
    return true;
  }
  if (drag_ == Drag::Marker) {
    Annotation a;
    a.kind = "marker";
    a.label = label_.toStdString();
    a.vertices = {p + model_->map()->offset.head<2>()};
    model_->undoStack()->push(new AddAnnotationCommand(model_, a));
  } else if (drag_ != Drag::None && moved_) {
    move(ev);
  }
  drag_ = Drag::None;
  state_ = State::Idle;
  emit previewChanged();
  return true;
}

bool AnnotateTool::doubleClick(const ViewEvent& ev) {
  if (state_ != State::Placing) return press(ev);
  swallowRelease_ = true;
  finishPolygon();
  return true;
}

bool AnnotateTool::finishPolygon() {
  if (state_ != State::Placing) return false;
  // A double click lands twice on the same spot: drop repeated vertices before counting.
  std::vector<Eigen::Vector2d> v;
  for (const auto& p : drawing_)
    if (v.empty() || (p - v.back()).norm() > 1e-3) v.push_back(p);
  if (v.size() > 2 && (v.front() - v.back()).norm() <= 1e-3) v.pop_back();
  if (v.size() < 3 || std::abs(ringArea(v)) <= 1e-6) {
    emit message(tr("A polygon needs at least three vertices around an area."));
    return false;
  }
  Annotation a;
  a.kind = "polygon";
  a.label = label_.toStdString();
  for (const auto& p : v) a.vertices.push_back(p + model_->map()->offset.head<2>());
  drawing_.clear();
  state_ = State::Idle;
  model_->undoStack()->push(new AddAnnotationCommand(model_, a));
  emit previewChanged();
  return true;
}

bool AnnotateTool::key(int k) {
  if (state_ == State::Placing) {
    if (k == Qt::Key_Return || k == Qt::Key_Enter) return finishPolygon(), true;
    if (k == Qt::Key_Escape) {
      drawing_.clear();
      state_ = State::Idle;
      emit previewChanged();
      return true;
    }
    if (k == Qt::Key_Backspace && !drawing_.empty()) {
      drawing_.pop_back();
      if (drawing_.empty()) state_ = State::Idle;
      emit previewChanged();
      return true;
    }
    return false;
  }
  const int sel = model_->selectedAnnotation();
  if (k == Qt::Key_Escape && sel >= 0) {
    model_->selectAnnotation(-1);  // so the label box sets the next annotation's label again
    return true;
  }
  if ((k == Qt::Key_Delete || k == Qt::Key_Backspace) && sel >= 0) {
    model_->undoStack()->push(new RemoveAnnotationCommand(model_, sel));
    return true;
  }
  return false;
}

void AnnotateTool::drawPreview(Overlay& o, double z) const {
  if (state_ != State::Placing || drawing_.empty()) return;
  auto at = [z](const Eigen::Vector2d& l) { return Eigen::Vector3d(l.x(), l.y(), z); };
  std::vector<Eigen::Vector3d> ring;
  for (const auto& p : drawing_) ring.push_back(at(p)), o.marker(at(p), colours::yellow);
  o.polyline(ring, false, colours::yellow);
  o.dashed(at(drawing_.back()), at(cursor_), 0.3, 0.2, colours::yellow);
  if (drawing_.size() > 1) o.dashed(at(cursor_), at(drawing_.front()), 0.3, 0.2, Rgb{200, 200, 120});
}

}  // namespace cc::ui

// AnnotateTool (issue 5 tool 5): in the top view, place markers (a click) or polygons (click the vertices;
// double-click or Enter closes, Backspace drops the last vertex, Escape cancels) with the label chosen in the
// Annotations panel. Clicking an annotation selects it; dragging it moves it, dragging a vertex of the selected
// polygon moves that vertex (one undo step per drag); Delete removes the selected annotation.
#pragma once
#include <Eigen/Core>
#include <QString>
#include <vector>

#include "tools/Tool.h"

namespace cc::ui {
class ProjectModel;

class AnnotateTool : public Tool {
  Q_OBJECT
 public:
  enum class Shape { Marker, Polygon };
  explicit AnnotateTool(ProjectModel* model, QObject* parent = nullptr);
  QString name() const override { return tr("Annotate"); }
  bool wantsTopView() const override { return true; }
  void deactivate() override;
  bool press(const ViewEvent& ev) override;
  bool move(const ViewEvent& ev) override;
  bool release(const ViewEvent& ev) override;
  bool doubleClick(const ViewEvent& ev) override;
  bool key(int qtKey) override;
  void drawPreview(Overlay& overlay, double z) const override;

  void setShape(Shape s);
  Shape shape() const { return shape_; }
  void setLabel(const QString& label) { label_ = label; }  // for the annotations placed next
  const QString& label() const { return label_; }
  // Closes the polygon being drawn (at least 3 vertices); false when there is none to close.
  bool finishPolygon();
  size_t pendingVertices() const { return drawing_.size(); }

 private:
  enum class Drag { None, Marker, Vertex, Whole };
  // Index of the annotation under local (selected one first), and which vertex when near one, else -1.
  int annotationAt(const Eigen::Vector2d& local, double grabM, int* vertex) const;
  Eigen::Vector2d toLocal(const Eigen::Vector2d& original) const;
  ProjectModel* model_;
  Shape shape_ = Shape::Marker;
  QString label_ = "lodging";
  Drag drag_ = Drag::None;
  int dragIndex_ = -1, dragVertex_ = -1, dragId_ = 0;
  Eigen::Vector2d pressLocal_{0, 0}, cursor_{0, 0};
  QPoint pressPixel_;
  bool moved_ = false, swallowRelease_ = false;
  std::vector<Eigen::Vector2d> drawing_;  // local frame: the polygon being drawn
  std::vector<Eigen::Vector2d> startVertices_;  // original frame: the dragged annotation before the drag
};

}  // namespace cc::ui

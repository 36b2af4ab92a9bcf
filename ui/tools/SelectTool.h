// SelectTool (issue 5, tool 4): in the top view, drag a rectangle for a box selection, or click the vertices of a
// polygon (lasso) and close it with a double click or Enter; Esc cancels, Backspace drops the last vertex. Each
// closed shape becomes a named SelectionShape through one undo step; Delete removes the current selection.
// Clicking inside an existing selection (without dragging) makes it the current one.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "tools/Tool.h"

namespace cc::ui {
class ProjectModel;

class SelectTool : public Tool {
  Q_OBJECT
 public:
  explicit SelectTool(ProjectModel* model, QObject* parent = nullptr);
  QString name() const override { return tr("Select"); }
  bool wantsTopView() const override { return true; }
  void deactivate() override;
  bool press(const ViewEvent& ev) override;
  bool move(const ViewEvent& ev) override;
  bool release(const ViewEvent& ev) override;
  bool doubleClick(const ViewEvent& ev) override;
  bool key(int qtKey) override;
  void drawPreview(Overlay& overlay, double z) const override;
  // Closes the lasso being drawn (Enter); false when it has fewer than 3 vertices.
  bool closeLasso();

 private:
  enum class Mode { None, Box, Lasso };
  void add(std::vector<Eigen::Vector2d> localPolygon);
  int selectionAt(const Eigen::Vector2d& local) const;
  ProjectModel* model_;
  Mode mode_ = Mode::None;
  QPoint pressPixel_;
  Eigen::Vector2d anchor_{0, 0}, cursor_{0, 0};  // local frame
  std::vector<Eigen::Vector2d> lasso_;           // local frame
  bool pressed_ = false;
};

}  // namespace cc::ui

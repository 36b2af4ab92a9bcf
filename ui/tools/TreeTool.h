// TreeTool (seed 002): in the top view, press on a tree centre (red x), drag out the canopy radius (red circle),
// release to create the tree in the active furrow; Space starts a new furrow. Pressing on an existing tree
// selects it; dragging its centre moves it, dragging its rim resizes it; Delete removes it. A click without a
// drag reuses the last radius.
#pragma once
#include <Eigen/Core>

#include "tools/Tool.h"

namespace cc::ui {
class ProjectModel;

class TreeTool : public Tool {
  Q_OBJECT
 public:
  explicit TreeTool(ProjectModel* model, QObject* parent = nullptr);
  QString name() const override { return tr("Trees"); }
  bool wantsTopView() const override { return true; }
  void deactivate() override;
  bool press(const ViewEvent& ev) override;
  bool move(const ViewEvent& ev) override;
  bool release(const ViewEvent& ev) override;
  bool key(int qtKey) override;
  void drawPreview(Overlay& overlay, double z) const override;
  // Starts the next furrow (Space); false when the active furrow has no tree yet.
  bool newFurrow();

 private:
  enum class Drag { None, Move, Resize };
  int treeAt(const Eigen::Vector2d& local) const;
  Eigen::Vector2d local(const Eigen::Vector2d& original) const;
  ProjectModel* model_;
  Drag drag_ = Drag::None;
  int dragIndex_ = -1, dragId_ = 0;
  Eigen::Vector2d centre_{0, 0}, grabOffset_{0, 0};  // local frame
  double radius_ = 0, lastRadiusM_ = 1.5;
};

}  // namespace cc::ui

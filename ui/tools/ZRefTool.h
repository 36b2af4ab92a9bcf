// ZRefTool (seed 002): each click on the ground adds a picked point to the z-ref (least-squares plane through
// 3+, horizontal through 1-2). In the top view the ground layer near the click is taken (median of the points
// within 0.25 m of the lowest), so a click between the
// trees lands on the ground even when canopy is drawn over it.
#pragma once
#include "tools/Tool.h"

namespace cc::ui {
class ProjectModel;

class ZRefTool : public Tool {
  Q_OBJECT
 public:
  explicit ZRefTool(ProjectModel* model, QObject* parent = nullptr);
  QString name() const override { return tr("Z-ref"); }
  bool press(const ViewEvent& ev) override;
  bool release(const ViewEvent& ev) override;

 private:
  ProjectModel* model_;
};

}  // namespace cc::ui

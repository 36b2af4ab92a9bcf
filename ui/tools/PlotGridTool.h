// PlotGridTool (issue 5 tool 3, seed 000's hand-laid grid made editable): in the top view, drag inside the grid to
// move it, drag the round handle beyond its far edge to rotate it about its centre, click a plot to select it (its
// table row follows), Ctrl+click a plot to disable or re-enable it, Shift+drag a plot (or the arrow keys on the
// selected plot) to nudge it alone, Delete disables the selected plot. The grid follows the mouse live; on release the
// edit goes out as gridEdited, which the Plots panel measures and stores as one undo step.
#pragma once
#include <Eigen/Core>
#include <QTimer>
#include <optional>

#include "cropcloud/plot_grid.h"
#include "tools/Tool.h"

namespace cc::ui {
class ProjectModel;

class PlotGridTool : public Tool {
  Q_OBJECT
 public:
  explicit PlotGridTool(ProjectModel* model, QObject* parent = nullptr);
  QString name() const override { return tr("Plot grid"); }
  bool wantsTopView() const override { return true; }
  void deactivate() override;
  bool press(const ViewEvent& ev) override;
  bool move(const ViewEvent& ev) override;
  bool release(const ViewEvent& ev) override;
  bool key(int qtKey) override;
  void drawPreview(Overlay& overlay, double z) const override;
  // Local frame: the grid's centre (the rotation pivot) and the rotation handle; nullopt without a grid.
  std::optional<Eigen::Vector2d> centre() const;
  std::optional<Eigen::Vector2d> rotationHandle() const;
  // Step of one arrow-key nudge, metres.
  static constexpr double kNudgeStepM = 0.05;
  // Forgets an edit that was sent but has not landed (its job ended): the view shows the model's grid again.
  void clearPending();

 signals:
  void gridEdited(const PlotGrid& grid, const QString& text);

 private:
  enum class Drag { None, Pending, Move, Rotate, Nudge };
  const PlotGrid* base() const;  // the grid edits start from: the last one sent, else the model's
  int cellAt(const PlotGrid& g, const Eigen::Vector2d& local) const;  // r*cols+c of the box holding local, or -1
  bool insideExtent(const PlotGrid& g, const Eigen::Vector2d& local) const;
  Eigen::Vector2d toLocal(const Eigen::Vector2d& original) const;
  void send(PlotGrid g, const QString& text);
  void click();
  PlotGrid dragged(const Eigen::Vector2d& local) const;
  void flushNudge();
  int selectedCell() const;
  void selectCell(int cell);  // selects the table row of the cell r*cols+c (nothing for a disabled cell)  // r*cols+c of the selected plot, or -1
  ProjectModel* model_;
  Drag drag_ = Drag::None;
  Eigen::Vector2d pressLocal_{0, 0};
  QPoint pressPixel_;
  Qt::KeyboardModifiers pressModifiers_;
  int cell_ = -1;
  double handleGrabM_ = 0;
  PlotGrid start_;                   // the grid when the drag began
  std::optional<PlotGrid> preview_;  // drawn during a drag and until the edit lands
  QTimer nudgeTimer_;                // arrow-key bursts become one edit
  Eigen::Vector2d pendingNudge_{0, 0};
  int nudgeCell_ = -1;
};

}  // namespace cc::ui

#include "test_plot_edit.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QTableView>
#include <QTest>
#include <cmath>

#include "ProjectModel.h"
#include "actions/ToolActions.h"
#include "edit_fixture.h"
#include "panels/PlotsPanel.h"
#include "panels/ResultTableModel.h"
#include "tools/PlotGridTool.h"
#include "view/CloudView.h"

namespace cc::test {
namespace {
int columnOf(const ui::ResultTableModel* t, const QString& csvName) {
  for (int c = 0; c < t->columnCount(); ++c)
    if (t->headerData(c, Qt::Horizontal, Qt::UserRole).toString() == csvName) return c;
  return -1;
}
int rowOf(const ui::ResultTableModel* t, const QString& id) {
  const int c = columnOf(t, "plot_id");
  for (int r = 0; r < t->rowCount(); ++r)
    if (t->text(r, c) == id) return r;
  return -1;
}
Eigen::Vector3d lift(const ui::MainWindow& w, const Eigen::Vector2d& local) {
  return {local.x(), local.y(), localBounds(*w.model()->map()).max.z()};
}
}  // namespace

void PlotEditTest::moveRotateToggleNudge() {
  auto w = makeWindow();
  QVERIFY(w);
  QVERIFY2(openWithGrid(*w), qPrintable(w->errors.join("\n")));
  ui::MainWindow& mw = *w->window;
  ui::ProjectModel* model = mw.model();
  QUndoStack* undo = model->undoStack();
  ui::ResultTableModel* table = mw.plotsPanel()->table();
  mw.tools()->plotGrid()->trigger();
  QVERIFY(mw.view()->topView());
  renderNow(mw);
  ui::PlotGridTool* tool = mw.tools()->plotGridTool();

  // The table has the text plot id column, one row per enabled plot.
  const int idCol = columnOf(table, "plot_id");
  QVERIFY(idCol >= 0);
  QCOMPARE(table->rowCount(), 20);
  QVERIFY(rowOf(table, "R03C04") >= 0);

  const double wpp = mw.view()->pickAt(mw.view()->worldToWidget(lift(mw, *tool->centre()))).worldPerPixel;
  QVERIFY(wpp > 0 && wpp < 0.2);
  const double tol = 1.5 * wpp;  // a drag is as exact as the pixels it starts and ends on

  // Drag inside the grid by (1.0, 0.5) m: the origin moves by that, the angle and size stay, the table follows.
  const PlotGrid g0 = *model->plotGrid();
  const Eigen::Vector2d c0 = plotCentre(mw, "R02C03") - model->map()->offset.head<2>();
  const Eigen::Vector2d tableX0(model->plotTable().plots[0].cell.centre);
  int steps = undo->index();
  dragFromTo(mw, lift(mw, c0), lift(mw, c0 + Eigen::Vector2d(1.0, 0.5)));
  QVERIFY(waitForJobs(*w));
  QCOMPARE(undo->index(), steps + 1);
  PlotGrid g = *model->plotGrid();
  QVERIFY2((g.origin - g0.origin - Eigen::Vector2d(1.0, 0.5)).norm() <= tol,
           qPrintable(QString("moved by %1, %2").arg(g.origin.x() - g0.origin.x()).arg(g.origin.y() - g0.origin.y())));
  QCOMPARE(g.angleRad, g0.angleRad);
  QCOMPARE(g.plotLengthM, g0.plotLengthM);
  QVERIFY((model->plotTable().plots[0].cell.centre - tableX0 - Eigen::Vector2d(1.0, 0.5)).norm() <= tol);
  undo->undo();
  QCOMPARE(model->plotGrid()->origin, g0.origin);
  undo->redo();
  QCOMPARE(model->plotGrid()->origin, g.origin);
  undo->undo();
  renderNow(mw);

  // Rotate by +10 degrees: drag the handle along its circle about the grid centre.
  const Eigen::Vector2d pivot = *tool->centre(), handle = *tool->rotationHandle();
  const double turn = 10 * M_PI / 180;
  const Eigen::Vector2d r = handle - pivot;
  const Eigen::Vector2d target = pivot + Eigen::Vector2d(std::cos(turn) * r.x() - std::sin(turn) * r.y(),
                                                         std::sin(turn) * r.x() + std::cos(turn) * r.y());
  steps = undo->index();
  dragFromTo(mw, lift(mw, handle), lift(mw, target));
  QVERIFY(waitForJobs(*w));
  QCOMPARE(undo->index(), steps + 1);
  g = *model->plotGrid();
  const double angleTol = 2 * std::atan(tol / r.norm());
  QVERIFY2(std::abs(g.angleRad - g0.angleRad - turn) <= angleTol,
           qPrintable(QString("turned by %1 deg").arg((g.angleRad - g0.angleRad) * 180 / M_PI)));
  QVERIFY2((*tool->centre() - pivot).norm() <= 1e-6, "the grid turns about its centre");
  QVERIFY(std::abs(mw.plotsPanel()->angleEdit()->value() - g.angleRad * 180 / M_PI) < 1e-3);  // the spin box follows
  undo->undo();
  QCOMPARE(model->plotGrid()->angleRad, g0.angleRad);
  renderNow(mw);

  // A click selects a plot and its row; Ctrl+click disables it (drawn dashed, gone from the table) and enables it.
  const Eigen::Vector2d c24 = plotCentre(mw, "R02C04") - model->map()->offset.head<2>();
  clickAt(mw, lift(mw, c24));
  QVERIFY(model->selectedPlot() >= 0);
  QCOMPARE(model->plotTable().plots[model->selectedPlot()].cell.id, std::string("R02C04"));
  const QModelIndex current = mw.plotsPanel()->tableView()->currentIndex();
  QCOMPARE(current.sibling(current.row(), idCol).data().toString(), QString("R02C04"));
  QAbstractItemModel* shown = mw.plotsPanel()->tableView()->model();  // sorted: rows differ from the table's
  for (int r = 0; r < shown->rowCount(); ++r)
    if (shown->index(r, idCol).data().toString() == "R03C01") mw.plotsPanel()->tableView()->selectRow(r);
  QCOMPARE(model->plotTable().plots[model->selectedPlot()].cell.id, std::string("R03C01"));

  const Eigen::Vector2d c12 = plotCentre(mw, "R01C02") - model->map()->offset.head<2>();
  steps = undo->index();
  clickAt(mw, lift(mw, c12), Qt::ControlModifier);
  QVERIFY(waitForJobs(*w));
  QCOMPARE(undo->index(), steps + 1);
  QVERIFY(!model->plotGrid()->isEnabled(0, 1));
  QCOMPARE(table->rowCount(), 19);
  QCOMPARE(rowOf(table, "R01C02"), -1);
  renderNow(mw);
  QVERIFY(mw.view()->saveScreenshot(scratchPath("plot_edit_disabled.png")));
  clickAt(mw, lift(mw, c12), Qt::ControlModifier);
  QVERIFY(waitForJobs(*w));
  QVERIFY(model->plotGrid()->isEnabled(0, 1));
  QCOMPARE(table->rowCount(), 20);

  // Shift+drag nudges one plot only; the arrow keys nudge the selected plot, a burst of them is one step.
  steps = undo->index();
  dragFromTo(mw, lift(mw, c24), lift(mw, c24 + Eigen::Vector2d(0.3, 0)), Qt::ShiftModifier);
  QVERIFY(waitForJobs(*w));
  QCOMPARE(undo->index(), steps + 1);
  g = *model->plotGrid();
  QCOMPARE(g.origin, g0.origin);
  QVERIFY2((g.nudge(1, 3) - Eigen::Vector2d(0.3, 0)).norm() <= tol,
           qPrintable(QString("nudged %1, %2").arg(g.nudge(1, 3).x()).arg(g.nudge(1, 3).y())));
  for (int rr = 0; rr < g.rows; ++rr)
    for (int cc = 0; cc < g.cols; ++cc)
      if (rr != 1 || cc != 3) QCOMPARE(g.nudge(rr, cc), Eigen::Vector2d(0, 0));
  QCOMPARE(model->plotTable().plots[model->selectedPlot()].cell.id, std::string("R02C04"));
  const Eigen::Vector2d before = g.nudge(1, 3);
  steps = undo->index();
  mw.view()->setFocus();
  QTest::keyClick(mw.view(), Qt::Key_Up);
  QTest::keyClick(mw.view(), Qt::Key_Up);
  QTest::keyClick(mw.view(), Qt::Key_Left);
  QTest::qWait(600);
  QVERIFY(waitForJobs(*w));
  QCOMPARE(undo->index(), steps + 1);
  const Eigen::Vector2d step = model->plotGrid()->nudge(1, 3) - before;
  QVERIFY(std::abs(step.x() + ui::PlotGridTool::kNudgeStepM) < 1e-9);
  QVERIFY(std::abs(step.y() - 2 * ui::PlotGridTool::kNudgeStepM) < 1e-9);
  renderNow(mw);
  QVERIFY(mw.view()->saveScreenshot(scratchPath("plot_edit_nudged.png")));
  undo->undo();
  QCOMPARE(model->plotGrid()->nudge(1, 3), before);
}

}  // namespace cc::test

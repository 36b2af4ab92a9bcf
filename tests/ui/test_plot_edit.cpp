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
  // While dragging, the turned grid is drawn live; Escape drops the drag and leaves the grid as it was.
  pressAt(mw, lift(mw, handle));
  moveTo(mw, lift(mw, 0.5 * (handle + target)));
  moveTo(mw, lift(mw, target));
  renderNow(mw);
  QVERIFY(mw.view()->saveScreenshot(scratchPath("plot_edit_rotating.png")));
  QTest::keyClick(mw.view(), Qt::Key_Escape);
  releaseAt(mw, lift(mw, target));
  QVERIFY(waitForJobs(*w));
  QCOMPARE(model->plotGrid()->angleRad, g0.angleRad);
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

void PlotEditTest::nudgeBeyondAPitchColoursTheMovedBox() {
  auto w = makeWindow();
  QVERIFY(w);
  QVERIFY2(openWithGrid(*w), qPrintable(w->errors.join("\n")));
  ui::MainWindow& mw = *w->window;
  ui::ProjectModel* model = mw.model();
  QVERIFY(waitForJobs(*w));
  QVERIFY(model->plotLabelsCurrent());
  QCOMPARE(model->plotLabels().size(), model->map()->size());
  mw.tools()->plotGrid()->trigger();
  renderNow(mw);
  const PlotGrid g0 = *model->plotGrid();
  const Eigen::Vector2d offset = model->map()->offset.head<2>();
  const Eigen::Vector2d c23 = plotCentre(mw, "R02C03") - offset;
  const double wpp = mw.view()->pickAt(mw.view()->worldToWidget(lift(mw, c23))).worldPerPixel;
  QVERIFY(wpp > 0 && wpp < 0.2);
  // Shift+drag R02C03 by 1.5 column pitches along its row: it lands over R02C04 and the alley beyond, where a
  // look at the 3 x 3 cells around a point's own cell never reaches back to column 3.
  const Eigen::Vector2d shift = 1.5 * g0.colPitchM * gridAxisU(g0);
  dragFromTo(mw, lift(mw, c23), lift(mw, c23 + shift), Qt::ShiftModifier);
  QVERIFY(waitForJobs(*w));
  const PlotGrid g = *model->plotGrid();
  QVERIFY2((g.nudge(1, 2) - shift).norm() <= 1.5 * wpp,
           qPrintable(QString("nudged %1, %2").arg(g.nudge(1, 2).x()).arg(g.nudge(1, 2).y())));
  QVERIFY(model->plotLabelsCurrent());
  const std::vector<int>& labels = model->plotLabels();
  const Map& map = *model->map();
  QCOMPARE(labels.size(), map.size());
  const auto& plots = model->plotTable().plots;
  int k = -1;
  for (size_t i = 0; i < plots.size(); ++i)
    if (plots[i].cell.id == "R02C03") k = int(i);
  QVERIFY(k >= 0);
  QCOMPARE(plots[size_t(k)].cell.plotNumber, k + 1);
  // Every point of the moved box, tested here in its own frame; R02C03 (plot 8, row-major) is numbered before
  // R02C04 (9), so it keeps the points they share.
  const Eigen::Vector2d corner = plotCells(g)[size_t(1 * g.cols + 2)].corners[0];
  const Eigen::Vector2d u = gridAxisU(g), v = gridAxisV(g);
  size_t labelled = 0, inBox = 0, farPart = 0, wrong = 0;
  for (size_t i = 0; i < map.size(); ++i) {
    labelled += labels[i] == k;
    const Eigen::Vector2d p(double(map.points[i].x()) + offset.x(), double(map.points[i].y()) + offset.y());
    const double a = (p - corner).dot(u), b = (p - corner).dot(v);
    if (a < 0 || a > g.plotLengthM || b < 0 || b > g.plotWidthM) continue;
    ++inBox;
    wrong += labels[i] != k;
    farPart += labels[i] == k && gridCoordinates(g, p).x() >= 4 * g.colPitchM;  // past columns 2..4's pitches
  }
  QCOMPARE(labelled, plots[size_t(k)].nPoints);  // the colouring and the table count the same points
  QVERIFY2(wrong <= inBox / 1000, qPrintable(QString("%1 of the box's %2 points not labelled").arg(wrong).arg(inBox)));
  QVERIFY2(farPart > 100, qPrintable(QString("%1 points past a 3 x 3 look").arg(farPart)));
  // Undo: the labels follow the grid back; none of the plot's points is left where the box was moved to.
  model->undoStack()->undo();
  QVERIFY(waitForJobs(*w));
  QVERIFY(model->plotLabelsCurrent());
  QCOMPARE(model->plotLabels().size(), map.size());
  size_t after = 0, farAfter = 0;
  for (size_t i = 0; i < map.size(); ++i) {
    if (model->plotLabels()[i] != k) continue;
    ++after;
    const Eigen::Vector2d p(double(map.points[i].x()) + offset.x(), double(map.points[i].y()) + offset.y());
    farAfter += gridCoordinates(*model->plotGrid(), p).x() >= 4 * g.colPitchM;
  }
  QCOMPARE(after, model->plotTable().plots[size_t(k)].nPoints);
  QCOMPARE(farAfter, size_t(0));
}

}  // namespace cc::test

#include "test_plots.h"

#include <QElapsedTimer>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "cropcloud/geo.h"
#include "cropcloud/io.h"
#include "cropcloud/plot_grid.h"
#include "cropcloud/synth.h"
#include "jobs/JobRunner.h"
#include "panels/PlotsPanel.h"
#include "panels/ResultTableModel.h"
#include "ui_fixture.h"

namespace cc::test {
namespace {
struct WheatFile {
  WheatPlotsScene scene;
  QString lasPath;
};
const WheatFile& wheatFile() {
  static const WheatFile f = [] {
    WheatFile w;
    WheatPlotsParams p;
    p.rows = 4;
    p.cols = 5;
    p.common.seed = 11;
    p.common.points = 60000;
    w.scene = makeWheatPlots(p);
    w.lasPath = scratchPath("wheat_4x5.las");
    writeMap(w.scene.map, w.lasPath.toStdString());
    return w;
  }();
  return f;
}
// Column of the panel's table holding h_p99 (found by its CSV name, not by position).
int columnOf(const ui::ResultTableModel* t, const QString& title) {
  for (int c = 0; c < t->columnCount(); ++c)
    if (t->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString() == title) return c;
  return -1;
}
}  // namespace

void PlotsTest::detectFillsTableWithTrueHeights() {
  const WheatFile& f = wheatFile();
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, f.lasPath));
  ui::PlotsPanel* panel = w->window->plotsPanel();
  QVERIFY(panel);
  panel->expectedCount()->setValue(20);
  QTest::mouseClick(panel->detectButton(), Qt::LeftButton);
  QElapsedTimer t;
  t.start();
  while ((w->window->jobs()->busy() || !w->window->model()->plotGrid()) && t.elapsed() < 120000 && w->errors.isEmpty())
    QTest::qWait(50);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QVERIFY(w->window->model()->plotGrid().has_value());

  ui::ResultTableModel* table = panel->table();
  QCOMPARE(table->rowCount(), 20);
  const int p99Col = columnOf(table, "h p99 (m)");
  const int rowCol = columnOf(table, "Row"), colCol = columnOf(table, "Col");
  QVERIFY(p99Col >= 0 && rowCol >= 0 && colCol >= 0);
  // Each table row is matched to the true plot whose centre is nearest the measured plot's centre (the grid may
  // number rows from another corner than the generator does).
  const PlotTable& measured = w->window->model()->plotTable();
  QCOMPARE(int(measured.plots.size()), 20);
  std::vector<int> used(f.scene.plots.size(), 0);
  double worst = 0;
  for (int r = 0; r < table->rowCount(); ++r) {
    const PlotMeasurement* m = nullptr;
    for (const PlotMeasurement& pm : measured.plots)
      if (pm.cell.row == int(table->value(r, rowCol)) && pm.cell.col == int(table->value(r, colCol))) m = &pm;
    QVERIFY(m);
    size_t best = 0;
    double bestD = 1e9;
    for (size_t k = 0; k < f.scene.plots.size(); ++k) {
      const double d = (f.scene.plots[k].centre - m->cell.centre).norm();
      if (d < bestD) bestD = d, best = k;
    }
    QVERIFY2(bestD < 0.5, qPrintable(QString("plot %1 is %2 m from any true plot").arg(r).arg(bestD)));
    ++used[best];
    const double truth = f.scene.plots[best].p99PointsHeightM;
    const double got = table->value(r, p99Col);
    worst = std::max(worst, std::abs(got - truth) / truth);
    QVERIFY2(std::abs(got - truth) <= 0.05 * truth,
             qPrintable(QString("%1: p99 %2 m, truth %3 m").arg(QString::fromStdString(m->cell.id)).arg(got).arg(truth)));
  }
  for (int u : used) QCOMPARE(u, 1);
  qInfo("worst p99 error %.2f %% of the true height over 20 plots", 100 * worst);

  QUndoStack* undo = w->window->model()->undoStack();
  undo->undo();
  QVERIFY(!w->window->model()->plotGrid().has_value());
  QVERIFY(w->window->model()->project().plotGridJson.empty());
  QCOMPARE(table->rowCount(), 0);
  undo->redo();
  QVERIFY(w->window->model()->plotGrid().has_value());
  QCOMPARE(table->rowCount(), 20);

  // An edit of the grid is one undo step and re-measures the table.
  const double angleBefore = w->window->model()->plotGrid()->angleRad;
  const int steps = undo->count();
  const int rows0 = w->window->model()->plotGrid()->rows, cols0 = w->window->model()->plotGrid()->cols;
  QCOMPARE(rows0 * cols0, 20);
  panel->colsEdit()->setValue(cols0 - 1);
  t.restart();
  while ((w->window->jobs()->busy() || undo->count() == steps) && t.elapsed() < 60000 && w->errors.isEmpty())
    QTest::qWait(50);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QCOMPARE(undo->count(), steps + 1);
  QCOMPARE(w->window->model()->plotGrid()->cols, cols0 - 1);
  QCOMPARE(table->rowCount(), rows0 * (cols0 - 1));
  undo->undo();
  QCOMPARE(w->window->model()->plotGrid()->cols, cols0);
  QCOMPARE(w->window->model()->plotGrid()->angleRad, angleBefore);
  QCOMPARE(table->rowCount(), 20);
  QCOMPARE(panel->colsEdit()->value(), cols0);

  // Selecting a row highlights its plot (the model's selection the overlay draws).
  panel->tableView()->selectRow(3);
  QVERIFY(w->window->model()->selectedPlot() >= 0);
  renderNow(*w->window);

  // The grid is saved with the project; reopening it measures the table again (the table is derived).
  const QString project = scratchPath("wheat_4x5.cropcloud");
  QVERIFY(w->window->documents()->saveAs(project));
  auto w2 = makeWindow();
  QVERIFY(openMapAndWait(*w2, f.lasPath));
  QVERIFY(openProjectAndWait(*w2, project));
  t.restart();
  while (w2->window->plotsPanel()->table()->rowCount() == 0 && t.elapsed() < 60000 && w2->errors.isEmpty())
    QTest::qWait(50);
  QVERIFY2(w2->errors.isEmpty(), qPrintable(w2->errors.join("\n")));
  QCOMPARE(w2->window->plotsPanel()->table()->rowCount(), 20);
  // The project file re-indents the embedded JSON: compare the grids, not the text.
  QCOMPARE(plotGridToJson(*w2->window->model()->plotGrid()), plotGridToJson(*w->window->model()->plotGrid()));
}

// Lay grid: a grid from the spin boxes, centred on the map's bounds (hand computation from the generated map),
// one undo step, measured, and exported as one GeoJSON polygon per plot.
void PlotsTest::layGridByHandCentredAndExportGeoJson() {
  const WheatFile& f = wheatFile();
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, f.lasPath));
  ui::PlotsPanel* panel = w->window->plotsPanel();
  QVERIFY(panel->layButton()->isEnabled());
  panel->rowsEdit()->setValue(3);
  panel->colsEdit()->setValue(2);
  panel->angleEdit()->setValue(30);
  QUndoStack* undo = w->window->model()->undoStack();
  const int steps = undo->count();
  QTest::mouseClick(panel->layButton(), Qt::LeftButton);
  QElapsedTimer t;
  t.start();
  while ((w->window->jobs()->busy() || panel->table()->rowCount() == 0) && t.elapsed() < 60000 && w->errors.isEmpty())
    QTest::qWait(50);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QCOMPARE(undo->count(), steps + 1);
  const auto& g = w->window->model()->plotGrid();
  QVERIFY(g.has_value());
  QCOMPARE(g->rows, 3);
  QCOMPARE(g->cols, 2);
  QCOMPARE(panel->table()->rowCount(), 6);
  // The mean of the six cell centres is the centre of the map's bounding box (the generated points, which the LAS
  // file stores at 1 mm resolution).
  double lox = 1e300, loy = 1e300, hix = -1e300, hiy = -1e300;
  for (const auto& p : f.scene.map.points) {
    const double x = p.x() + f.scene.map.offset.x(), y = p.y() + f.scene.map.offset.y();
    lox = std::min(lox, x), hix = std::max(hix, x), loy = std::min(loy, y), hiy = std::max(hiy, y);
  }
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const PlotCell& c : plotCells(*g)) mean += c.centre / 6.0;
  QVERIFY2((mean - Eigen::Vector2d(0.5 * (lox + hix), 0.5 * (loy + hiy))).norm() < 1e-3,
           qPrintable(QString("grid centre is %1 m off the map's centre")
                          .arg((mean - Eigen::Vector2d(0.5 * (lox + hix), 0.5 * (loy + hiy))).norm())));
  QVERIFY(std::abs(g->angleRad - M_PI / 6) < 1e-12);
  const QString geo = scratchPath("laid_grid.geojson");
  panel->writeGeoJson(geo);
  QCOMPARE(readGeoJsonRegions(geo.toStdString()).size(), size_t(6));
  undo->undo();
  QVERIFY(!w->window->model()->plotGrid().has_value());
}

}  // namespace cc::test

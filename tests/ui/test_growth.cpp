#include "test_growth.h"

#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QListWidget>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <cmath>
#include <fstream>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"
#include "jobs/JobRunner.h"
#include "panels/DatedMapsPanel.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/plot_grid.h"
#include "panels/GrowthChartPanel.h"
#include "ui_fixture.h"

namespace cc::test {
namespace {
struct Weeks {
  std::vector<PastureScene> scenes;
  QStringList paths;
  QString region;
};
const Weeks& weeks() {
  static const Weeks w = [] {
    Weeks out;
    for (int k = 1; k <= 4; ++k) {
      PastureParams p;
      p.week = k;
      out.scenes.push_back(makePasture(p));
      out.paths << scratchPath(QString("pasture_week%1.las").arg(k));
      writeMap(out.scenes.back().map, out.paths.back().toStdString());
    }
    out.region = scratchPath("pasture_sward.geojson");
    std::ofstream g(out.region.toStdString());
    g.precision(12);
    g << R"({"type":"Polygon","coordinates":[[)";
    const auto& r = out.scenes.front().region;
    for (int k = 0; k < 5; ++k) g << (k ? "," : "") << "[" << r[k % 4].x() << "," << r[k % 4].y() << "]";
    g << "]]}";
    return out;
  }();
  return w;
}
const char* kDates[] = {"2024-05-15", "2024-05-22", "2024-05-29", "2024-06-05"};

QtCharts::QLineSeries* seriesNamed(QtCharts::QChart* chart, const QString& name) {
  for (QtCharts::QAbstractSeries* s : chart->series())
    if (s->name() == name) return qobject_cast<QtCharts::QLineSeries*>(s);
  return nullptr;
}
}  // namespace

void GrowthTest::weeklyPastureChartFollowsTruth() {
  const Weeks& wk = weeks();
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, wk.paths[0]));
  ui::DatedMapsPanel* maps = w->window->datedMapsPanel();
  ui::GrowthChartPanel* growth = w->window->growthPanel();
  QVERIFY(maps && growth);
  for (int k = 1; k < 4; ++k) QVERIFY(maps->addDatedMap(wk.paths[k], kDates[k]));
  QVERIFY(!maps->addDatedMap(wk.paths[1], "22/05/2024"));  // refused with a dialog
  QCOMPARE(w->errors.size(), 1);
  w->errors.clear();
  QCOMPARE(maps->table()->rowCount(), 4);
  QCOMPARE(growth->subjectBox()->count(), 0);  // the first map has no date yet

  // The shown map's date typed in its cell: one undo step.
  QUndoStack* undo = w->window->model()->undoStack();
  const int steps = undo->count();
  maps->table()->item(0, 1)->setText("2024-5-15");
  QCOMPARE(undo->count(), steps + 1);
  QCOMPARE(w->window->model()->project().mapDates.front(), std::string("2024-05-15"));
  undo->undo();
  QCOMPARE(w->window->model()->project().mapDates.front(), std::string());
  QCOMPARE(maps->table()->item(0, 1)->text(), QString());
  undo->redo();
  QCOMPARE(maps->table()->item(0, 1)->text(), QString("2024-05-15"));
  maps->table()->item(2, 1)->setText("not a date");
  QCOMPARE(w->errors.size(), 1);
  QCOMPARE(maps->table()->item(2, 1)->text(), QString(kDates[2]));
  w->errors.clear();

  QVERIFY(maps->setRegionFromGeoJson(wk.region));
  QCOMPARE(growth->subjectBox()->count(), 1);
  computeGrowthAndWait(*w, growth);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QVERIFY(growth->hasTable());

  // One line per percentile; the p99 line's weekly steps against the generator's p99 truth.
  QtCharts::QChart* chart = growth->chart();
  QCOMPARE(chart->series().size(), 7);
  QtCharts::QLineSeries* p99 = seriesNamed(chart, "p99");
  QVERIFY(p99);
  QCOMPARE(p99->count(), 4);
  for (int d = 0; d < 4; ++d)
    QCOMPARE(QDateTime::fromMSecsSinceEpoch(qint64(p99->at(d).x()), Qt::UTC).date().toString(Qt::ISODate),
             QString(kDates[d]));
  for (int d = 1; d < 4; ++d) {
    const double got = p99->at(d).y() - p99->at(d - 1).y();
    const double truth = wk.scenes[size_t(d)].p99HeightM - wk.scenes[size_t(d) - 1].p99HeightM;
    QVERIFY2(std::abs(got - truth) < 0.01, qPrintable(QString("weeks %1-%2: %3 m, truth %4 m").arg(d).arg(d + 1)
                                                          .arg(got).arg(truth)));
  }
  // Lower percentiles sit below higher ones on every date.
  QtCharts::QLineSeries* p50 = seriesNamed(chart, "p50");
  QVERIFY(p50);
  for (int d = 0; d < 4; ++d) QVERIFY(p50->at(d).y() < p99->at(d).y());

  const QString csv = scratchPath("pasture_growth.csv");
  QVERIFY(growth->exportCsv(csv));
  QFile f(csv);
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
  QCOMPARE(lines.size(), 1 + 4 * 9);
  QCOMPARE(lines.front(), QString("region_id,map,date,statistic,height,growth"));

  // Dates and region are saved; a fresh window reopening the project can compute the same chart.
  const QString project = scratchPath("pasture.cropcloud");
  QVERIFY(w->window->documents()->saveAs(project));
  auto w2 = makeWindow();
  QVERIFY(openProjectAndWait(*w2, project));
  QCOMPARE(w2->window->datedMapsPanel()->table()->rowCount(), 4);
  QCOMPARE(w2->window->model()->project().mapDates, w->window->model()->project().mapDates);
  QCOMPARE(w2->window->model()->project().growthRegion, w->window->model()->project().growthRegion);
  QCOMPARE(w2->window->model()->project().growthRegion.size(), size_t(4));  // the ring, closing vertex dropped
  QCOMPARE(w2->window->growthPanel()->subjectBox()->count(), 1);
  if (auto* dock = w->window->findChild<QDockWidget*>("datedMapsDock")) dock->raise();
  renderNow(*w->window);
  w->window->grab().save(scratchPath("growth_window.png"));
}

void GrowthTest::selectedPlotsGetOneLineEach() {
  // Two flights of one 4 x 5 trial: the same seed, so the same plots, a month's growth in between.
  WheatPlotsParams pa, pb;
  pa.rows = pb.rows = 4, pa.cols = pb.cols = 5;
  pa.common.points = pb.common.points = 60000;
  pb.minHeightM = pa.minHeightM + 0.2, pb.maxHeightM = pa.maxHeightM + 0.3;
  const WheatPlotsScene a = makeWheatPlots(pa), b = makeWheatPlots(pb);
  const QString pathA = scratchPath("wheat_may.las"), pathB = scratchPath("wheat_june.las");
  writeMap(a.map, pathA.toStdString());
  writeMap(b.map, pathB.toStdString());
  // The generator's layout as the grid (what Detect plots would fit, without its run time).
  PlotGrid grid;
  grid.origin = a.plots.front().corners[0];
  grid.angleRad = a.angleDeg * M_PI / 180;
  grid.plotLengthM = pa.plotLengthM, grid.plotWidthM = pa.plotWidthM;
  grid.colPitchM = a.colPitchM, grid.rowPitchM = a.rowPitchM;
  grid.rows = pa.rows, grid.cols = pa.cols;
  grid.numbering = PlotNumbering::RowMajor;

  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, pathA));
  ui::ProjectModel* model = w->window->model();
  model->undoStack()->push(new ui::SetPlotGridCommand(model, plotGridToJson(grid), {}, "grid"));
  ui::DatedMapsPanel* maps = w->window->datedMapsPanel();
  QVERIFY(maps->addDatedMap(pathB, "2024-06-12"));
  maps->table()->item(0, 1)->setText("2024-05-12");
  ui::GrowthChartPanel* growth = w->window->growthPanel();
  const int plots = growth->subjectBox()->findData(int(GrowthSubject::Plots));
  QVERIFY(plots >= 0);
  growth->subjectBox()->setCurrentIndex(plots);
  QElapsedTimer t;
  t.start();
  while (w->window->jobs()->busy() && t.elapsed() < 60000) QTest::qWait(50);  // the plots table's own job
  computeGrowthAndWait(*w, growth);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QVERIFY(growth->hasTable());
  QCOMPARE(growth->regionList()->count(), 20);
  QCOMPARE(growth->statisticBox()->currentText(), QString("p99"));
  QCOMPARE(growth->chart()->series().size(), 5);  // nothing selected: the first five plots
  growth->regionList()->item(0)->setSelected(true);
  growth->regionList()->item(13)->setSelected(true);
  QCOMPARE(growth->chart()->series().size(), 2);
  for (int k : {0, 13}) {
    const QString id = QString::fromStdString(a.plots[size_t(k)].id);
    QCOMPARE(growth->regionList()->item(k)->text(), id);
    QtCharts::QLineSeries* line = seriesNamed(growth->chart(), id);
    QVERIFY(line);
    QCOMPARE(line->count(), 2);
    const double got = line->at(1).y() - line->at(0).y();
    const double truth = b.plots[size_t(k)].p99PointsHeightM - a.plots[size_t(k)].p99PointsHeightM;
    QVERIFY2(std::abs(got - truth) < 0.03, qPrintable(QString("%1: %2 m, truth %3 m").arg(id).arg(got).arg(truth)));
  }
}

}  // namespace cc::test

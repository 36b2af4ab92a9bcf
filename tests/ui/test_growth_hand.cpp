#include "test_growth_hand.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <cmath>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "commands/GrowthCommands.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"
#include "jobs/JobRunner.h"
#include "panels/DatedMapsPanel.h"
#include "panels/GrowthChartPanel.h"
#include "panels/GrowthComparisonPanel.h"
#include "panels/SelectionTables.h"
#include "test_paths.h"
#include "ui_fixture.h"

namespace cc::test {
namespace {
const char* kDates[] = {"2024-05-15", "2024-05-22", "2024-05-29"};
// Seed 000's hand measurements of its first three flights (table 4.3), metres.
const double kHand[] = {0.4800, 0.6817, 0.7411};

// Double-clicks the cell, types text into its editor and presses Return, as a user does.
void typeIntoCell(QTableWidget* table, int row, int col, const QString& text) {
  QVERIFY(table->isVisible());
  const QRect r = table->visualItemRect(table->item(row, col));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, r.center());
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, r.center());
  QLineEdit* editor = nullptr;
  for (QLineEdit* e : table->viewport()->findChildren<QLineEdit*>())
    if (e->isVisible()) editor = e;
  QVERIFY2(editor, "no line editor opened on the cell");
  editor->selectAll();
  QTest::keyClick(editor, Qt::Key_Delete);
  QTest::keyClicks(editor, text);
  QTest::keyClick(editor, Qt::Key_Return);
  QTest::qWait(20);  // the delegate commits the editor's text from a queued call
}

QByteArray slurp(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Seed 000's percent difference, written out here rather than taken from the core.
double pd(double e, double h) { return 100.0 * std::abs(e - h) / ((e + h) / 2); }
}  // namespace

void GrowthHandTest::handComparisonMatchesRunAndTruth() {
  std::vector<PastureScene> scenes;
  QStringList paths;
  for (int k = 1; k <= 3; ++k) {
    PastureParams p;
    p.week = k;
    p.common.points = 120000;
    scenes.push_back(makePasture(p));
    paths << scratchPath(QString("hand_week%1.las").arg(k));
    writeMap(scenes.back().map, paths.back().toStdString());
  }
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, paths[0]));
  ui::ProjectModel* model = w->window->model();
  ui::DatedMapsPanel* maps = w->window->datedMapsPanel();
  ui::GrowthChartPanel* growth = w->window->growthPanel();
  ui::GrowthComparisonPanel* cmp = w->window->growthComparisonPanel();
  QVERIFY(maps && growth && cmp);
  if (auto* dock = w->window->findChild<QDockWidget*>("datedMapsDock")) dock->raise();
  QTest::qWait(50);
  for (int k = 1; k < 3; ++k) QVERIFY(maps->addDatedMap(paths[k], kDates[k]));
  maps->table()->item(0, ui::DatedMapsPanel::kDateColumn)->setText(kDates[0]);
  QTableWidget* table = maps->table();
  QCOMPARE(table->horizontalHeaderItem(ui::DatedMapsPanel::kHandColumn)->text(), QString("Hand (m)"));
  QVERIFY(model->project().mapHandHeightsM.empty());  // nothing typed: nothing new in the project

  // Typed in the cells: one undo step each; a comma is a decimal mark; text that is not a height is refused.
  QUndoStack* undo = model->undoStack();
  const int steps = undo->count();
  typeIntoCell(table, 0, ui::DatedMapsPanel::kHandColumn, "0.48");
  QCOMPARE(undo->count(), steps + 1);
  QCOMPARE(model->project().mapHandHeightsM.size(), size_t(3));
  QCOMPARE(model->project().mapHandHeightsM[0], 0.48);
  typeIntoCell(table, 1, ui::DatedMapsPanel::kHandColumn, "0,6817");
  QCOMPARE(model->project().mapHandHeightsM[1], 0.6817);
  QVERIFY(cmp->summary()->text().contains("2 of 3"));
  typeIntoCell(table, 2, ui::DatedMapsPanel::kHandColumn, "tall");
  QCOMPARE(w->errors.size(), 1);
  QVERIFY(std::isnan(model->project().mapHandHeightsM[2]));
  QCOMPARE(table->item(2, ui::DatedMapsPanel::kHandColumn)->text(), QString());
  typeIntoCell(table, 2, ui::DatedMapsPanel::kHandColumn, "-0.2");
  QCOMPARE(w->errors.size(), 2);
  w->errors.clear();
  typeIntoCell(table, 2, ui::DatedMapsPanel::kHandColumn, "0.7411");
  QCOMPARE(undo->count(), steps + 3);
  undo->undo();
  QVERIFY(std::isnan(model->project().mapHandHeightsM[2]));
  QCOMPARE(table->item(2, ui::DatedMapsPanel::kHandColumn)->text(), QString());
  undo->redo();
  QCOMPARE(table->item(2, ui::DatedMapsPanel::kHandColumn)->text(), QString("0.7411"));

  // The growth region, then the growth job; the comparison follows the table.
  std::vector<Eigen::Vector2d> ring(scenes[0].region.begin(), scenes[0].region.end());
  undo->push(new ui::SetGrowthRegionCommand(model, ring, "region"));
  QVERIFY(!cmp->hasComparison());
  QVERIFY(cmp->summary()->text().contains("Compute growth"));
  computeGrowthAndWait(*w, growth);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QVERIFY(growth->hasTable());
  QVERIFY(cmp->hasComparison());
  QCOMPARE(cmp->table()->rowCount(), 9 * 3);  // 9 statistics x (2 intervals + mean_abs)

  // The chart's hand line: one point per map at the typed heights, above the percentile lines (figure 4.7).
  QtCharts::QLineSeries* hand = nullptr;
  for (QtCharts::QAbstractSeries* s : growth->chart()->series())
    if (s->name() == "hand") hand = qobject_cast<QtCharts::QLineSeries*>(s);
  QVERIFY(hand);
  QCOMPARE(growth->chart()->series().size(), 8);
  QCOMPARE(hand->count(), 3);
  for (int d = 0; d < 3; ++d) QCOMPARE(hand->at(d).y(), kHand[d]);

  // The p99 rows of the table against the generator's truth and a hand computation of seed 000's formula.
  ui::LabelledTableModel* rows = cmp->table();
  const int colHand = rows->column("Hand growth (m)"), colGrowth = rows->column("LiDAR growth (m)"),
            colPd = rows->column("Difference (%)");
  int seen = 0;
  double sumAbs = 0;
  for (int r = 0; r < rows->rowCount(); ++r) {
    if (rows->row(r).text.at(1) != "p99") continue;
    if (rows->row(r).text.at(2) == "mean_abs") {
      QCOMPARE(rows->row(r).text.at(3), QString(kDates[0]));
      QCOMPARE(rows->row(r).text.at(4), QString(kDates[2]));
      QVERIFY(std::abs(rows->value(r, colPd) - sumAbs / 2) < 1e-9);
      continue;
    }
    const int d = seen++;
    QCOMPARE(rows->row(r).text.at(2), QString("interval"));
    QCOMPARE(rows->row(r).text.at(3), QString(kDates[d]));
    const double h = kHand[d + 1] - kHand[d];
    QVERIFY(std::abs(rows->value(r, colHand) - h) < 1e-12);
    const double truth = scenes[size_t(d) + 1].p99HeightM - scenes[size_t(d)].p99HeightM;
    const double e = rows->value(r, colGrowth);
    QVERIFY2(std::abs(e - truth) < 0.01, qPrintable(QString("weeks %1-%2: %3 m, truth %4 m").arg(d + 1).arg(d + 2)
                                                        .arg(e).arg(truth)));
    QVERIFY(std::abs(rows->value(r, colPd) - pd(e, h)) < 1e-9);
    const double lo = std::min(pd(truth - 0.01, h), pd(truth + 0.01, h)),
                 hi = std::max(pd(truth - 0.01, h), pd(truth + 0.01, h));
    QVERIFY(rows->value(r, colPd) >= lo && rows->value(r, colPd) <= hi);
    sumAbs += std::abs(rows->value(r, colPd));
  }
  QCOMPARE(seen, 2);

  // Export, save, and `cropcloud-cli run` on the saved project: the same bytes.
  const QString exported = scratchPath("hand_comparison.csv");
  QVERIFY(cmp->exportCsv(exported));
  const QString project = scratchPath("hand.cropcloud");
  QVERIFY(w->window->documents()->saveAs(project));
  const QString out = scratchPath("hand_run");
  QProcess cli;
  cli.start(QString(CC_BIN_DIR) + "/cropcloud-cli", {"run", project, "--out", out});
  QVERIFY(cli.waitForFinished(120000));
  QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
  const QByteArray gui = slurp(exported), run = slurp(out + "/growth_comparison.csv");
  QVERIFY(gui.startsWith("region_id,statistic,row,from_date,to_date,hand_growth,growth,percent_difference\n"));
  QCOMPARE(run, gui);

  // A fresh window reopens the hand heights.
  auto w2 = makeWindow();
  QVERIFY(openProjectAndWait(*w2, project));
  QCOMPARE(w2->window->model()->project().mapHandHeightsM, model->project().mapHandHeightsM);
  QCOMPARE(w2->window->datedMapsPanel()->table()->item(1, ui::DatedMapsPanel::kHandColumn)->text(),
           QString("0.6817"));
  w2.reset();

  if (auto* dock = w->window->findChild<QDockWidget*>("growthComparisonDock")) dock->raise();
  renderNow(*w->window);
  w->window->grab().save(scratchPath("growth_hand_window.png"));
  if (auto* dock = w->window->findChild<QDockWidget*>("growthDock")) dock->raise();
  renderNow(*w->window);
  w->window->grab().save(scratchPath("growth_hand_chart.png"));

  // Clearing one map's hand height removes the comparison at once; the growth table stays.
  typeIntoCell(table, 1, ui::DatedMapsPanel::kHandColumn, "");
  QVERIFY(std::isnan(model->project().mapHandHeightsM[1]));
  QVERIFY(growth->hasTable());
  QVERIFY(!cmp->hasComparison());
  QCOMPARE(cmp->table()->rowCount(), 0);
  QVERIFY(!cmp->exportCsv(scratchPath("hand_none.csv")));
  QCOMPARE(w->errors.size(), 1);
}

}  // namespace cc::test

#include "test_selection.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QListWidget>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>
#include <QtCharts/QChartView>
#include <algorithm>
#include <cmath>
#include <functional>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "actions/ToolActions.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/filters.h"
#include "cropcloud/io.h"
#include "cropcloud/plants.h"
#include "cropcloud/plots.h"
#include "cropcloud/synth.h"
#include "jobs/JobRunner.h"
#include "jobs/SelectionResults.h"
#include "panels/HistogramPanel.h"
#include "panels/SelectionDocks.h"
#include "panels/SelectionPanel.h"
#include "panels/SelectionTables.h"
#include "test_paths.h"
#include "tools/SelectTool.h"
#include "ui_fixture.h"
#include "view/CloudView.h"

namespace cc::test {
namespace {
struct PotsFile {
  LettucePotsParams params;
  LettucePotsScene scene;
  QString lasPath;
  // Axis-aligned box (original frame) around strip s (0-based), just under half a strip spacing either side.
  std::vector<Eigen::Vector2d> stripBox(int s) const {
    double x0 = 1e300, x1 = -1e300;
    const double y = scene.plants[size_t(s * params.potsPerStrip)].centre.y();
    for (int k = 0; k < params.potsPerStrip; ++k) {
      x0 = std::min(x0, scene.plants[size_t(s * params.potsPerStrip + k)].centre.x());
      x1 = std::max(x1, scene.plants[size_t(s * params.potsPerStrip + k)].centre.x());
    }
    const double m = 0.5 * params.potSpacingM, h = 0.45 * params.stripSpacingM;
    return {{x0 - m, y - h}, {x1 + m, y - h}, {x1 + m, y + h}, {x0 - m, y + h}};
  }
};
const PotsFile& potsFile() {
  static const PotsFile f = [] {
    PotsFile p;
    p.params.potSpacingM = 0.45;  // crowns (<= 0.34 m) never touch: one Euclidean cluster per pot
    p.params.common.points = 90000;
    p.params.common.seed = 5;
    p.scene = makeLettucePots(p.params);
    p.lasPath = scratchPath("pots.las");
    writeMap(p.scene.map, p.lasPath.toStdString());
    return p;
  }();
  return f;
}

bool waitUntil(Window& w, const std::function<bool()>& done, int ms = 60000) {
  QElapsedTimer t;
  t.start();
  while ((w.window->jobs()->busy() || !done()) && t.elapsed() < ms && w.errors.isEmpty()) QTest::qWait(30);
  return done();
}

void doubleClickAt(ui::MainWindow& w, const Eigen::Vector3d& local) {
  ui::CloudView* v = w.view();
  const QPoint p = v->worldToWidget(local);
  // What Qt delivers for a real double click: press, release, double-click, release.
  for (QEvent::Type t : {QEvent::MouseButtonPress, QEvent::MouseButtonRelease, QEvent::MouseButtonDblClick,
                         QEvent::MouseButtonRelease}) {
    const Qt::MouseButtons held = t == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent e(t, p, v->mapToGlobal(p), Qt::LeftButton, held, Qt::NoModifier);
    QApplication::sendEvent(v, &e);
  }
}

void clickAt(ui::MainWindow& w, const Eigen::Vector3d& l) {
  pressAt(w, l);
  releaseAt(w, l);
}

// Heights (z - floor - pot) of the map's points inside an axis-aligned box (original frame): the hand computation.
std::vector<double> heightsInBox(const Map& m, const std::vector<Eigen::Vector2d>& box, double floorZ, double pot) {
  const double x0 = std::min(box[0].x(), box[2].x()), x1 = std::max(box[0].x(), box[2].x());
  const double y0 = std::min(box[0].y(), box[2].y()), y1 = std::max(box[0].y(), box[2].y());
  std::vector<double> h;
  for (const auto& q : m.points) {
    const double x = q.x() + m.offset.x(), y = q.y() + m.offset.y();
    if (x > x0 && x < x1 && y > y0 && y < y1) h.push_back(q.z() + m.offset.z() - floorZ - pot);
  }
  return h;
}

double percentileBySort(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (double(v.size()) - 1) * p / 100;
  const size_t lo = size_t(std::floor(h));
  return lo + 1 < v.size() ? v[lo] + (h - double(lo)) * (v[lo + 1] - v[lo]) : v[lo];
}

// Each plants-table row of selection `sel` is at a pot of strip `strip`, every pot once; heights within tol.
QString checkPlants(const ui::LabelledTableModel* t, int sel, int strip, double heightTol) {
  const PotsFile& f = potsFile();
  const int cx = t->column("X"), cy = t->column("Y"), ch = t->column("Height (m)");
  std::vector<int> used(size_t(f.params.potsPerStrip), 0);
  int rows = 0;
  for (int r = 0; r < t->rowCount(); ++r) {
    if (t->row(r).selection != sel) continue;
    ++rows;
    const Eigen::Vector2d at(t->value(r, cx), t->value(r, cy));
    int best = -1;
    double bd = 0.06;
    for (int k = 0; k < f.params.potsPerStrip; ++k) {
      const double d = (f.scene.plants[size_t(strip * f.params.potsPerStrip + k)].centre - at).norm();
      if (d < bd) bd = d, best = k;
    }
    if (best < 0) return QString("row %1 is at no pot").arg(r);
    ++used[size_t(best)];
    const double truth = f.scene.plants[size_t(strip * f.params.potsPerStrip + best)].heightM;
    if (std::abs(t->value(r, ch) - truth) > heightTol)
      return QString("row %1: height %2 m, truth %3 m").arg(r).arg(t->value(r, ch)).arg(truth);
  }
  if (rows != f.params.potsPerStrip) return QString("%1 plants, %2 pots").arg(rows).arg(f.params.potsPerStrip);
  for (int u : used)
    if (u != 1) return "a pot has no plant or two";
  return {};
}
}  // namespace

SelectionTest::SelectionTest() = default;
SelectionTest::~SelectionTest() = default;

void SelectionTest::initTestCase() {
  w_ = makeWindow();
  QVERIFY(w_);
  QVERIFY2(openMapAndWait(*w_, potsFile().lasPath), qPrintable(w_->errors.join("\n")));
  ui::MainWindow& w = *w_->window;
  // The floor is the z-ref (a typed level, seed 002's "type a level").
  w.model()->undoStack()->push(new ui::SetZRefCommand(
      w.model(), ZRef{ZRef::Mode::Level, potsFile().scene.floorZ, {}, {}}, std::nullopt, "Set level"));
  QVERIFY(w.model()->ground());
  w.tools()->select()->trigger();
  QVERIFY(w.view()->topView());
  renderNow(w);
}

void SelectionTest::boxDragCreatesASelectionWithUndoRedo() {
  ui::MainWindow& w = *w_->window;
  const auto box = potsFile().stripBox(0);
  const Eigen::Vector3d a = localOf(w, box[0]), b = localOf(w, box[2]);
  pressAt(w, a);
  moveTo(w, 0.5 * (a + b));
  moveTo(w, b);
  releaseAt(w, b);
  const auto& sel = w.model()->project().selections;
  QCOMPARE(int(sel.size()), 1);
  QCOMPARE(sel[0].name, std::string("Selection 1"));
  QCOMPARE(int(sel[0].polygon.size()), 4);
  // The corners land where the mouse was, to a pixel or two of the top view.
  const double px = w.view()->pickAt(w.view()->worldToWidget(a)).worldPerPixel;
  QVERIFY((sel[0].polygon[0] - box[0]).norm() < 3 * px);
  QVERIFY((sel[0].polygon[2] - box[2]).norm() < 3 * px);
  QCOMPARE(w.model()->selectedSelection(), 0);
  w.model()->undoStack()->undo();
  QVERIFY(w.model()->project().selections.empty());
  QCOMPARE(w.model()->selectedSelection(), -1);
  w.model()->undoStack()->redo();
  QCOMPARE(int(w.model()->project().selections.size()), 1);
  QCOMPARE(w.model()->project().selections[0].polygon, sel[0].polygon);
}

void SelectionTest::lassoClicksAndDoubleClickCloseAPolygon() {
  ui::MainWindow& w = *w_->window;
  const auto box = potsFile().stripBox(1);
  // Esc cancels a lasso in progress.
  clickAt(w, localOf(w, box[3]));
  clickAt(w, localOf(w, box[2]));
  QTest::keyClick(w.view(), Qt::Key_Escape);
  QCOMPARE(w.tools()->selectTool()->state(), ui::Tool::State::Idle);
  QCOMPARE(int(w.model()->project().selections.size()), 1);
  // A pentagon round strip 2, starting at the corner farthest from strip 1, closed by a double click.
  const Eigen::Vector2d bulge(box[2].x() + 0.1, 0.5 * (box[1].y() + box[2].y()));
  const std::vector<Eigen::Vector2d> vertices{box[3], box[2], bulge, box[1], box[0]};
  for (size_t k = 0; k + 1 < vertices.size(); ++k) clickAt(w, localOf(w, vertices[k]));
  doubleClickAt(w, localOf(w, vertices.back()));
  const auto& sel = w.model()->project().selections;
  QCOMPARE(int(sel.size()), 2);
  QCOMPARE(int(sel[1].polygon.size()), 5);
  QCOMPARE(sel[1].name, std::string("Selection 2"));
  QCOMPARE(w.model()->selectedSelection(), 1);
  // Rename through the dock is one undo step too.
  w.model()->undoStack()->undo();
  QCOMPARE(int(w.model()->project().selections.size()), 1);
  w.model()->undoStack()->redo();
  QCOMPARE(int(w.model()->project().selections.size()), 2);
  QListWidgetItem* item = w.selection()->panel()->list()->item(1);
  QVERIFY(item);
  item->setText("Strip 2 lasso");
  QCOMPARE(sel[1].name, std::string("Strip 2 lasso"));
  w.model()->undoStack()->undo();
  QCOMPARE(sel[1].name, std::string("Selection 2"));
  w.model()->undoStack()->redo();
  QCOMPARE(sel[1].name, std::string("Strip 2 lasso"));
}

void SelectionTest::percentilesMatchHandComputation() {
  ui::MainWindow& w = *w_->window;
  ui::SelectionPanel* panel = w.selection()->panel();
  w.model()->selectSelection(0);
  panel->potHeight()->setValue(potsFile().scene.potHeightM);
  // The hand computation takes every point of the box: the outlier step (on by default) off first.
  QVERIFY(panel->removeOutliers()->isChecked());
  QCOMPARE(panel->outlierK()->value(), defaultPlantOutliers().k);
  QCOMPARE(panel->outlierSigma()->value(), defaultPlantOutliers().spacingMultiple);
  QVERIFY(panel->outlierRule()->currentData().toBool());  // the median-spacing rule, as the core's default
  panel->removeOutliers()->setChecked(false);
  QTest::mouseClick(panel->heightsButton(), Qt::LeftButton);
  ui::SelectionResults* results = w.selection()->results();
  QVERIFY2(waitUntil(*w_, [&] { return results->result(0) && results->result(0)->hasStats; }),
           qPrintable(w_->errors.join("\n")));
  const ui::LabelledTableModel* t = w.selection()->statistics()->table();
  QCOMPARE(t->rowCount(), 1);
  const std::vector<double> h = heightsInBox(*w.model()->map(), w.model()->project().selections[0].polygon,
                                             potsFile().scene.floorZ, potsFile().scene.potHeightM);
  QVERIFY(h.size() > 1000);
  QCOMPARE(t->value(0, t->column("Points")), double(h.size()));
  double mean = 0;
  for (double v : h) mean += v / double(h.size());
  QVERIFY(std::abs(t->value(0, t->column("h max (m)")) - *std::max_element(h.begin(), h.end())) < 1e-4);
  QVERIFY(std::abs(t->value(0, t->column("h mean (m)")) - mean) < 1e-4);
  for (double p : {50.0, 75.0, 90.0, 95.0, 97.5, 99.0, 99.5}) {
    const int c = t->column(QString("h p%1 (m)").arg(p));
    QVERIFY2(c >= 0, qPrintable(QString("no column for p%1").arg(p)));
    QVERIFY2(std::abs(t->value(0, c) - percentileBySort(h, p)) < 1e-4,
             qPrintable(QString("p%1: %2 vs %3").arg(p).arg(t->value(0, c)).arg(percentileBySort(h, p))));
  }
  // On again (as `cropcloud-cli plants` runs it): the box's points less exactly those the core's statistical
  // outlier removal (pinned against all-pairs k nearest distances elsewhere) drops with its default rule.
  panel->removeOutliers()->setChecked(true);
  QTest::mouseClick(panel->heightsButton(), Qt::LeftButton);
  QVERIFY2(waitUntil(*w_, [&] { return results->result(0) && results->result(0)->outliersRemoved > 0; }),
           qPrintable(w_->errors.join("\n")));
  const auto r = results->result(0);
  QCOMPARE(r->points.size() + r->outliersRemoved, h.size());
  const Map& m = *w.model()->map();
  Indices inBox;
  const auto& box = w.model()->project().selections[0].polygon;
  const double x0 = std::min(box[0].x(), box[2].x()), x1 = std::max(box[0].x(), box[2].x());
  const double y0 = std::min(box[0].y(), box[2].y()), y1 = std::max(box[0].y(), box[2].y());
  for (uint32_t i = 0; i < m.size(); ++i) {
    const Eigen::Vector3d q = m.toOriginal(m.points[i]);
    if (q.x() > x0 && q.x() < x1 && q.y() > y0 && q.y() < y1) inBox.push_back(i);
  }
  QCOMPARE(r->points, statisticalOutlierRemoval(m, inBox, defaultPlantOutliers()));
  QCOMPARE(w.model()->project().selections[0].routine.outliers.k, defaultPlantOutliers().k);
  QCOMPARE(w.model()->project().selections[0].routine.outliers.spacingMultiple,
           defaultPlantOutliers().spacingMultiple);
  QCOMPARE(t->value(0, t->column("Points")), double(r->points.size()));
}

void SelectionTest::euclideanPlantsMatchThePots() {
  ui::MainWindow& w = *w_->window;
  ui::SelectionPanel* panel = w.selection()->panel();
  w.model()->selectSelection(0);
  panel->clustering()->setCurrentIndex(0);
  panel->tolerance()->setValue(0.015);
  panel->minPoints()->setValue(20);
  QTest::mouseClick(panel->clusterButton(), Qt::LeftButton);
  ui::SelectionResults* results = w.selection()->results();
  QVERIFY2(waitUntil(*w_, [&] { return results->result(0) && !results->result(0)->traits.empty(); }),
           qPrintable(w_->errors.join("\n")));
  const ui::LabelledTableModel* plants = w.selection()->plants()->table();
  // Seed 001's bar in the core's lettuce test: heights within 2 cm.
  const QString problem = checkPlants(plants, 0, 0, 0.02);
  QVERIFY2(problem.isEmpty(), qPrintable(problem));
  // Undo drops the clustering (the statistics stay), redo brings it back from the cache at once.
  w.model()->undoStack()->undo();
  QCOMPARE(plants->rowCount(), 0);
  QCOMPARE(w.selection()->statistics()->table()->rowCount(), 1);
  w.model()->undoStack()->redo();
  QCOMPARE(plants->rowCount(), potsFile().params.potsPerStrip);

  // Ground fitted on the selection's points alone: where the generator put floor, the fitted ground must be the
  // floor, so the floor points' mean height is minus the pot height (heights are above ground minus the pot).
  // The local model (the grid DTM of METHODS.md): a single RANSAC plane through floor and pot rims tilts here.
  const QString method = "local";
  panel->groundMethod()->setCurrentIndex(panel->groundMethod()->findData(method));
  QTest::mouseClick(panel->fitGroundButton(), Qt::LeftButton);
  QVERIFY2(waitUntil(*w_, [&] { return results->result(0) && results->result(0)->groundName == "local"; }),
           qPrintable(w_->errors.join("\n")));
  const auto fitted = results->result(0);
  // The outlier step (on) thins the sparser floor; of the floor points it keeps, the model labels 90 % as ground.
  QCOMPARE(fitted->isGround.size(), fitted->points.size());
  size_t floorKept = 0, floorFound = 0;
  for (size_t k = 0; k < fitted->points.size(); ++k)
    if (potsFile().scene.isGround[fitted->points[k]]) ++floorKept, floorFound += fitted->isGround[k];
  QVERIFY2(floorKept > 1000 && floorFound > 0.9 * double(floorKept),
           qPrintable(QString("%1 of %2 floor points labelled ground").arg(floorFound).arg(floorKept)));
  double floorMean = 0;
  size_t floorN = 0;
  for (size_t k = 0; k < fitted->points.size(); ++k)
    if (potsFile().scene.isGround[fitted->points[k]]) floorMean += fitted->heightsM[k], ++floorN;
  QVERIFY(floorN > 1000);
  floorMean = floorMean / double(floorN) + potsFile().scene.potHeightM;
  QVERIFY2(std::abs(floorMean) < 0.005, qPrintable(QString("floor at %1 m above the fitted ground").arg(floorMean)));
  const ui::LabelledTableModel* stats = w.selection()->statistics()->table();
  QCOMPARE(stats->data(stats->index(0, 1), Qt::DisplayRole).toString(), method);
  QCOMPARE(plants->rowCount(), potsFile().params.potsPerStrip);
  w.model()->undoStack()->undo();
  QCOMPARE(plants->rowCount(), potsFile().params.potsPerStrip);
  QCOMPARE(results->result(0)->groundName, std::string("z-ref"));
  panel->groundMethod()->setCurrentIndex(0);
  renderNow(w);
}

void SelectionTest::kMeansOnTheLassoAndTooLargeK() {
  ui::MainWindow& w = *w_->window;
  ui::SelectionPanel* panel = w.selection()->panel();
  w.model()->selectSelection(1);
  panel->clustering()->setCurrentIndex(1);
  panel->k()->setValue(potsFile().params.potsPerStrip);
  QTest::mouseClick(panel->clusterButton(), Qt::LeftButton);
  ui::SelectionResults* results = w.selection()->results();
  QVERIFY2(waitUntil(*w_, [&] { return results->result(1) && !results->result(1)->traits.empty(); }),
           qPrintable(w_->errors.join("\n")));
  const QString problem = checkPlants(w.selection()->plants()->table(), 1, 1, 0.02);
  QVERIFY2(problem.isEmpty(), qPrintable(problem));

  const int steps = w.model()->undoStack()->count();
  panel->k()->setValue(panel->k()->maximum());
  QTest::mouseClick(panel->clusterButton(), Qt::LeftButton);
  QElapsedTimer t;
  t.start();
  while (w_->errors.isEmpty() && t.elapsed() < 30000) QTest::qWait(30);
  QCOMPARE(w_->errors.size(), 1);
  QVERIFY2(w_->errors[0].contains("larger than"), qPrintable(w_->errors[0]));
  w_->errors.clear();
  QCOMPARE(w.model()->undoStack()->count(), steps);
  QCOMPARE(w.model()->project().selections[1].routine.kmeans.k, potsFile().params.potsPerStrip);
}

void SelectionTest::histogramShowsTheTablePercentiles() {
  ui::MainWindow& w = *w_->window;
  w.model()->selectSelection(-1);
  w.model()->selectSelection(0);
  ui::HistogramPanel* hist = w.selection()->histogram();
  QCOMPARE(hist->subject(), ui::HistogramPanel::Subject::Selection);
  const auto r = w.selection()->results()->result(0);
  QVERIFY(r && r->hasStats);
  QCOMPARE(int(hist->lines().size()), int(r->stats.percentiles.size()));
  for (size_t k = 0; k < hist->lines().size(); ++k) QCOMPARE(hist->lines()[k].second, r->stats.valuesM[k]);
  int total = 0;
  for (int c : hist->counts()) total += c;
  QCOMPARE(size_t(total), r->points.size());
  renderNow(w);
  QTest::qWait(200);
  QVERIFY(w.grab().save(scratchPath("selection_window.png")));
  QVERIFY(hist->grab().save(scratchPath("selection_histogram.png")));

  // A tree picked in the Trees table: the canopy points of its cylinder (above the canopy threshold), counted here
  // by hand, over the tallest pot.
  const PotsFile& f = potsFile();
  const LettuceTruth* tall = &f.scene.plants[0];
  for (const LettuceTruth& t : f.scene.plants)
    if (t.heightM > tall->heightM) tall = &t;
  TreeMark tree;
  tree.centre = tall->centre;
  tree.radiusM = 0.2;
  w.model()->undoStack()->push(new ui::AddTreeCommand(w.model(), tree));
  QCOMPARE(hist->subject(), ui::HistogramPanel::Subject::Tree);
  const Map& m = *w.model()->map();
  size_t inCylinder = 0;
  for (const auto& q : m.points) {
    const Eigen::Vector2d xy(q.x() + m.offset.x(), q.y() + m.offset.y());
    if ((xy - tree.centre).norm() <= tree.radiusM && q.z() + m.offset.z() - f.scene.floorZ > w.model()->canopyMinHeightM())
      ++inCylinder;
  }
  QVERIFY(inCylinder > 50);
  total = 0;
  for (int c : hist->counts()) total += c;
  QCOMPARE(size_t(total), inCylinder);
  QCOMPARE(int(hist->lines().size()), 7);
  QVERIFY(hist->lines().back().second <= tall->heightM + f.scene.potHeightM + 0.02);
  w.model()->undoStack()->undo();

  // A plot picked in the Plots table: a one-plot grid laid by hand over strip 3; every point of its box counts.
  const auto box3 = f.stripBox(2);
  PlotGrid g;
  g.origin = box3[0];
  g.plotLengthM = g.colPitchM = box3[1].x() - box3[0].x();
  g.plotWidthM = g.rowPitchM = box3[3].y() - box3[0].y();
  g.rows = g.cols = 1;
  w.model()->undoStack()->push(
      new ui::SetPlotGridCommand(w.model(), plotGridToJson(g), measurePlots(m, g, *w.model()->ground()), "Grid"));
  w.model()->selectPlot(0);
  QCOMPARE(hist->subject(), ui::HistogramPanel::Subject::Plot);
  total = 0;
  for (int c : hist->counts()) total += c;
  QCOMPARE(size_t(total), heightsInBox(m, box3, f.scene.floorZ, 0).size());
  QVERIFY(hist->title().contains("R01C01"));
  w.model()->undoStack()->undo();

  w.model()->selectSelection(-1);
  w.model()->selectSelection(0);
  QCOMPARE(hist->subject(), ui::HistogramPanel::Subject::Selection);
  QVERIFY(w.selection()->panel()->grab().save(scratchPath("selection_dock.png")));
}

void SelectionTest::savedProjectReopensAndMatchesCli() {
  ui::MainWindow& w = *w_->window;
  const QString project = scratchPath("pots_selection.cropcloud");
  QVERIFY(w.documents()->saveAs(project));
  const QString out = scratchPath("pots_selection_tables");
  QProcess cli;
  cli.start(QString(CC_BIN_DIR) + "/cropcloud-cli", {"run", project, "--out", out});
  QVERIFY(cli.waitForFinished(120000));
  QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
  auto slurp = [](const QString& p) {
    QFile f(p);
    return f.open(QIODevice::ReadOnly) ? f.readAll().toStdString() : std::string();
  };
  const std::string stats = slurp(out + "/selection_stats.csv"), plants = slurp(out + "/selection_plants.csv");
  QVERIFY(!stats.empty() && !plants.empty());
  // The GUI's export writes exactly what the CLI recomputed.
  QCOMPARE(w.selection()->statistics()->csvText(), stats);
  QCOMPARE(w.selection()->plants()->csvText(), plants);
  QVERIFY(w.selection()->plants()->exportCsv(scratchPath("gui_plants.csv")));
  QCOMPARE(slurp(scratchPath("gui_plants.csv")), plants);

  auto w2 = makeWindow();
  QVERIFY(openMapAndWait(*w2, potsFile().lasPath));
  QVERIFY(openProjectAndWait(*w2, project));
  ui::SelectionResults* r2 = w2->window->selection()->results();
  QVERIFY2(waitUntil(*w2, [&] { return r2->result(0) && r2->result(1); }), qPrintable(w2->errors.join("\n")));
  QCOMPARE(int(w2->window->model()->project().selections.size()), 2);
  QCOMPARE(w2->window->model()->project().selections[1].name, std::string("Strip 2 lasso"));
  QCOMPARE(w2->window->selection()->statistics()->csvText(), stats);
  QCOMPARE(w2->window->selection()->plants()->csvText(), plants);
  QCOMPARE(w2->window->selection()->plants()->table()->rowCount(), 2 * potsFile().params.potsPerStrip);
}

void SelectionTest::cleanupTestCase() { w_.reset(); }

}  // namespace cc::test

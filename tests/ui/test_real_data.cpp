#include "test_real_data.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QTest>
#include <QUndoStack>

#include "ProjectModel.h"
#include "actions/ViewActions.h"
#include "commands/ProjectCommands.h"
#include "cropcloud/io.h"
#include "cropcloud/plot_grid.h"
#include "panels/ZRefPanel.h"
#include "test_paths.h"
#include "ui_fixture.h"
#include "view/CloudView.h"
#include "view/Colouring.h"
#include "view/ScaleBar.h"
#include "view/ScenePresenter.h"
#include "actions/ToolActions.h"
#include "jobs/JobRunner.h"
#include "panels/SelectionDocks.h"
#include "panels/SelectionPanel.h"
#include <QElapsedTimer>
#include <QFontMetrics>
#include "panels/PlotsPanel.h"
#include "panels/ResultTableModel.h"
#include "panels/TreesPanel.h"
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QValueAxis>
#include "jobs/SelectionResults.h"
#include "panels/HistogramPanel.h"
#include <QPushButton>
#include <QSpinBox>
#include <cstdio>

namespace cc::test {
namespace {
QString real(const QString& sub) { return QString(CC_SHARED_DIR) + "/data/real/" + sub; }
#define CC_REQUIRE_REAL(path)                                                                  \
  if (!QFileInfo::exists(path)) QSKIP(qPrintable("../shared/data/real is not here (" + (path) + "); skipping"))

const QString kChablais = "chablais3-forest-inventory/las_chablais3.laz";
const QString kMaize = "maize-field-tls/pointcnn_test.txt";

// Every corner of the map's box projects into the view, and the box spans at least a third of its width or
// height: the map is framed, not a dot beside something else.
QString framed(ui::MainWindow& w) {
  const Bounds b = localBounds(*w.model()->map());
  int x0 = 1 << 30, x1 = -(1 << 30), y0 = 1 << 30, y1 = -(1 << 30);
  for (int c = 0; c < 8; ++c) {
    const QPoint p = w.view()->worldToWidget({c & 1 ? b.max.x() : b.min.x(), c & 2 ? b.max.y() : b.min.y(),
                                              c & 4 ? b.max.z() : b.min.z()});
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  const QSize s = w.view()->size();
  if (x0 < 0 || y0 < 0 || x1 > s.width() || y1 > s.height())
    return QString("the map's box (%1..%2, %3..%4) leaves the %5 x %6 view")
        .arg(x0).arg(x1).arg(y0).arg(y1).arg(s.width()).arg(s.height());
  if (x1 - x0 < s.width() / 3 && y1 - y0 < s.height() / 3)
    return QString("the map covers only %1 x %2 px of the %3 x %4 view")
        .arg(x1 - x0).arg(y1 - y0).arg(s.width()).arg(s.height());
  return {};
}
}  // namespace

namespace {
void colourBy(ui::MainWindow& w, ui::ColourBy mode) {
  QComboBox* box = w.viewActions()->colourBy();
  box->setCurrentIndex(box->findData(int(mode)));
  w.scene()->flush();
  renderNow(w);
}
}  // namespace

void RealDataTest::anotherMapStartsANewProject() {
  CC_REQUIRE_REAL(real(kChablais));
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, real(kChablais)));
  ui::ProjectModel* model = w->window->model();
  // A grid and a z-ref on the forest, in its Lambert-93 coordinates (x ~ 974,000, y ~ 6,581,000).
  PlotGrid grid;
  grid.origin = model->map()->offset.head<2>() + Eigen::Vector2d(10, 10);
  grid.rows = 2, grid.cols = 3;
  grid.plotLengthM = 8, grid.plotWidthM = 5, grid.rowPitchM = 10, grid.colPitchM = 7;
  model->undoStack()->push(new ui::SetPlotGridCommand(model, plotGridToJson(grid), {}, "grid"));
  model->undoStack()->push(new ui::SetZRefCommand(model, ZRef{ZRef::Mode::Level, 1350, {}, {}}, std::nullopt, "level"));
  QVERIFY(model->plotGrid().has_value());
  // The user answers "don't save" and opens the maize scan (a local frame near 0).
  QVERIFY(openMapAndWait(*w, real(kMaize)));
  QVERIFY2(!model->plotGrid().has_value(), "the forest's plot grid stayed on the maize scan");
  QCOMPARE(int(model->project().zref.mode), int(ZRef::Mode::None));
  QVERIFY(!model->ground());
  QCOMPARE(model->undoStack()->count(), 0);
  QVERIFY(model->path().isEmpty());
  QCOMPARE(model->project().mapPaths.size(), size_t(1));
  QCOMPARE(QFileInfo(QString::fromStdString(model->project().mapPaths[0])).fileName(), QString("pointcnn_test.txt"));
  for (bool top : {false, true}) {
    w->window->view()->setTopView(top);
    renderNow(*w->window);
    const QString problem = framed(*w->window);
    QVERIFY2(problem.isEmpty(), qPrintable((top ? "top view: " : "3D view: ") + problem));
  }
  // Reopening the same map keeps the edits (a reload, not another map).
  model->undoStack()->push(new ui::SetZRefCommand(model, ZRef{ZRef::Mode::Level, 0.1, {}, {}}, std::nullopt, "level"));
  QVERIFY(openMapAndWait(*w, real(kMaize)));
  QCOMPARE(int(model->project().zref.mode), int(ZRef::Mode::Level));
}

void RealDataTest::feetMapsAreLabelledInFeet() {
  // Units as the providers' READMEs give them: autzen in international feet, 4_6_crop in US survey feet.
  const struct {
    QString file, unit;
  } cases[] = {{"autzen-als/autzen_trim.las", "ft"}, {"pdal-4_6-crop/4_6_crop.las", "US ft"}, {kChablais, "m"}};
  CC_REQUIRE_REAL(real(cases[0].file));
  auto w = makeWindow();
  for (const auto& c : cases) {
    QVERIFY(openMapAndWait(*w, real(c.file)));
    colourBy(*w->window, ui::ColourBy::Elevation);  // autzen has real RGB and opens coloured by it
    renderNow(*w->window);
    const QString title = w->window->scene()->legendTitle();
    QVERIFY2(title.contains("(" + c.unit + ")"), qPrintable(c.file + ": legend " + title));
    const QString bar = QString::fromStdString(w->window->view()->scaleBarLabel());
    const QString barUnit = bar.section(' ', 1);
    QVERIFY2(c.unit == "m" ? (barUnit == "m" || barUnit == "cm" || barUnit == "km") : barUnit == c.unit,
             qPrintable(c.file + ": scale bar " + bar));
    const auto boxes = w->window->zrefPanel()->findChildren<QDoubleSpinBox*>();
    QVERIFY(!boxes.isEmpty());
    for (const QDoubleSpinBox* b : boxes) QCOMPARE(b->suffix(), " " + c.unit);
    // The length boxes of the other docks too (selection tolerance and pot height, plot sizes, band width).
    int lengths = 0;
    for (const QDoubleSpinBox* b : w->window->findChildren<QDoubleSpinBox*>()) {
      // Not lengths: angles (the outlier step's multiplier has no suffix: its rule box says what it multiplies).
      if (b->suffix().isEmpty() || b->suffix().contains("°")) continue;
      QVERIFY2(b->suffix() == " " + c.unit, qPrintable(c.file + ": a box says '" + b->suffix() + "'"));
      ++lengths;
    }
    QVERIFY(lengths > 8);
    // And the tables' headers.
    const auto* trees = w->window->treesPanel()->treesTable();
    QStringList titles;
    for (int k = 0; k < trees->columnCount(); ++k) titles << trees->headerData(k, Qt::Horizontal, Qt::DisplayRole).toString();
    QVERIFY2(titles.contains("Canopy height (" + c.unit + ")"), qPrintable(c.file + ": " + titles.join(", ")));
  }
}

namespace {
// Pixel box (widget coordinates, y down) of the map's local bounds.
QRect projectedBox(ui::MainWindow& w) {
  const Bounds b = localBounds(*w.model()->map());
  QRect r;
  for (int c = 0; c < 8; ++c) {
    const QPoint p = w.view()->worldToWidget({c & 1 ? b.max.x() : b.min.x(), c & 2 ? b.max.y() : b.min.y(),
                                              c & 4 ? b.max.z() : b.min.z()});
    r = r.isNull() ? QRect(p, QSize(1, 1)) : r.united(QRect(p, QSize(1, 1)));
  }
  return r;
}
}  // namespace

void RealDataTest::allZeroRgbFallsBackWithANote() {
  // PDAL's 4_6_crop is point format 3 with every RGB field 0 (its README): black points on the dark background.
  const QString file = real("pdal-4_6-crop/4_6_crop.las");
  CC_REQUIRE_REAL(file);
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, file));
  QVERIFY(w->window->model()->map()->hasRgb());
  colourBy(*w->window, ui::ColourBy::Rgb);
  QVERIFY2(w->window->view()->notice().contains("RGB is all zero"), qPrintable(w->window->view()->notice()));
  QVERIFY2(w->window->scene()->legendTitle().startsWith("Elevation"), qPrintable(w->window->scene()->legendTitle()));
  // Autzen's RGB is real (8-bit values in 16-bit fields): shown, no note.
  const QString autzen = real("autzen-als/autzen_trim.las");
  QVERIFY(openMapAndWait(*w, autzen));
  colourBy(*w->window, ui::ColourBy::Rgb);
  QVERIFY2(w->window->view()->notice().isEmpty(), qPrintable(w->window->view()->notice()));
  QCOMPARE(w->window->scene()->legendTitle(), QString("RGB"));
}

void RealDataTest::legendNumbersSuitTheRange() {
  const QString forest = real(kChablais), lettuce = real("lettuce-cos/pc-plant.pcd");
  CC_REQUIRE_REAL(forest);
  const Map f = readMap(forest.toStdString()), l = readMap(lettuce.toStdString());
  // Intensity 10..221 (whole numbers): no decimals. Forest elevations 1353..1401 m: tenths of a metre. The
  // lettuce's 0.05..0.22 m: millimetres (two decimals printed 0.09 0.12 0.15 for steps of 3.3 cm).
  QCOMPARE(ui::colourMap(f, ui::ColourBy::Intensity, nullptr, nullptr).labelFormat, QString("%.0f"));
  QCOMPARE(ui::colourMap(f, ui::ColourBy::Elevation, nullptr, nullptr).labelFormat, QString("%.1f"));
  QCOMPARE(ui::colourMap(l, ui::ColourBy::Elevation, nullptr, nullptr).labelFormat, QString("%.3f"));
}

void RealDataTest::planViewLeavesTheScaleBarFree() {
  // The field maize plot is 4.2 x 12.9 m: in the plan view its height sets the zoom, and its end reached under
  // the scale bar at the bottom of the view.
  const QString file = real(kMaize);
  CC_REQUIRE_REAL(file);
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, file));
  w->window->viewActions()->topView()->setChecked(true);
  renderNow(*w->window);
  const QRect box = projectedBox(*w->window);
  const int h = w->window->view()->height();
  QVERIFY2(box.bottom() < h - 40, qPrintable(QString("the map reaches y = %1 of %2").arg(box.bottom()).arg(h)));
  QVERIFY2(box.top() > 0, qPrintable(QString("the map's far end is cut at y = %1").arg(box.top())));
  QVERIFY2(box.height() > 0.75 * h, qPrintable(QString("the map is only %1 of %2 px tall").arg(box.height()).arg(h)));
  // Detected plots (the plants' tops, over 16 of them) coloured by plot have no legend: the freed strip must not
  // zoom the map into the scale bar. The scan has hardly any soil left (its README), so no ground model can be
  // fitted (refused since issue 14); its z starts at the soil, 0: the z-ref a user gives it.
  ui::ProjectModel* model = w->window->model();
  model->undoStack()->push(new ui::SetZRefCommand(model, ZRef{ZRef::Mode::Level, 0.0, {}, {}}, std::nullopt, "level"));
  QTest::mouseClick(w->window->plotsPanel()->detectButton(), Qt::LeftButton);
  QElapsedTimer t;
  t.start();
  while ((w->window->jobs()->busy() || !w->window->model()->plotGrid()) && t.elapsed() < 60000 && w->errors.isEmpty())
    QTest::qWait(30);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QVERIFY(w->window->model()->plotGrid().has_value());
  // The scan is one field plot, which detection now reads as such (plants thinning along a row are not plots):
  // more than 16 plots are laid over it by hand, as a user splitting it into sub-plots would.
  PlotGrid grid = *model->plotGrid();
  const Bounds b = originalBounds(*model->map());
  grid.origin = b.min.head<2>(), grid.angleRad = 0;
  grid.rows = 9, grid.cols = 2;
  grid.rowPitchM = (b.max.y() - b.min.y()) / 9, grid.colPitchM = (b.max.x() - b.min.x()) / 2;
  grid.plotLengthM = 0.9 * grid.colPitchM, grid.plotWidthM = 0.9 * grid.rowPitchM;
  grid.enabled.clear(), grid.nudges.clear(), grid.confidence.clear();
  model->undoStack()->push(new ui::SetPlotGridCommand(model, plotGridToJson(grid), {}, "grid"));
  QVERIFY(model->plotGrid()->rows * model->plotGrid()->cols > 16);
  // The plot colouring is a job: until it ends the detected grid's labels (one plot, a legend) are shown.
  t.restart();
  while ((w->window->jobs()->busy() || !model->plotLabelsCurrent()) && t.elapsed() < 60000 && w->errors.isEmpty())
    QTest::qWait(30);
  QVERIFY(model->plotLabelsCurrent());
  colourBy(*w->window, ui::ColourBy::Plot);
  const QRect after = projectedBox(*w->window);
  QVERIFY2(after.bottom() < h - 40, qPrintable(QString("without a legend the map reaches y = %1 of %2").arg(after.bottom()).arg(h)));
}

void RealDataTest::classNamesDoNotCoverTheMap() {
  // Chablais's classes 2, 4 and 15: "4 medium vegetation" is written left of the swatches, about 120 px wide.
  const QString file = real(kChablais);
  CC_REQUIRE_REAL(file);
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, file));
  w->window->viewActions()->topView()->setChecked(true);
  for (bool reset : {false, true}) {
    colourBy(*w->window, ui::ColourBy::Classification);
    if (reset) w->window->view()->resetView(), renderNow(*w->window);
    const QRect box = projectedBox(*w->window);
    const int width = w->window->view()->width();
    const int labelsFrom = int(0.88 * width) - 120;  // the legend's bar starts at 88 % of the width
    QVERIFY2(box.right() < labelsFrom, qPrintable(QString("the map reaches x = %1, the class names start at %2")
                                                      .arg(box.right()).arg(labelsFrom)));
    QVERIFY(box.left() >= 0);
    colourBy(*w->window, ui::ColourBy::Elevation);
  }
}

void RealDataTest::histogramLabelsFitTheDock() {
  // A box over the middle of the Chablais forest, local ground, percentile heights: heights 0..30 m in the
  // Height histogram dock beside the view.
  const QString file = real(kChablais);
  CC_REQUIRE_REAL(file);
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, file));
  ui::MainWindow& mw = *w->window;
  mw.tools()->select()->trigger();
  renderNow(mw);
  const Eigen::Vector2d o = mw.model()->map()->offset.head<2>();
  const Eigen::Vector3d a = localOf(mw, o + Eigen::Vector2d(20, 20)), b = localOf(mw, o + Eigen::Vector2d(50, 50));
  pressAt(mw, a);
  moveTo(mw, 0.5 * (a + b));
  releaseAt(mw, b);
  QCOMPARE(int(mw.model()->project().selections.size()), 1);
  ui::SelectionPanel* panel = mw.selection()->panel();
  panel->groundMethod()->setCurrentIndex(panel->groundMethod()->findData("local"));
  QTest::mouseClick(panel->fitGroundButton(), Qt::LeftButton);
  QElapsedTimer t;
  t.start();
  while ((mw.jobs()->busy() || !mw.selection()->results()->result(0)) && t.elapsed() < 60000 && w->errors.isEmpty())
    QTest::qWait(30);
  QTest::mouseClick(panel->heightsButton(), Qt::LeftButton);
  while ((mw.jobs()->busy() || !mw.selection()->results()->result(0)->hasStats) && t.elapsed() < 60000 &&
         w->errors.isEmpty())
    QTest::qWait(30);
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QTest::qWait(100);
  QtCharts::QChart* chart = mw.selection()->histogram()->chartView()->chart();
  const auto axes = chart->axes(Qt::Horizontal);
  QCOMPARE(axes.size(), 1);
  auto* x = qobject_cast<QtCharts::QValueAxis*>(axes[0]);
  QVERIFY(x);
  // Every tick label, printed with the axis's format, side by side within the plot area's width.
  const QFontMetrics fm(x->labelsFont());
  int total = 0;
  for (int k = 0; k < x->tickCount(); ++k) {
    const double v = x->min() + k * (x->max() - x->min()) / (x->tickCount() - 1);
    total += fm.horizontalAdvance(QString::asprintf(x->labelFormat().toLatin1().constData(), v)) + 6;
  }
  QVERIFY2(total <= chart->plotArea().width(),
           qPrintable(QString("%1 tick labels (%2) need %3 px, the plot is %4 px wide")
                          .arg(x->tickCount()).arg(x->labelFormat()).arg(total).arg(chart->plotArea().width())));
}

void RealDataTest::scaleBarReadsAtAnySize() {
  // A sixth of a 600 px view, rounded down to 1, 2 or 5 x 10^k: from a leaf's millimetres to the 1e9 m extent
  // of the LAZ corpus's random-coordinate file (pf6_rand_c20k), always plain digits and a unit.
  ui::ScaleBar bar;
  const struct {
    double unitsPerPixel;
    const char* unit;
    std::string label;
  } cases[] = {{0.00005, "m", "5 mm"}, {0.0003, "m", "2 cm"}, {0.02, "m", "2 m"},     {5, "m", "500 m"},
               {50, "m", "5 km"},      {2e7, "m", "2000000 km"}, {1.5, "ft", "100 ft"}, {0.1, "US ft", "10 US ft"}};
  for (const auto& c : cases) {
    bar.setUnit(c.unit);
    bar.update(c.unitsPerPixel, 600, 400);
    QCOMPARE(QString::fromStdString(bar.label()), QString::fromStdString(c.label));
  }
}

}  // namespace cc::test

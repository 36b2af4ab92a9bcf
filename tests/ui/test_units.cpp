#include "test_units.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QTest>
#include <cmath>
#include <random>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "actions/ViewActions.h"
#include "cropcloud/io.h"
#include "cropcloud/project.h"
#include "jobs/JobRunner.h"
#include "panels/ResultTableModel.h"
#include "ui_fixture.h"
#include "view/CloudView.h"
#include "view/Colouring.h"

namespace cc::test {
namespace {

// A plant scanned in millimetres: a 30 mm-radius head above a 60 x 60 mm pot top, 86 mm tall, written as PLY.
QString millimetrePlant() {
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(-30, 30);
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d at(1200, 3400, 50);
  for (int i = 0; i < 40000; ++i) {
    if (i % 4 == 0) {
      pts.push_back(at + Eigen::Vector3d(u(rng), u(rng), 0));
    } else {
      pts.push_back(at + Eigen::Vector3d(0, 0, 56) + 30 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
    }
  }
  const QString path = scratchPath("plant_mm.ply");
  writeMap(mapFromOriginal(pts), path.toStdString());
  return path;
}

double heightOf(const ui::MainWindow& w) {
  const Bounds b = localBounds(*w.model()->map());
  return b.max.z() - b.min.z();
}

bool waitIdle(Window& w) {
  QElapsedTimer t;
  t.start();
  QTest::qWait(50);
  while (w.window->jobs()->busy() && t.elapsed() < 60000) QTest::qWait(20);
  return !w.window->jobs()->busy();
}

}  // namespace

void UnitsTest::millimetreScanIsAskedReadAndKeptInTheProject() {
  const QString plant = millimetrePlant();
  const QString projectPath = scratchPath("plant_mm.cropcloud");
  {
    auto w = makeWindow();
    QVERIFY(w);
    w->unitAnswer = "mm";
    QVERIFY(openMapAndWait(*w, plant));
    QCOMPARE(w->unitQuestions, 1);
    QVERIFY2(std::abs(heightOf(*w->window) - 0.086) < 0.002, qPrintable(QString::number(heightOf(*w->window))));
    QCOMPARE(w->window->model()->project().mapUnits, (std::vector<std::string>{"mm"}));
    // The scale bar under an 8.6 cm plant: centimetres or millimetres, not the "20 m" of issue 14.
    renderNow(*w->window);
    const QString label = QString::fromStdString(w->window->view()->scaleBarLabel());
    QVERIFY2(label.endsWith(" cm") || label.endsWith(" mm"), qPrintable(label));
    QVERIFY(w->window->documents()->saveAs(projectPath));
    QCOMPARE(loadProject(projectPath.toStdString()).mapUnits, (std::vector<std::string>{"mm"}));
  }
  {
    // Reopened: the project says the unit, nobody is asked.
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(openProjectAndWait(*w, projectPath));
    QVERIFY(waitIdle(*w));
    QCOMPARE(w->unitQuestions, 0);
    QVERIFY(std::abs(heightOf(*w->window) - 0.086) < 0.002);
    // File > Map unit: "it was metres after all" reopens it unconverted (no edits to clear, so no question).
    w->unitAnswer = "m";
    w->window->documents()->chooseMapUnit();
    QVERIFY(waitIdle(*w));
    QCOMPARE(w->unitQuestions, 1);
    QCOMPARE(w->questions, 0);
    QVERIFY2(std::abs(heightOf(*w->window) - 86) < 2, qPrintable(QString::number(heightOf(*w->window))));
    QCOMPARE(w->window->model()->project().mapUnits, (std::vector<std::string>{"m"}));
    QVERIFY(w->errors.isEmpty());
  }
  {
    // Cancelled, the map stays as read (metres assumed) and nothing is recorded: the next opening asks again.
    auto w = makeWindow();
    QVERIFY(w);
    QVERIFY(openMapAndWait(*w, plant));
    QCOMPARE(w->unitQuestions, 1);
    QVERIFY(std::abs(heightOf(*w->window) - 86) < 2);
    QVERIFY(w->window->model()->project().mapUnits.empty());
  }
}

void UnitsTest::fieldMapIsNotAskedAbout() {
  auto w = makeWindow();
  QVERIFY(w);
  w->unitAnswer = "mm";
  QVERIFY(openMapAndWait(*w, orchardFile().lasPath));
  QCOMPARE(w->unitQuestions, 0);
  QVERIFY(w->window->model()->project().mapUnits.empty());
}

void UnitsTest::rgbMapOpensColouredByRgb() {
  const auto mode = [](Window& w) { return ui::ColourBy(w.window->viewActions()->colourBy()->currentData().toInt()); };
  Map m = orchardFile().scene.map;
  m.rgb.assign(m.size(), {0, 0, 0});
  const QString zero = scratchPath("rgb_zero.las"), real = scratchPath("rgb_real.las");
  writeMap(m, zero.toStdString());
  for (size_t i = 0; i < m.size(); ++i) m.rgb[i] = {uint16_t(i % 251 * 257), 40000, 1000};
  writeMap(m, real.toStdString());
  auto w = makeWindow();
  QVERIFY(w);
  QVERIFY(openMapAndWait(*w, zero));
  QCOMPARE(mode(*w), ui::ColourBy::Elevation);  // all-zero RGB: elevation, as before
  QVERIFY(openMapAndWait(*w, real));
  QCOMPARE(mode(*w), ui::ColourBy::Rgb);
}

void UnitsTest::lengthColumnsGetTheScalesDecimals() {
  ui::ResultTableModel t({{"Plant", "plant_id", 0}, {"Height (m)", "height", 3}, {"Points", "n_points", 0}});
  t.setRows({{1, 0.012345, 4000}});
  QCOMPARE(t.data(t.index(0, 1), Qt::DisplayRole).toString(), QString("0.012"));
  t.setLengthUnit("m", 1);  // a map scanned at 0.1 mm (tableDigits)
  QCOMPARE(t.data(t.index(0, 1), Qt::DisplayRole).toString(), QString("0.0123"));
  QCOMPARE(t.data(t.index(0, 2), Qt::DisplayRole).toString(), QString("4000"));
  // In the app: a field map's tables keep their decimals, the millimetre plant's length columns get one more.
  auto w = makeWindow();
  QVERIFY(w);
  w->unitAnswer = "mm";
  const auto decimals = [&w] {
    std::vector<int> d;
    for (ui::ResultTableModel* r : w->window->findChildren<ui::ResultTableModel*>())
      for (int c = 0; c < r->columnCount(); ++c)
        if (ui::isLengthTitle(r->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString()))
          d.push_back(r->decimalsOf(c));
    return d;
  };
  QVERIFY(openMapAndWait(*w, orchardFile().lasPath));
  const std::vector<int> field = decimals();
  QVERIFY(!field.empty());
  QVERIFY(openMapAndWait(*w, scratchPath("plant_mm.ply")));
  const std::vector<int> plant = decimals();
  QCOMPARE(plant.size(), field.size());
  for (size_t i = 0; i < field.size(); ++i) QCOMPARE(plant[i], field[i] + 1);
}

}  // namespace cc::test

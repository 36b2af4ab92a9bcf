#include "test_one_set.h"

#include <QComboBox>
#include <QDockWidget>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "commands/GrowthCommands.h"
#include "commands/ProjectCommands.h"
#include "commands/SelectionCommands.h"
#include "cropcloud/io.h"
#include "cropcloud/synth.h"
#include "edit_fixture.h"
#include "jobs/JobRunner.h"
#include "panels/DatedMapsPanel.h"
#include "panels/GrowthChartPanel.h"
#include "panels/GrowthComparisonPanel.h"
#include "panels/PlotsPanel.h"
#include "panels/SelectionDocks.h"
#include "panels/SelectionTables.h"
#include "panels/TreesPanel.h"
#include "test_paths.h"
#include "ui_fixture.h"

namespace cc::test {
namespace {

struct Trial {
  WheatPlotsScene early, late;
  QString earlyPath, latePath;
};

// A flat 4 x 5 wheat trial (so a level is its soil) on two dates, the second 0.25 m taller.
const Trial& trial() {
  static const Trial t = [] {
    Trial s;
    WheatPlotsParams p;
    p.rows = 4, p.cols = 5;
    p.slopeX = p.slopeY = 0;
    p.common.seed = 15;
    p.common.points = 50000;
    s.early = makeWheatPlots(p);
    p.minHeightM += 0.25, p.maxHeightM += 0.25;
    s.late = makeWheatPlots(p);
    s.earlyPath = scratchPath("one_set_early.las");
    s.latePath = scratchPath("one_set_late.las");
    writeMap(s.early.map, s.earlyPath.toStdString());
    writeMap(s.late.map, s.latePath.toStdString());
    return s;
  }();
  return t;
}

QByteArray slurp(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<cannot read " + path.toUtf8() + ">");
}

QString exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Runs cropcloud-cli; fails the test with its stderr when it does not exit 0.
bool cli(const QStringList& args) {
  QProcess p;
  p.start(QString(CC_BIN_DIR) + "/cropcloud-cli", args);
  if (!p.waitForFinished(180000)) {
    qWarning() << "cropcloud-cli" << args << "did not finish";
    return false;
  }
  if (p.exitCode() != 0) qWarning() << "cropcloud-cli" << args << "exit" << p.exitCode() << p.readAllStandardError();
  return p.exitCode() == 0;
}

// The truth plot nearest an original-frame centre.
const PlotTruth& nearestTruth(const WheatPlotsScene& s, const Eigen::Vector2d& c) {
  const PlotTruth* best = &s.plots.front();
  for (const PlotTruth& t : s.plots)
    if ((t.centre - c).norm() < (best->centre - c).norm()) best = &t;
  return *best;
}

void expectSame(const QString& what, const QByteArray& a, const QByteArray& b) {
  if (a == b) return;
  int line = 1, at = 0;
  while (at < a.size() && at < b.size() && a[at] == b[at]) line += a[at++] == '\n';
  QFAIL(qPrintable(QString("%1 differ from line %2:\n%3\n---\n%4")
                       .arg(what)
                       .arg(line)
                       .arg(QString::fromUtf8(a.mid(std::max(0, at - 60), 200)))
                       .arg(QString::fromUtf8(b.mid(std::max(0, at - 60), 200)))));
}

}  // namespace

void OneSetOfNumbersTest::exportsEqualRunAndSubcommands_data() {
  QTest::addColumn<QString>("mode");
  QTest::newRow("none") << "none";
  QTest::newRow("level") << "level";
  QTest::newRow("points") << "points";
  QTest::newRow("ground:local") << "ground:local";
}

void OneSetOfNumbersTest::exportsEqualRunAndSubcommands() {
  QFETCH(QString, mode);
  const Trial& s = trial();
  const QString dir = scratchPath("one_set_" + QString(mode).replace(':', '_'));
  QDir(dir).removeRecursively();
  QVERIFY(QDir().mkpath(dir));
  auto w = makeWindow();
  QVERIFY(openMapAndWait(*w, s.earlyPath));
  ui::MainWindow& mw = *w->window;
  ui::ProjectModel* model = mw.model();
  QUndoStack* undo = model->undoStack();
  const Map& map = *model->map();

  // The z-ref, and the same choice as subcommand flags.
  QStringList flags;
  ZRef z;
  if (mode == "none") {
    flags << "--ground" << "auto";  // the project's field ground
  } else if (mode == "level") {
    const Eigen::Vector4d g = s.early.groundPlane;
    z.mode = ZRef::Mode::Level;
    z.levelZ = map.offset.z() - g[3] / g[2];
    flags << "--zref" << exact(z.levelZ);
  } else if (mode == "points") {
    // Soil the generator laid, nearest the map's corners and centre.
    const Bounds b = localBounds(map);
    const Eigen::Vector2d targets[] = {{b.min.x(), b.min.y()}, {b.max.x(), b.min.y()}, {b.max.x(), b.max.y()},
                                       {b.min.x(), b.max.y()}, 0.5 * (b.min + b.max).head<2>()};
    QFile f(dir + "/picks.csv");
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("x,y,z\n");
    for (const Eigen::Vector2d& t : targets) {
      size_t best = 0;
      double bestD = INFINITY;
      for (size_t i = 0; i < map.size(); ++i)
        if (s.early.isGround[i]) {
          const double d = (map.points[i].head<2>().cast<double>() - t).norm();
          if (d < bestD) bestD = d, best = i;
        }
      const Eigen::Vector3d o = map.points[best].cast<double>() + map.offset;
      z.points.push_back(o);
      f.write((exact(o.x()) + "," + exact(o.y()) + "," + exact(o.z()) + "\n").toUtf8());
    }
    f.close();
    z.mode = ZRef::Mode::Points;
    flags << "--zref-points" << dir + "/picks.csv";
  } else {
    z.mode = ZRef::Mode::Ground;
    z.groundMethod = "local";
    flags << "--ground" << "local";
  }
  if (z.mode != ZRef::Mode::None) undo->push(new ui::SetZRefCommand(model, z, std::nullopt, "z-ref"));
  QVERIFY2(waitForJobs(*w), qPrintable(w->errors.join("\n")));

  // Plots detected through the panel, trees over three of them (two furrows), two analysed selections.
  ui::PlotsPanel* plots = mw.plotsPanel();
  plots->expectedCount()->setValue(20);
  plots->detect();
  QVERIFY2(waitForJobs(*w), qPrintable(w->errors.join("\n")));
  QCOMPARE(model->plotTable().plots.size(), size_t(20));
  const PlotTruth* onPlot[3] = {&s.early.plots[6], &s.early.plots[7], &s.early.plots[13]};
  const int furrowOf[3] = {1, 1, 2};
  for (int k = 0; k < 3; ++k) {
    TreeMark t;
    t.furrow = furrowOf[k];
    t.centre = onPlot[k]->centre;
    t.radiusM = 0.5;
    undo->push(new ui::AddTreeCommand(model, t));
  }
  SelectionShape a, b;
  a.name = "plot heights";
  for (const auto& c : s.early.plots[8].corners) a.polygon.push_back(c + 0.2 * (s.early.plots[8].centre - c));
  a.routine.heights = true;
  b.name = "own ground";
  // Over a plot and the alleys around it: a model fitted on the selection needs its soil.
  for (const auto& c : s.early.plots[11].corners) b.polygon.push_back(c - 0.3 * (s.early.plots[11].centre - c));
  b.routine.heights = true;
  b.routine.groundMethod = "local";
  undo->push(new ui::AddSelectionCommand(model, a));
  undo->push(new ui::AddSelectionCommand(model, b));
  QVERIFY2(waitForJobs(*w), qPrintable(w->errors.join("\n")));
  QVERIFY(model->ground());

  // The GUI's numbers against the generator: every plot's p99 and each tree's canopy height.
  const PlotTable& table = model->plotTable();
  const size_t p99 = size_t(std::find(table.percentiles.begin(), table.percentiles.end(), 99.0) -
                            table.percentiles.begin());
  QVERIFY(p99 < table.percentiles.size());
  for (const PlotMeasurement& m : table.plots) {
    const PlotTruth& t = nearestTruth(s.early, m.cell.centre);
    QVERIFY2(std::abs(m.hPercentiles[p99] - t.p99PointsHeightM) < 0.05 * t.p99PointsHeightM,
             qPrintable(QString("%1: p99 %2 m, truth %3 m").arg(m.cell.id.c_str()).arg(m.hPercentiles[p99])
                            .arg(t.p99PointsHeightM)));
  }
  for (const ui::TreeRow& r : model->treeMetrics().trees) {
    const PlotTruth& t = nearestTruth(s.early, r.centre);
    QVERIFY2(r.canopyHeightM > 0.9 * t.heightM && r.canopyHeightM < t.heightM + 0.15,
             qPrintable(QString("tree %1: %2 m over a %3 m plot").arg(r.tree).arg(r.canopyHeightM).arg(t.heightM)));
  }

  // Growth of the plots over two dates against hand heights.
  ui::DatedMapsPanel* maps = mw.datedMapsPanel();
  QVERIFY(maps->addDatedMap(s.latePath, "2024-06-12"));
  undo->push(new ui::SetMapDateCommand(model, 0, "2024-05-29"));
  undo->push(new ui::SetHandHeightCommand(model, 0, 0.80));
  undo->push(new ui::SetHandHeightCommand(model, 1, 1.04));
  ui::GrowthChartPanel* growth = mw.growthPanel();
  const int subject = growth->subjectBox()->findData(int(GrowthSubject::Plots));
  QVERIFY(subject >= 0);
  growth->subjectBox()->setCurrentIndex(subject);
  QVERIFY(computeGrowthAndWait(*w, growth));
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));

  // Everything exported from the GUI, then saved.
  const QString gui = dir + "/gui";
  QVERIFY(QDir().mkpath(gui));
  mw.treesPanel()->writeTreesCsv(gui + "/trees.csv");
  mw.treesPanel()->writeFurrowsCsv(gui + "/furrows.csv");
  plots->writeCsv(gui + "/plots.csv");
  QVERIFY(mw.selection()->statistics()->exportCsv(gui + "/selection_stats.csv"));
  QVERIFY(growth->exportCsv(gui + "/growth_plots.csv"));
  QVERIFY(mw.growthComparisonPanel()->exportCsv(gui + "/growth_plots_comparison.csv"));
  const QString project = dir + "/trial.cropcloud";
  QVERIFY(mw.documents()->saveAs(project));
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));

  // What the user sees: the Z-ref dock names the ground the tables stand on, the Trees dock its heights.
  for (const char* name : {"zrefDock", "treesDock"})
    if (auto* d = mw.findChild<QDockWidget*>(name)) d->raise();
  renderNow(mw);
  mw.grab().save(dir + "/window.png");
  // Tables with their rows: 3 trees in 2 furrows, 20 plots, 2 selections, 20 plots x 2 dates x 9 statistics.
  const std::pair<const char*, int> lines[] = {{"trees.csv", 4}, {"furrows.csv", 3}, {"plots.csv", 21},
                                               {"selection_stats.csv", 3}, {"growth_plots.csv", 361}};
  for (const auto& [name, n] : lines) QCOMPARE(slurp(gui + "/" + name).count('\n'), n);
  // `run` on the saved project: the same bytes, table by table.
  QVERIFY(cli({"run", project, "--out", dir + "/run"}));
  for (const char* name : {"trees.csv", "furrows.csv", "plots.csv", "selection_stats.csv", "growth_plots.csv",
                           "growth_plots_comparison.csv"})
    expectSame(QString("GUI and run: ") + name, slurp(gui + "/" + name), slurp(dir + "/run/" + name));

  // The subcommands, given the project's z-ref as flags.
  const Project& p = model->project();
  {
    QFile c(dir + "/centres.csv");
    QVERIFY(c.open(QIODevice::WriteOnly));
    c.write("furrow,tree,x,y,radius\n");
    const std::vector<int> numbers = treeNumbers(p.trees);
    for (size_t k = 0; k < p.trees.size(); ++k)
      c.write(QString("%1,%2,%3,%4,%5\n").arg(p.trees[k].furrow).arg(numbers[k]).arg(exact(p.trees[k].centre.x()))
                  .arg(exact(p.trees[k].centre.y())).arg(exact(p.trees[k].radiusM)).toUtf8());
  }
  {
    QFile g(dir + "/grid.json");
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write(QByteArray::fromStdString(p.plotGridJson));
  }
  QVERIFY(cli(QStringList{"trees", s.earlyPath, "--centres", dir + "/centres.csv", "--table", dir + "/sub_trees.csv",
                          "--furrows", dir + "/sub_furrows.csv"} + flags));
  expectSame("trees and run: trees.csv", slurp(dir + "/sub_trees.csv"), slurp(dir + "/run/trees.csv"));
  expectSame("trees and run: furrows.csv", slurp(dir + "/sub_furrows.csv"), slurp(dir + "/run/furrows.csv"));
  QVERIFY(cli(QStringList{"heights", s.earlyPath, "--grid", dir + "/grid.json", "--table", dir + "/sub_plots.csv"} +
              flags));
  expectSame("heights --grid and run: plots.csv", slurp(dir + "/sub_plots.csv"), slurp(dir + "/run/plots.csv"));
  QVERIFY(cli(QStringList{"growth", s.earlyPath, s.latePath, "--grid", dir + "/grid.json", "--dates",
                          "2024-05-29,2024-06-12", "--hand", "0.80,1.04", "--comparison", dir + "/sub_cmp.csv",
                          "--table", dir + "/sub_growth.csv"} +
              flags));
  expectSame("growth --grid and run: growth_plots.csv", slurp(dir + "/sub_growth.csv"),
             slurp(dir + "/run/growth_plots.csv"));
  expectSame("growth --grid and run: comparison", slurp(dir + "/sub_cmp.csv"),
             slurp(dir + "/run/growth_plots_comparison.csv"));
}

}  // namespace cc::test

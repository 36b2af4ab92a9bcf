#include "test_growth_align.h"

#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QProcess>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <cmath>

#include "DocumentController.h"
#include "ProjectModel.h"
#include "../core/register_util.h"
#include "commands/GrowthCommands.h"
#include "cropcloud/io.h"
#include "cropcloud/project.h"
#include "cropcloud/register.h"
#include "cropcloud/synth.h"
#include "jobs/JobRunner.h"
#include "jobs/MapAlignment.h"
#include "panels/DatedMapsPanel.h"
#include "panels/GrowthChartPanel.h"
#include "test_paths.h"
#include "ui_fixture.h"

namespace cc::test {
namespace {
QByteArray slurp(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool waitIdle(Window& w, int ms = 120000) {
  QElapsedTimer t;
  t.start();
  QTest::qWait(20);
  while (w.window->jobs()->busy() && t.elapsed() < ms) QTest::qWait(50);
  return !w.window->jobs()->busy();
}
}  // namespace

void GrowthAlignTest::alignedFlightGivesTruthAndRunsTable() {
  OrchardParams op;
  op.common.points = 60000;
  const OrchardScene scene = makeOrchard(op);
  const Bounds box = originalBounds(scene.map);
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  const Eigen::Matrix4d motion = motionAbout(centre, handRotation(0.3, -0.2, 1.5), {0.3, -0.2, 0.12});
  const Eigen::Matrix4d far = motionAbout(centre, Eigen::Matrix3d::Identity(), {200, 0, 0});
  const QString ref = scratchPath("align_ref.las"), moved = scratchPath("align_moved.las"),
                away = scratchPath("align_far.las");
  writeMap(mapFromOriginal(originalPoints(scene.map, 0, 2)), ref.toStdString());
  writeMap(movedMap(originalPoints(scene.map, 1, 2), motion), moved.toStdString());
  writeMap(movedMap(originalPoints(scene.map, 1, 2), far), away.toStdString());
  Project p;
  p.mapPaths = {ref.toStdString(), moved.toStdString(), away.toStdString()};
  p.mapDates = {"2024-05-15", "2024-06-15", "2024-07-15"};
  p.zref.mode = ZRef::Mode::Level;
  p.zref.levelZ = scene.groundZ;
  for (const TreeTruth& t : scene.trees) p.trees.push_back({t.furrow, t.centre, 0.5 * t.crownDiameterM, {}, false});
  const QString project = scratchPath("align.cropcloud");
  saveProject(p, project.toStdString());

  auto w = makeWindow();
  QVERIFY(openProjectAndWait(*w, project));
  ui::ProjectModel* model = w->window->model();
  ui::DatedMapsPanel* maps = w->window->datedMapsPanel();
  if (auto* dock = w->window->findChild<QDockWidget*>("datedMapsDock")) dock->raise();
  QCOMPARE(maps->table()->columnCount(), 4);
  maps->table()->setCurrentCell(1, 0);
  QVERIFY(maps->alignButton()->isEnabled());
  QUndoStack* undo = model->undoStack();
  const int steps = undo->count();

  // Bad input first: a map 200 m away, then a class no point of the moved map has; a dialog each, nothing stored.
  ui::AlignOptions o;
  o.maxDistanceM = 1.0;
  maps->aligner()->align(2, o);
  QVERIFY(waitIdle(*w));
  QCOMPARE(w->errors.size(), 1);
  ui::AlignOptions ground = o;
  ground.classes = {2};
  maps->aligner()->align(1, ground);
  QVERIFY(waitIdle(*w));
  QCOMPARE(w->errors.size(), 2);
  QVERIFY2(w->errors.back().contains("classes"), qPrintable(w->errors.join("\n")));
  // The options dialog of the button: a class that is not a number is refused before any work.
  QTimer::singleShot(300, [] {
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    dialog->grab().save(scratchPath("growth_align_dialog.png"));
    if (auto* classes = dialog->findChild<QLineEdit*>()) classes->setText("ground");
    dialog->accept();
  });
  QTest::mouseClick(maps->alignButton(), Qt::LeftButton);
  QCOMPARE(w->errors.size(), 3);
  QVERIFY2(w->errors.back().contains("not a LAS class"), qPrintable(w->errors.back()));
  QVERIFY(!w->window->jobs()->busy());
  w->errors.removeLast();
  // A cancelled job calls neither outcome.
  maps->aligner()->align(1, o);
  w->window->jobs()->cancelAll();
  QVERIFY(waitIdle(*w));
  QCOMPARE(w->errors.size(), 2);
  QCOMPARE(undo->count(), steps);
  QVERIFY(model->project().mapTransforms.empty());
  w->errors.clear();

  // The alignment undoes the known motion.
  maps->aligner()->align(1, o);
  QVERIFY(waitIdle(*w));
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QCOMPARE(undo->count(), steps + 1);
  QCOMPARE(model->project().mapTransforms.size(), size_t(3));
  const Eigen::Matrix4d stored = model->project().mapTransforms[1];
  const Eigen::Matrix4d residual = stored * motion;
  QVERIFY2(rotationAngleDeg(residual) < 0.05, qPrintable(QString::number(rotationAngleDeg(residual))));
  const Eigen::Vector3d atCentre = residual.topLeftCorner<3, 3>() * centre + residual.topRightCorner<3, 1>() - centre;
  QVERIFY2(atCentre.norm() < 0.01, qPrintable(QString("%1 m left at the centre").arg(atCentre.norm())));
  QCOMPARE(model->project().mapTransforms[2], Eigen::Matrix4d::Identity());
  QVERIFY(maps->alignmentResult()->isVisible());
  QVERIFY(maps->alignmentResult()->text().contains("RMS"));
  QVERIFY(maps->alignmentResult()->text().contains("iterations"));
  const QString cell = maps->table()->item(1, ui::DatedMapsPanel::kAlignColumn)->text();
  QVERIFY2(cell.endsWith("°"), qPrintable(cell));
  renderNow(*w->window);
  w->window->grab().save(scratchPath("growth_align_window.png"));
  undo->undo();
  QCOMPARE(model->project().mapTransforms[1], Eigen::Matrix4d::Identity());
  QCOMPARE(maps->table()->item(1, ui::DatedMapsPanel::kAlignColumn)->text(), QString());
  QVERIFY(!maps->alignmentResult()->isVisible());
  undo->redo();
  QCOMPARE(model->project().mapTransforms[1], stored);

  // On the ground the local model finds in each map (for files without ground classes): the height and the tilt
  // come back; a flat orchard floor cannot fix x, y or the heading, so those are not checked.
  ui::AlignOptions onGround = o;
  onGround.groundMethod = "local";
  maps->aligner()->align(1, onGround);
  QVERIFY(waitIdle(*w));
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  const Eigen::Matrix4d byGround = model->project().mapTransforms[1] * motion;
  const Eigen::Vector3d up = byGround.topLeftCorner<3, 3>() * Eigen::Vector3d::UnitZ();
  QVERIFY2(std::acos(std::min(1.0, up.z())) * 180 / M_PI < 0.05, qPrintable(QString::number(up.z(), 'g', 12)));
  const double dz = (byGround.topLeftCorner<3, 3>() * centre + byGround.topRightCorner<3, 1>() - centre).z();
  QVERIFY2(std::abs(dz) < 0.01, qPrintable(QString("%1 m left in z at the centre").arg(dz)));
  undo->undo();
  QCOMPARE(model->project().mapTransforms[1], stored);

  // Growth of the trees over the first two maps (the third, far away, is removed): each tree's height on the aligned
  // second sampling against the generator's truth, as issue 5's bar (RMSE < 10 cm).
  undo->push(new ui::RemoveDatedMapCommand(model, 2));
  QCOMPARE(model->project().mapPaths.size(), size_t(2));
  ui::GrowthChartPanel* growth = w->window->growthPanel();
  const int trees = growth->subjectBox()->findData(int(GrowthSubject::Trees));
  QVERIFY(trees >= 0);
  growth->subjectBox()->setCurrentIndex(trees);
  growth->compute();
  QVERIFY(waitIdle(*w));
  QVERIFY2(w->errors.isEmpty(), qPrintable(w->errors.join("\n")));
  QVERIFY(growth->hasTable());
  const GrowthTable& t = growth->table();
  QCOMPARE(t.regionIds.size(), scene.trees.size());
  double se = 0;
  for (size_t k = 0; k < scene.trees.size(); ++k) {
    const double e = t.height(1, k, 0) - scene.trees[k].heightM;
    se += e * e;
  }
  const double rmse = std::sqrt(se / double(scene.trees.size()));
  QVERIFY2(rmse < 0.10, qPrintable(QString("aligned tree heights RMSE %1 m").arg(rmse)));

  const QString exported = scratchPath("align_growth_trees.csv");
  QVERIFY(growth->exportCsv(exported));
  QVERIFY(w->window->documents()->saveAs(project));
  const QString out = scratchPath("align_run");
  QProcess cli;
  cli.start(QString(CC_BIN_DIR) + "/cropcloud-cli", {"run", project, "--out", out});
  QVERIFY(cli.waitForFinished(120000));
  QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
  const QByteArray gui = slurp(exported);
  QVERIFY(gui.startsWith("region_id,map,date,statistic,height,growth\n"));
  QCOMPARE(slurp(out + "/growth_trees.csv"), gui);
  QCOMPARE(loadProject(project.toStdString()).mapTransforms.at(1), stored);  // bit for bit
}

}  // namespace cc::test
